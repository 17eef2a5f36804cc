// Beam mesh of the guide ring on its feet (paper Fig. 11): a horizontal
// circular ring of straight two-node elements, and a vertical foot rising from
// the ring at every foot angle to the bull-wheel structure, where it is
// supported (clamped by default, GuideRingSteelParameters::FootSupport).
//
// Ring frame R: origin on the bull-wheel axis at the height of the ring's
// centre line; z_R up; theta measured about z_R from foot 0 (x_R axis). The
// load points theta_i = i / (load_points - 1) * 180 deg / feet lie on segment 0
// between foot 0 (theta = 0) and foot 1; the ring has a node exactly at each of
// them and at their mirror images about mid-segment, so every segment has the
// same symmetric node pattern. Between these required nodes the ring is
// divided evenly, no element longer than 360 deg / feet / elements_per_segment.
// Feet join the ring rigidly (shared node) and have elements_per_foot elements.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/installation_parameters.h"

namespace simchair {

struct GuideRingBeamMesh {
  enum class Member { kRing = 0, kFoot = 1 };
  struct Element {
    int node_1 = 0;
    int node_2 = 0;
    Member member = Member::kRing;
    Eigen::Vector3d z_reference_R = Eigen::Vector3d::UnitZ();  // section height axis
  };

  Eigen::MatrixX3d p_R_nodes;              // node positions in R, m
  std::vector<Element> elements;
  std::vector<int> support_nodes;          // upper ends of the feet
  std::vector<int> foot_ring_nodes;        // ring node of each foot
  std::vector<double> load_theta_rad;      // the requested load positions
  std::vector<int> load_nodes;             // ring node at each of them
  std::vector<double> ring_node_theta_rad; // theta of ring node i (ring nodes come first)
  int ring_node_count = 0;
  int ring_elements_per_segment = 0;       // after inserting the required nodes

  int node_count() const { return static_cast<int>(p_R_nodes.rows()); }
};

struct GuideRingMeshOptions {
  // Load positions over the whole segment (0 .. 360/feet deg) instead of half
  // of it: the symmetry test computes a full segment once.
  bool full_segment_load_points = false;
};

// Throws InputError (key path "[guide_ring.steel].<key>") for a value that
// cannot make a mesh: radius, foot length <= 0, feet < 3, load_points < 2,
// elements per segment or foot < 1.
GuideRingBeamMesh MakeGuideRingBeamMesh(const GuideRingSteelParameters& steel,
                                        const GuideRingMeshOptions& options = {});

// Radial (outward), tangential (increasing theta) and vertical unit vectors at theta.
Eigen::Vector3d RingRadialUnit(double theta_rad);
Eigen::Vector3d RingTangentialUnit(double theta_rad);

}  // namespace simchair
