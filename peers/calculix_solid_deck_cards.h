// Internal to peers: the cards of the CalculiX decks of the continuum models
// (calculix_tube_solid_model.h) - nodes, hex20 elements, node sets, the
// material - and the two kinds of *EQUATION that tie a section to a node:
// the mean displacement of a section (a distributing coupling with area
// weights) and a beam's clamp (mean displacement and mean rotation zero).
#pragma once

#include <Eigen/Core>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "peers/calculix_hex20_tube_mesh.h"
#include "peers/calculix_tube_solid_model.h"

namespace simchair::calculix_solid {

// %.12g, with |x| < 1e-13 written as 0 (round-off of a coordinate on an axis).
std::string Number(double x);
void WriteNodes(std::ostringstream& out, const std::vector<Eigen::Vector3d>& p, int first, int last);
void WriteElements(std::ostringstream& out, const SolidGeometry& g, const std::vector<int>& elements,
                   CalculixSolidElement type, const std::string& elset);
void WriteNodeSet(std::ostringstream& out, const std::string& name, const std::vector<int>& nodes);
void WriteMaterial(std::ostringstream& out, double E, double nu);

// One *EQUATION per direction: the reference node's displacement is the mean
// displacement of the section, u_ref = sum_i (w_i / A) u_i. A force on the
// reference node (the equation's dependent DOF) is thereby distributed over
// the section as a uniform traction: Abaqus' *DISTRIBUTING coupling with area
// weights, written out because ccx 2.20's *DISTRIBUTING only turns the force
// into nodal loads and, in our runs, left the reference node unconnected (u = 0).
void WriteMeanDisplacementEquations(std::ostringstream& out, int reference_node,
                                    const std::vector<std::pair<int, double>>& weights);

// A beam's clamp on a section in the plane x = x0 with centroid on the x axis:
// mean displacement and mean rotation zero, the section free to warp and to
// contract. Six homogeneous equations: sum w u = 0 (three directions),
// sum w y u_x = 0, sum w z u_x = 0 (bending rotations), sum w (y u_z - z u_y) = 0
// (torsion). Dependent DOFs: u_x of the midside nodes at phi = 0, 90, 180 deg,
// u_y at phi = 90 deg... chosen among the midside (positive-weight) nodes so that
// each equation has its own dependent DOF with a non-zero coefficient.
void WriteBeamClampEquations(std::ostringstream& out, const SolidGeometry& g,
                             const std::vector<std::pair<int, double>>& weights);

// Throws InputError naming `what` for fewer than 4 elements around, none
// through the wall or a non-positive element length.
void CheckMesh(const TubeSolidMeshResolution& m, const std::string& what);

}  // namespace simchair::calculix_solid
