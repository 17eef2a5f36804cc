// The guide ring's steel stiffness k1 (paper, "3-dimensional, linear beam
// model", Figs. 10-12): the linear frame model of the ring on its feet
// (meshes/guide_ring_mesh.h, fe/frame_element.h) is factored once and solved
// for unit radial, vertical and tangential loads at every load point. The
// compliance C at a load point is the response there in the (r, z, t) basis:
// r radial outward (away from the wheel axis), z vertical up, t tangential in
// the direction of increasing theta; the loads act on the ring's centre line.
//
//   k1     = inverse of the 2x2 (r, z) block of C: the stiffness of the point
//            in the ring's radial-vertical plane with every other DOF free,
//            including the tangential displacement (paper Fig. 12);
//   k1_rzt = inverse of the full 3x3 C.
//
// The off-diagonal k_rz is the coupling of paper Fig. 11 (a horizontal load
// makes the load point drop); Maxwell-Betti makes k_rz = k_zr.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/installation_parameters.h"
#include "fe/linear_static_solver.h"
#include "meshes/guide_ring_mesh.h"

namespace simchair {

struct GuideRingStiffnessPoint {
  double theta_rad = 0.0;                   // from a foot
  Eigen::Matrix3d compliance_rzt_m_per_N;   // C, (r, z, t)
  Eigen::Matrix2d k1_N_per_m;               // (r, z)
  Eigen::Matrix3d k1_rzt_N_per_m;           // (r, z, t)
};

struct GuideRingStiffness {
  GuideRingBeamMesh mesh;
  FrameStructure structure;                 // in ring frame R
  std::vector<GuideRingStiffnessPoint> points;  // one per mesh.load_theta_rad
  // Displacements (all DOFs) under a 1 N outward radial load at the first
  // (column 0) and at the last (column 1) load point: the deformed shapes.
  Eigen::MatrixXd unit_radial_load_displacements;
};

// The frame model of a mesh with the steel's sections and material (ring frame
// R), feet restrained at their upper ends per `steel.foot_support`. Throws
// InputError for a bad section designation or material.
FrameStructure MakeGuideRingFrameStructure(const GuideRingBeamMesh& mesh,
                                           const GuideRingSteelParameters& steel);

// Meshes, assembles, factors once and evaluates every load point: the 3x3
// point compliance from one forward substitution of the three unit loads
// (LinearStaticSolver::Compliance), two full solves for the deformed shapes. Throws
// InputError for bad parameters, SolverError if the model is a mechanism.
GuideRingStiffness ComputeGuideRingStiffness(const GuideRingSteelParameters& steel,
                                             const GuideRingMeshOptions& options = {});

}  // namespace simchair
