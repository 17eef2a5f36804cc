// The guide ring's beam model (meshes/guide_ring_mesh.h) as a CalculiX input
// deck, so that `ccx` (Debian package calculix-ccx 2.20) can check k1
// independently (paper Figs. 11-12; docs/ring-model.md):
//
//  - kB32RPipe: quadratic B32R beams with SECTION=PIPE, which ccx expands
//    internally into 20-node bricks (C3D20R) -- a different discretisation
//    and theory (3-D continuum) from simchair's Timoshenko frame. In ccx 2.20
//    PIPE sections exist for B32R only (B31 rejects them).
//  - kU1General: ccx's built-in two-node Timoshenko beam U1 (*USER ELEMENT,
//    SECTION=GENERAL: A, I11, I12 = 0, I22, shear coefficient), not expanded.
//    Its torsional stiffness is G (I11 + I22), so only circular sections are
//    represented exactly; the writer accepts CHS sections only.
//
// One *STEP per unit load (*CLOAD, OP=NEW), each printing the displacements
// of the load nodes (*NODE PRINT) to the .dat file. Nodes are numbered from 1
// in mesh order; B32R midside nodes follow.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "core/installation.h"
#include "meshes/guide_ring_mesh.h"

namespace simchair {

enum class CalculixBeamElement { kB32RPipe, kU1General };

struct CalculixUnitLoad {
  int load_point = 0;                       // index into mesh.load_nodes
  Eigen::Vector3d direction_R = Eigen::Vector3d::UnitX();  // unit force, ring frame
};

// Throws InputError for a section the chosen element cannot represent.
std::string CalculixGuideRingInput(const GuideRingBeamMesh& mesh, const GuideRingSteelParameters& steel,
                                   CalculixBeamElement element, const std::vector<CalculixUnitLoad>& loads);

// The displacement blocks of a .dat file, in step order: for every block the
// (node number, ux uy uz) rows. Throws SolverError for a file without blocks.
struct CalculixDisplacementBlock {
  std::vector<int> nodes;                   // CalculiX node numbers (mesh index + 1)
  std::vector<Eigen::Vector3d> u_m;
};
std::vector<CalculixDisplacementBlock> ParseCalculixDisplacements(std::string_view dat_text);

// k1 (2x2 in N/m; r radial outward at theta_rad, z up) at CalculiX node
// `node` from the blocks of a unit radial and a unit vertical load there:
// the inverse of the (r, z) compliance. SolverError naming `where` when a
// block lacks the node.
Eigen::Matrix2d CalculixRingK1(const CalculixDisplacementBlock& radial_load,
                               const CalculixDisplacementBlock& vertical_load, int node, double theta_rad,
                               const std::string& where);

// Writes `input` as job.inp in `work_dir`, runs `ccx -i job` there and returns
// the .dat text. Throws SolverError when ccx is missing or fails.
std::string RunCalculix(const std::string& input, const std::string& work_dir);

}  // namespace simchair
