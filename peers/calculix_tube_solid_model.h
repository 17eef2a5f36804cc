// Continuum (3-D elasticity) CalculiX models of the guide ring's circular
// hollow sections, an independent check of the shear kinematics that the
// frame model (fe/frame_element.h, Cowper's shear coefficient in
// meshes/beam_section.h) assumes for k1 (paper, "3-dimensional, linear beam
// model", Figs. 11-12; docs/ring-model.md, "CalculiX comparison and its
// residual"):
//
//  - a straight CHS cantilever (or clamped-clamped beam, loaded at
//    mid-length) meshed with 20-node hexahedra (C3D20R or C3D20) with a
//    transverse tip load spread over the tip section as a
//    uniform traction by a reference node whose displacement is the section's
//    mean (a distributing coupling with area weights, written as *EQUATIONs:
//    ccx 2.20's *COUPLING/*DISTRIBUTING turns the force into nodal loads but
//    in our runs left the reference node unconnected (it printed u = 0));
//    the section may warp and ovalise. Root either fully clamped (every node
//    of the end face held: restrains warping and Poisson contraction) or held
//    in the mean only (mean displacement and mean rotation zero, the section
//    free to warp: a beam's clamp);
//  - the same cantilever as ccx B32R PIPE beams (ccx expands each into one
//    C3D20R brick), the model of peers/calculix_beam_model.h;
//  - the whole reference ring on its feet as hex20 tubes: the ring swept
//    around its centre circle, the feet straight and vertical from the ring's
//    centre line to their clamped upper ends (the beam model's geometry), the
//    foot's lower end section and the ring's cross-section at the foot joined
//    by one *RIGID BODY whose reference node is the beam model's joint on the
//    ring's centre line; unit loads at the ring's centre line distributed
//    over the ring's cross-section at the load angle (the same mean-section
//    reference node as the cantilever's tip).
//
// Mesh: a structured tube, elements_around x elements_through_wall hexahedra
// in each slice, every node (midside nodes too) exactly on its circle of the
// section (and, in the ring, on its torus); element ends at every load angle
// and foot. ccx runs with the caller's environment (set OMP_NUM_THREADS=1 on
// a shared machine); RunCalculix and ParseCalculixDisplacements come from
// peers/calculix_beam_model.h.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/installation.h"
#include "meshes/beam_section.h"

namespace simchair {

enum class CalculixSolidElement { kC3D20R, kC3D20 };

struct TubeSolidMeshResolution {
  int elements_around = 16;        // around the circumference
  int elements_through_wall = 1;
  double max_element_length_m = 0.05;  // along the centre line
};

enum class CantileverRoot {
  kClampedFace,        // every node of the root face held in x, y, z
  kSectionMeanClamp,   // mean displacement and mean rotation of the root section zero
};

struct CalculixTubeCantilever {
  CircularTubeDimensions tube;
  double length_m = 1.0;
  double youngs_modulus_Pa = 210e9;
  double poisson_ratio = 0.3;
  TubeSolidMeshResolution mesh;
  CalculixSolidElement element = CalculixSolidElement::kC3D20R;
  CantileverRoot root = CantileverRoot::kClampedFace;
  // Both ends supported as `root`, the load at mid-length instead of the tip
  // (a clamped-clamped beam: shear is a fifth of its deflection).
  bool clamped_clamped = false;
  // The loaded section rigid (*RIGID BODY) instead of the load spread over it
  // as a uniform traction (diagnosis of the load introduction).
  bool rigid_load_section = false;
};

// A ccx deck and what to read from its .dat file.
struct CalculixSolidDeck {
  std::string input;
  int node_count = 0;              // element nodes (reference nodes excluded)
  int element_count = 0;
  std::vector<int> reference_nodes;  // the nodes whose displacements answer the question
};

// Tube along +x from the root (x = 0), one *STEP: a 1 N load along +y on the
// reference node of the tip section (reference_nodes[0], on the axis at
// x = length), or of the mid-length section if clamped_clamped.
// Throws InputError for a non-positive length or a mesh with fewer than 4
// elements around.
CalculixSolidDeck CalculixTubeCantileverInput(const CalculixTubeCantilever& cantilever);

// The same cantilever (or clamped-clamped beam) as `elements` B32R PIPE
// beams, clamped at x = 0 (and x = length), 1 N along +y at the tip (or
// mid-length) node, reference_nodes[0].
CalculixSolidDeck CalculixPipeBeamCantileverInput(const CalculixTubeCantilever& cantilever, int elements);

// Runs a one-step cantilever deck in `work_dir` and returns the tip reference
// node's displacement along the load, m per N. Throws SolverError.
double CalculixCantileverTipDeflection(const CalculixSolidDeck& deck, const std::string& work_dir);

struct CalculixSolidRingOptions {
  TubeSolidMeshResolution ring_mesh{12, 1, 0.05};
  TubeSolidMeshResolution foot_mesh{12, 1, 0.03};
  CalculixSolidElement element = CalculixSolidElement::kC3D20R;
  // Diagnosis of the load introduction: the ring's cross-section at a load
  // angle made rigid (*RIGID BODY, the load on its reference node) instead of
  // the load spread as a uniform traction over a deformable section.
  bool rigid_load_sections = false;
};

// The ring and feet of `steel` (CHS sections, clamped feet only), unit loads
// at every angle of `load_theta_rad` (0 .. 360/feet deg, segment 0): two
// *STEPs per angle, a 1 N radial (outward) then a 1 N vertical (up) load;
// reference_nodes[p] is the load node of angle p (at theta = 0 the joint's
// rigid-body reference node). Throws InputError for a section that is not a
// CHS, a pinned foot support or a load angle outside segment 0.
CalculixSolidDeck CalculixSolidGuideRingInput(const GuideRingSteelParameters& steel,
                                              const std::vector<double>& load_theta_rad,
                                              const CalculixSolidRingOptions& options = {});

// Runs the ring deck in `work_dir` and inverts each load point's (r, z)
// compliance: k1 (2x2, N/m) per angle of `load_theta_rad`. Throws SolverError.
std::vector<Eigen::Matrix2d> CalculixSolidGuideRingK1(const GuideRingSteelParameters& steel,
                                                      const std::vector<double>& load_theta_rad,
                                                      const CalculixSolidRingOptions& options,
                                                      const std::string& work_dir);

}  // namespace simchair
