// Internal to peers: the structured hex20 tube meshes of the CalculiX
// continuum models (calculix_tube_solid_model.h) - a tube swept through
// section planes, every node (midside nodes too) exactly on its circle of
// the section - and the consistent nodal weights of a uniform traction over
// one of its sections (the area weights of a distributing coupling).
#pragma once

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <utility>
#include <vector>

namespace simchair::calculix_solid {

inline constexpr double kPi = std::numbers::pi;

// Natural coordinates (xi, eta, zeta) of the 20 nodes of a C3D20(R) in ccx's
// (Abaqus') order: corners of face zeta = -1, corners of face zeta = +1,
// midsides of the first face's edges, of the second face's edges, and the
// midsides of the four edges between the faces.
inline constexpr std::array<std::array<int, 3>, 20> kHex20Nodes = {{
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1},
    {0, -1, -1},  {1, 0, -1},  {0, 1, -1}, {-1, 0, -1}, {0, -1, 1},  {1, 0, 1},  {0, 1, 1}, {-1, 0, 1},
    {-1, -1, 0},  {1, -1, 0},  {1, 1, 0},  {-1, 1, 0},
}};

// Nodes (number n at index n - 1) and hex20 elements of a deck under construction.
struct SolidGeometry {
  std::vector<Eigen::Vector3d> p_nodes_m;
  std::vector<std::array<int, 20>> elements;
  int AddNode(const Eigen::Vector3d& p) {
    p_nodes_m.push_back(p);
    return static_cast<int>(p_nodes_m.size());
  }
};

// A section plane of a tube: centre on the centre line, two unit axes in the plane.
struct TubeStation {
  Eigen::Vector3d centre_m;
  Eigen::Vector3d e1;
  Eigen::Vector3d e2;
};

// One structured tube added to a SolidGeometry. Element-end stations are the
// even half-stations 0, 2, ...; section c is half-station 2c.
struct TubePart {
  std::vector<std::vector<int>> section_nodes;                  // every node of section c
  std::vector<std::vector<std::pair<int, int>>> section_faces;  // (element, ccx face 1..6) lying in section c
  std::vector<int> elements;
};

// Meshes a tube through `stations` (half-stations: element ends and midsides
// alternately; 2 n + 1 of them for an open tube, 2 n for a closed one whose
// last element ends at stations[0]). xi runs through the wall, eta around,
// zeta along the centre line (flipped where needed for a positive Jacobian).
TubePart AddTube(SolidGeometry& g, const std::vector<TubeStation>& stations, bool closed, double inner_radius_m,
                 double outer_radius_m, int around, int through_wall);

// Consistent nodal weights of a uniform traction over a section: for every
// node of the faces, the integral of its shape function over the faces
// (3 x 3 Gauss points on the 8-node face of the isoparametric hex20, its
// curved geometry included). They sum to the section's area; corner nodes
// get negative weights, as for any serendipity face.
std::vector<std::pair<int, double>> SectionWeights(const SolidGeometry& g,
                                                   const std::vector<std::pair<int, int>>& faces);

}  // namespace simchair::calculix_solid
