#include "peers/calculix_tube_solid_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "peers/calculix_beam_model.h"
#include "meshes/guide_ring_mesh.h"

namespace simchair {
namespace {

constexpr double kPi = std::numbers::pi;

// Natural coordinates (xi, eta, zeta) of the 20 nodes of a C3D20(R) in ccx's
// (Abaqus') order: corners of face zeta = -1, corners of face zeta = +1,
// midsides of the first face's edges, of the second face's edges, and the
// midsides of the four edges between the faces.
constexpr std::array<std::array<int, 3>, 20> kHex20Nodes = {{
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
                 double outer_radius_m, int around, int through_wall) {
  const int K = static_cast<int>(stations.size());
  const int I = 2 * around;
  const int J = 2 * through_wall + 1;
  const int along = closed ? K / 2 : (K - 1) / 2;
  std::vector<int> number(static_cast<size_t>(I * J * K), 0);
  const auto index = [&](int i, int j, int k) { return static_cast<size_t>((k * J + j) * I + i); };
  for (int k = 0; k < K; ++k) {
    const TubeStation& s = stations[static_cast<size_t>(k)];
    for (int j = 0; j < J; ++j) {
      const double r = inner_radius_m + (outer_radius_m - inner_radius_m) * j / (J - 1);
      for (int i = 0; i < I; ++i) {
        if ((i % 2) + (j % 2) + (k % 2) > 1) continue;  // not a hex20 node
        const double phi = 2.0 * kPi * i / I;
        number[index(i, j, k)] = g.AddNode(s.centre_m + r * (std::cos(phi) * s.e1 + std::sin(phi) * s.e2));
      }
    }
  }
  // Orientation from the first element's corners 1, 2, 4, 5.
  const auto corner = [&](int xi, int eta, int zeta) {
    return g.p_nodes_m[static_cast<size_t>(number[index(1 + eta, 1 + xi, 1 + zeta)] - 1)];
  };
  const Eigen::Vector3d p1 = corner(-1, -1, -1);
  const bool flip = (corner(1, -1, -1) - p1).dot((corner(-1, 1, -1) - p1).cross(corner(-1, -1, 1) - p1)) < 0.0;

  TubePart part;
  const int sections = closed ? along : along + 1;
  part.section_faces.resize(static_cast<size_t>(sections));
  for (int c = 0; c < along; ++c) {
    for (int b = 0; b < through_wall; ++b) {
      for (int a = 0; a < around; ++a) {
        std::array<int, 20> element{};
        for (size_t n = 0; n < kHex20Nodes.size(); ++n) {
          const auto& [xi, eta, zeta] = kHex20Nodes[n];
          const int j = 2 * b + 1 + xi;
          const int i = (2 * a + 1 + eta) % I;
          const int k = (2 * c + 1 + (flip ? -zeta : zeta)) % K;
          element[n] = number[index(i, j, k)];
        }
        g.elements.push_back(element);
        const int e = static_cast<int>(g.elements.size());
        part.elements.push_back(e);
        // Face 1 is zeta = -1, face 2 zeta = +1.
        part.section_faces[static_cast<size_t>(c)].emplace_back(e, flip ? 2 : 1);
        if (c + 1 < sections) part.section_faces[static_cast<size_t>(c + 1)].emplace_back(e, flip ? 1 : 2);
      }
    }
  }
  // Keep the faces of one side only (the elements before the section, after
  // it at the first section): the section's area weights want one layer.
  for (int c = 0; c < sections; ++c) {
    auto& faces = part.section_faces[static_cast<size_t>(c)];
    const size_t per_slice = static_cast<size_t>(around * through_wall);
    if (faces.size() > per_slice) faces.resize(per_slice);
  }
  part.section_nodes.resize(static_cast<size_t>(sections));
  for (int c = 0; c < sections; ++c) {
    for (int j = 0; j < J; ++j) {
      for (int i = 0; i < I; ++i) {
        const int n = number[index(i, j, 2 * c)];
        if (n > 0) part.section_nodes[static_cast<size_t>(c)].push_back(n);
      }
    }
  }
  return part;
}

std::string Number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", std::abs(x) < 1e-13 ? 0.0 : x);
  return buffer;
}

void WriteNodes(std::ostringstream& out, const std::vector<Eigen::Vector3d>& p, int first, int last) {
  for (int n = first; n <= last; ++n) {
    const Eigen::Vector3d& q = p[static_cast<size_t>(n - 1)];
    out << n << ", " << Number(q.x()) << ", " << Number(q.y()) << ", " << Number(q.z()) << "\n";
  }
}

void WriteElements(std::ostringstream& out, const SolidGeometry& g, const std::vector<int>& elements,
                   CalculixSolidElement type, const std::string& elset) {
  out << "*ELEMENT, TYPE=" << (type == CalculixSolidElement::kC3D20R ? "C3D20R" : "C3D20") << ", ELSET=" << elset
      << "\n";
  for (int e : elements) {
    const auto& nodes = g.elements[static_cast<size_t>(e - 1)];
    out << e;
    // ccx continues an element's node list on the next line after 16 entries.
    for (size_t n = 0; n < nodes.size(); ++n) out << (n == 15 ? ",\n" : ", ") << nodes[n];
    out << "\n";
  }
}

void WriteNodeSet(std::ostringstream& out, const std::string& name, const std::vector<int>& nodes) {
  out << "*NSET, NSET=" << name << "\n";
  for (size_t n = 0; n < nodes.size(); ++n) out << nodes[n] << ((n % 12 == 11 || n + 1 == nodes.size()) ? "\n" : ", ");
}

// Consistent nodal weights of a uniform traction over a section: for every
// node of the faces, the integral of its shape function over the faces
// (3 x 3 Gauss points on the 8-node face of the isoparametric hex20, its
// curved geometry included). They sum to the section's area; corner nodes
// get negative weights, as for any serendipity face.
std::vector<std::pair<int, double>> SectionWeights(const SolidGeometry& g,
                                                   const std::vector<std::pair<int, int>>& faces) {
  const double gauss_x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gauss_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  std::vector<std::pair<int, double>> weights;
  const auto add = [&](int node, double w) {
    for (auto& [n, v] : weights) {
      if (n == node) {
        v += w;
        return;
      }
    }
    weights.emplace_back(node, w);
  };
  for (const auto& [e, face] : faces) {
    const int zeta = face == 1 ? -1 : 1;
    std::vector<std::array<int, 2>> local;  // (xi, eta) of the face's nodes
    std::vector<int> nodes;
    for (size_t n = 0; n < kHex20Nodes.size(); ++n) {
      if (kHex20Nodes[n][2] != zeta) continue;
      local.push_back({kHex20Nodes[n][0], kHex20Nodes[n][1]});
      nodes.push_back(g.elements[static_cast<size_t>(e - 1)][n]);
    }
    std::vector<double> integral(nodes.size(), 0.0);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double u = gauss_x[a], v = gauss_x[b];
        Eigen::Vector3d dx_du = Eigen::Vector3d::Zero(), dx_dv = Eigen::Vector3d::Zero();
        std::vector<double> N(nodes.size());
        for (size_t k = 0; k < nodes.size(); ++k) {
          const double ui = local[k][0], vi = local[k][1];
          double dNu, dNv;
          if (ui != 0 && vi != 0) {  // corner
            N[k] = 0.25 * (1 + ui * u) * (1 + vi * v) * (ui * u + vi * v - 1);
            dNu = 0.25 * ui * (1 + vi * v) * (2 * ui * u + vi * v);
            dNv = 0.25 * vi * (1 + ui * u) * (ui * u + 2 * vi * v);
          } else if (ui == 0) {      // midside of an edge v = vi
            N[k] = 0.5 * (1 - u * u) * (1 + vi * v);
            dNu = -u * (1 + vi * v);
            dNv = 0.5 * vi * (1 - u * u);
          } else {                   // midside of an edge u = ui
            N[k] = 0.5 * (1 + ui * u) * (1 - v * v);
            dNu = 0.5 * ui * (1 - v * v);
            dNv = -v * (1 + ui * u);
          }
          const Eigen::Vector3d& x = g.p_nodes_m[static_cast<size_t>(nodes[k] - 1)];
          dx_du += dNu * x;
          dx_dv += dNv * x;
        }
        const double dA = dx_du.cross(dx_dv).norm() * gauss_w[a] * gauss_w[b];
        for (size_t k = 0; k < nodes.size(); ++k) integral[k] += N[k] * dA;
      }
    }
    for (size_t k = 0; k < nodes.size(); ++k) add(nodes[k], integral[k]);
  }
  return weights;
}

// One *EQUATION per direction: the reference node's displacement is the mean
// displacement of the section, u_ref = sum_i (w_i / A) u_i. A force on the
// reference node (the equation's dependent DOF) is thereby distributed over
// the section as a uniform traction: Abaqus' *DISTRIBUTING coupling with area
// weights, written out because ccx 2.20's *DISTRIBUTING only turns the force
// into nodal loads and, in our runs, left the reference node unconnected (u = 0).
void WriteMeanDisplacementEquations(std::ostringstream& out, int reference_node,
                                    const std::vector<std::pair<int, double>>& weights) {
  double area = 0.0;
  for (const auto& [n, w] : weights) area += w;
  for (int d = 1; d <= 3; ++d) {
    out << "*EQUATION\n" << weights.size() + 1 << "\n" << reference_node << ", " << d << ", 1.";
    for (size_t k = 0; k < weights.size(); ++k) {
      out << ((k + 1) % 4 == 0 ? "\n" : ", ") << weights[k].first << ", " << d << ", " << Number(-weights[k].second / area);
    }
    out << "\n";
  }
}

// A beam's clamp on a section in the plane x = x0 with centroid on the x axis:
// mean displacement and mean rotation zero, the section free to warp and to
// contract. Six homogeneous equations: sum w u = 0 (three directions),
// sum w y u_x = 0, sum w z u_x = 0 (bending rotations), sum w (y u_z - z u_y) = 0
// (torsion). Dependent DOFs: u_x of the midside nodes at phi = 0, 90, 180 deg,
// u_y at phi = 90 deg... chosen among the midside (positive-weight) nodes so that
// each equation has its own dependent DOF with a non-zero coefficient.
void WriteBeamClampEquations(std::ostringstream& out, const SolidGeometry& g,
                             const std::vector<std::pair<int, double>>& weights) {
  // Outer-surface midside nodes nearest the four compass points.
  const auto nearest = [&](double y, double z, int skip) {
    int best = -1;
    double best_distance = 1e300;
    for (size_t k = 0; k < weights.size(); ++k) {
      if (weights[k].second <= 0 || static_cast<int>(k) == skip) continue;
      const Eigen::Vector3d& p = g.p_nodes_m[static_cast<size_t>(weights[k].first - 1)];
      const double d = std::hypot(p.y() - y, p.z() - z);
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  };
  const auto y = [&](size_t k) { return g.p_nodes_m[static_cast<size_t>(weights[k].first - 1)].y(); };
  const auto z = [&](size_t k) { return g.p_nodes_m[static_cast<size_t>(weights[k].first - 1)].z(); };
  const int east = nearest(1, 0, -1), north = nearest(0, 1, -1), west = nearest(-1, 0, -1), south = nearest(0, -1, -1);
  struct Term {
    size_t k;
    int dof;
    double c;
  };
  const auto write = [&](int dependent, int dependent_dof, const std::vector<Term>& terms) {
    std::vector<Term> ordered;
    for (const Term& t : terms) {
      if (static_cast<int>(t.k) == dependent && t.dof == dependent_dof) ordered.insert(ordered.begin(), t);
      else if (t.c != 0.0) ordered.push_back(t);
    }
    out << "*EQUATION\n" << ordered.size() << "\n";
    for (size_t i = 0; i < ordered.size(); ++i) {
      out << weights[ordered[i].k].first << ", " << ordered[i].dof << ", " << Number(ordered[i].c)
          << ((i % 4 == 3 || i + 1 == ordered.size()) ? "\n" : ", ");
    }
  };
  double area = 0, Iz = 0, Iy = 0;
  for (size_t k = 0; k < weights.size(); ++k) {
    area += weights[k].second;
    Iz += weights[k].second * y(k) * y(k);
    Iy += weights[k].second * z(k) * z(k);
  }
  std::vector<Term> t;
  for (int d = 1; d <= 3; ++d) {
    t.clear();
    for (size_t k = 0; k < weights.size(); ++k) t.push_back({k, d, weights[k].second / area});
    write(d == 1 ? west : (d == 2 ? east : north), d, t);  // u_x, u_y, u_z means
  }
  t.clear();
  for (size_t k = 0; k < weights.size(); ++k) t.push_back({k, 1, weights[k].second * y(k) / Iz});
  write(east, 1, t);                                      // rotation about z
  t.clear();
  for (size_t k = 0; k < weights.size(); ++k) t.push_back({k, 1, weights[k].second * z(k) / Iy});
  write(north, 1, t);                                     // rotation about y
  t.clear();
  for (size_t k = 0; k < weights.size(); ++k) {
    t.push_back({k, 3, weights[k].second * y(k) / Iz});
    t.push_back({k, 2, -weights[k].second * z(k) / Iy});
  }
  write(south, 2, t);                                     // torsion
}

void CheckMesh(const TubeSolidMeshResolution& m, const std::string& what) {
  if (m.elements_around < 4 || m.elements_through_wall < 1 || !(m.max_element_length_m > 0.0)) {
    throw InputError(what + ": a tube mesh needs at least 4 elements around, 1 through the wall and an element "
                     "length > 0 m (got " + std::to_string(m.elements_around) + ", " +
                     std::to_string(m.elements_through_wall) + ", " + Number(m.max_element_length_m) + ")");
  }
}

void WriteMaterial(std::ostringstream& out, double E, double nu) {
  out << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << Number(E) << ", " << Number(nu) << "\n";
}

}  // namespace

CalculixSolidDeck CalculixTubeCantileverInput(const CalculixTubeCantilever& c) {
  CheckMesh(c.mesh, "tube cantilever");
  if (!(c.length_m > 0.0)) throw InputError("tube cantilever: length " + Number(c.length_m) + " m, expected > 0");
  int along = std::max(1, static_cast<int>(std::ceil(c.length_m / c.mesh.max_element_length_m - 1e-9)));
  if (c.clamped_clamped) along += along % 2;  // a section at mid-length
  std::vector<TubeStation> stations;
  for (int k = 0; k <= 2 * along; ++k) {
    stations.push_back({Eigen::Vector3d(c.length_m * k / (2 * along), 0, 0), Eigen::Vector3d::UnitY(),
                        Eigen::Vector3d::UnitZ()});
  }
  SolidGeometry g;
  const TubePart tube = AddTube(g, stations, false, c.tube.outer_radius_m - c.tube.wall_m, c.tube.outer_radius_m,
                                c.mesh.elements_around, c.mesh.elements_through_wall);
  CalculixSolidDeck deck;
  deck.node_count = static_cast<int>(g.p_nodes_m.size());
  deck.element_count = static_cast<int>(g.elements.size());
  const size_t load_section = c.clamped_clamped ? static_cast<size_t>(along / 2) : static_cast<size_t>(along);
  const double x_load = c.clamped_clamped ? 0.5 * c.length_m : c.length_m;
  const int tip = g.AddNode(Eigen::Vector3d(x_load, 0, 0));
  const int tip_rotation = g.AddNode(Eigen::Vector3d(x_load, 0, 0));
  deck.reference_nodes = {tip};

  std::ostringstream out;
  out << "** simchair: CHS " << Number(2e3 * c.tube.outer_radius_m) << "x" << Number(1e3 * c.tube.wall_m)
      << (c.clamped_clamped ? " clamped-clamped" : " cantilever") << ", L = " << Number(c.length_m)
      << " m, hex20 continuum\n*NODE, NSET=NALL\n";
  WriteNodes(out, g.p_nodes_m, 1, tip_rotation);
  WriteElements(out, g, tube.elements, c.element, "EALL");
  WriteNodeSet(out, "NTIP", {tip});
  WriteMaterial(out, c.youngs_modulus_Pa, c.poisson_ratio);
  out << "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n";
  if (c.rigid_load_section) {
    WriteNodeSet(out, "LOADSECTION", tube.section_nodes[load_section]);
    out << "*RIGID BODY, NSET=LOADSECTION, REF NODE=" << tip << ", ROT NODE=" << tip_rotation << "\n";
  } else {
    WriteMeanDisplacementEquations(out, tip, SectionWeights(g, tube.section_faces[load_section]));
  }
  std::vector<size_t> supported = {0};
  if (c.clamped_clamped) supported.push_back(static_cast<size_t>(along));
  std::vector<int> clamped_nodes;
  for (size_t section : supported) {
    if (c.root == CantileverRoot::kSectionMeanClamp) {
      WriteBeamClampEquations(out, g, SectionWeights(g, tube.section_faces[section]));
    } else {
      clamped_nodes.insert(clamped_nodes.end(), tube.section_nodes[section].begin(), tube.section_nodes[section].end());
    }
  }
  if (!clamped_nodes.empty()) {
    WriteNodeSet(out, "ROOT", clamped_nodes);
    out << "*BOUNDARY\nROOT, 1, 3\n";
  }
  if (!c.rigid_load_section) out << "*BOUNDARY\n" << tip_rotation << ", 1, 3\n";  // unused node held
  out << "*STEP\n*STATIC\n*CLOAD\n" << tip << ", 2, 1.\n*NODE PRINT, NSET=NTIP\nU\n*END STEP\n";
  const std::string text = out.str();
  deck.input = text;
  return deck;
}

CalculixSolidDeck CalculixPipeBeamCantileverInput(const CalculixTubeCantilever& c, int elements) {
  if (elements < 1 || !(c.length_m > 0.0)) throw InputError("pipe beam cantilever: need >= 1 element and L > 0");
  if (c.clamped_clamped) elements += elements % 2;  // a node at mid-length
  std::ostringstream out;
  out << "** simchair: CHS " << (c.clamped_clamped ? "clamped-clamped beam" : "cantilever")
      << " as B32R PIPE beams\n*NODE, NSET=NALL\n";
  for (int n = 0; n <= 2 * elements; ++n) out << n + 1 << ", " << Number(c.length_m * n / (2 * elements)) << ", 0, 0\n";
  out << "*ELEMENT, TYPE=B32R, ELSET=EALL\n";
  for (int e = 0; e < elements; ++e) out << e + 1 << ", " << 2 * e + 1 << ", " << 2 * e + 2 << ", " << 2 * e + 3 << "\n";
  const int tip = c.clamped_clamped ? elements + 1 : 2 * elements + 1;
  out << "*NSET, NSET=NTIP\n" << tip << "\n";
  WriteMaterial(out, c.youngs_modulus_Pa, c.poisson_ratio);
  out << "*BEAM SECTION, ELSET=EALL, MATERIAL=STEEL, SECTION=PIPE\n"
      << Number(c.tube.outer_radius_m) << ", " << Number(c.tube.wall_m) << "\n0, 0, 1\n";
  out << "*BOUNDARY\n1, 1, 6\n";
  if (c.clamped_clamped) out << 2 * elements + 1 << ", 1, 6\n";
  out << "*STEP\n*STATIC\n*CLOAD\n" << tip << ", 2, 1.\n*NODE PRINT, NSET=NTIP\nU\n*END STEP\n";
  CalculixSolidDeck deck;
  deck.input = out.str();
  deck.node_count = 2 * elements + 1;
  deck.element_count = elements;
  deck.reference_nodes = {tip};
  return deck;
}

double CalculixCantileverTipDeflection(const CalculixSolidDeck& deck, const std::string& work_dir) {
  const std::vector<CalculixDisplacementBlock> blocks = ParseCalculixDisplacements(RunCalculix(deck.input, work_dir));
  const CalculixDisplacementBlock& b = blocks.front();
  for (size_t r = 0; r < b.nodes.size(); ++r) {
    if (b.nodes[r] == deck.reference_nodes.front()) return b.u_m[r].y();
  }
  throw SolverError("ccx .dat in " + work_dir + " has no displacement of the tip node");
}

CalculixSolidDeck CalculixSolidGuideRingInput(const GuideRingSteelParameters& steel,
                                              const std::vector<double>& load_theta_rad,
                                              const CalculixSolidRingOptions& options) {
  CheckMesh(options.ring_mesh, "solid ring mesh (ring)");
  CheckMesh(options.foot_mesh, "solid ring mesh (feet)");
  if (steel.foot_support != GuideRingSteelParameters::FootSupport::kClamped) {
    throw InputError("[guide_ring.steel].foot_support: the CalculiX continuum model has clamped feet only");
  }
  if (!(steel.radius_m > 0) || steel.feet < 3 || !(steel.foot_length_m > 0)) {
    throw InputError("[guide_ring.steel]: the continuum model needs radius > 0 m, feet >= 3, foot_length > 0 m");
  }
  const CircularTubeDimensions ring = CircularTubeDimensionsOf(steel.ring_section, "[guide_ring.steel].ring_section");
  const CircularTubeDimensions foot = CircularTubeDimensionsOf(steel.foot_section, "[guide_ring.steel].foot_section");
  const double nu = steel.youngs_modulus_Pa / (2.0 * steel.shear_modulus_Pa) - 1.0;
  const double segment = 2.0 * kPi / steel.feet;
  const double merge = 1e-9 * segment;

  // Element-end angles: every foot, every load angle, the rest evenly divided.
  std::vector<double> required;
  for (int f = 0; f <= steel.feet; ++f) required.push_back(f * segment);
  for (double t : load_theta_rad) {
    if (!(t >= -merge && t <= segment + merge)) {
      throw InputError("solid ring model: load angle " + Number(t * 180 / kPi) + " deg outside segment 0 (0 .. " +
                       Number(segment * 180 / kPi) + " deg)");
    }
    required.push_back(std::clamp(t, 0.0, segment));
  }
  std::sort(required.begin(), required.end());
  std::vector<double> ends;  // [0, 2 pi)
  for (size_t k = 0; k + 1 < required.size(); ++k) {
    const double a = required[k], b = required[k + 1];
    if (b - a <= merge) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) * steel.radius_m /
                                                                   options.ring_mesh.max_element_length_m - 1e-9)));
    for (int p = 0; p < pieces; ++p) ends.push_back(a + (b - a) * p / pieces);
  }
  std::vector<TubeStation> ring_stations;
  const auto ring_station = [&](double theta) {
    return TubeStation{steel.radius_m * RingRadialUnit(theta), RingRadialUnit(theta), Eigen::Vector3d::UnitZ()};
  };
  for (size_t k = 0; k < ends.size(); ++k) {
    const double next = k + 1 < ends.size() ? ends[k + 1] : 2.0 * kPi;
    ring_stations.push_back(ring_station(ends[k]));
    ring_stations.push_back(ring_station(0.5 * (ends[k] + next)));
  }
  const auto section_at = [&](double theta) {  // ring section c lies at ends[c]
    for (size_t k = 0; k < ends.size(); ++k) {
      if (std::abs(ends[k] - theta) <= merge || std::abs(ends[k] + 2.0 * kPi - theta) <= merge) {
        return static_cast<int>(k);
      }
    }
    throw SolverError("solid ring model: no ring section at " + Number(theta * 180 / kPi) + " deg");
  };

  SolidGeometry g;
  const TubePart ring_part = AddTube(g, ring_stations, true, ring.outer_radius_m - ring.wall_m, ring.outer_radius_m,
                                     options.ring_mesh.elements_around, options.ring_mesh.elements_through_wall);
  std::vector<TubePart> feet;
  const int foot_along = std::max(
      1, static_cast<int>(std::ceil(steel.foot_length_m / options.foot_mesh.max_element_length_m - 1e-9)));
  for (int f = 0; f < steel.feet; ++f) {
    const double theta = f * segment;
    std::vector<TubeStation> stations;
    for (int k = 0; k <= 2 * foot_along; ++k) {
      Eigen::Vector3d centre = steel.radius_m * RingRadialUnit(theta);
      centre.z() = steel.foot_length_m * k / (2 * foot_along);
      stations.push_back({centre, RingRadialUnit(theta), RingTangentialUnit(theta)});
    }
    feet.push_back(AddTube(g, stations, false, foot.outer_radius_m - foot.wall_m, foot.outer_radius_m,
                           options.foot_mesh.elements_around, options.foot_mesh.elements_through_wall));
  }
  CalculixSolidDeck deck;
  deck.node_count = static_cast<int>(g.p_nodes_m.size());
  deck.element_count = static_cast<int>(g.elements.size());
  std::vector<int> joint_reference;
  std::vector<int> joint_rotation;
  for (int f = 0; f < steel.feet; ++f) {
    joint_reference.push_back(g.AddNode(steel.radius_m * RingRadialUnit(f * segment)));
    joint_rotation.push_back(g.AddNode(steel.radius_m * RingRadialUnit(f * segment)));
  }
  struct LoadSection {
    int reference_node;
    int rotation_node;  // used by rigid_load_sections only
    int section;    // ring section; -1 at a foot (load on the joint's reference node)
  };
  std::vector<LoadSection> load_sections;
  for (double t : load_theta_rad) {
    const double theta = std::clamp(t, 0.0, segment);
    if (theta <= merge || theta >= segment - merge) {
      load_sections.push_back({joint_reference[theta <= merge ? 0 : 1 % steel.feet], -1, -1});
    } else {
      const int reference = g.AddNode(steel.radius_m * RingRadialUnit(theta));
      const int rotation = options.rigid_load_sections ? g.AddNode(steel.radius_m * RingRadialUnit(theta)) : -1;
      load_sections.push_back({reference, rotation, section_at(theta)});
    }
    deck.reference_nodes.push_back(load_sections.back().reference_node);
  }

  std::ostringstream out;
  out << "** simchair guide ring as hex20 tubes: ring " << steel.ring_section << " R = " << Number(steel.radius_m)
      << " m, " << steel.feet << " feet " << steel.foot_section << " L = " << Number(steel.foot_length_m)
      << " m, rigid joints on the ring's centre line, feet clamped at the upper end section\n*NODE, NSET=NALL\n";
  WriteNodes(out, g.p_nodes_m, 1, static_cast<int>(g.p_nodes_m.size()));
  WriteElements(out, g, ring_part.elements, options.element, "RING");
  std::vector<int> foot_elements;
  for (const TubePart& p : feet) foot_elements.insert(foot_elements.end(), p.elements.begin(), p.elements.end());
  WriteElements(out, g, foot_elements, options.element, "FEET");
  WriteNodeSet(out, "LOADREF", deck.reference_nodes);
  std::vector<int> clamped;
  for (const TubePart& p : feet) clamped.insert(clamped.end(), p.section_nodes.back().begin(), p.section_nodes.back().end());
  WriteNodeSet(out, "FOOTTOPS", clamped);
  WriteMaterial(out, steel.youngs_modulus_Pa, nu);
  out << "*SOLID SECTION, ELSET=RING, MATERIAL=STEEL\n*SOLID SECTION, ELSET=FEET, MATERIAL=STEEL\n";
  for (int f = 0; f < steel.feet; ++f) {
    std::vector<int> joint = ring_part.section_nodes[static_cast<size_t>(section_at(f * segment))];
    const auto& foot_end = feet[static_cast<size_t>(f)].section_nodes.front();
    joint.insert(joint.end(), foot_end.begin(), foot_end.end());
    const std::string name = "JOINT" + std::to_string(f);
    WriteNodeSet(out, name, joint);
    out << "*RIGID BODY, NSET=" << name << ", REF NODE=" << joint_reference[static_cast<size_t>(f)]
        << ", ROT NODE=" << joint_rotation[static_cast<size_t>(f)] << "\n";
  }
  for (size_t p = 0; p < load_sections.size(); ++p) {
    if (load_sections[p].section < 0) continue;
    if (options.rigid_load_sections) {
      const std::string name = "LOADSECTION" + std::to_string(p);
      WriteNodeSet(out, name, ring_part.section_nodes[static_cast<size_t>(load_sections[p].section)]);
      out << "*RIGID BODY, NSET=" << name << ", REF NODE=" << load_sections[p].reference_node
          << ", ROT NODE=" << load_sections[p].rotation_node << "\n";
      continue;
    }
    WriteMeanDisplacementEquations(
        out, load_sections[p].reference_node,
        SectionWeights(g, ring_part.section_faces[static_cast<size_t>(load_sections[p].section)]));
  }
  out << "*BOUNDARY\nFOOTTOPS, 1, 3\n";
  for (size_t p = 0; p < load_theta_rad.size(); ++p) {
    const double theta = std::clamp(load_theta_rad[p], 0.0, segment);
    const Eigen::Vector3d radial = RingRadialUnit(theta);
    for (const Eigen::Vector3d& force : {radial, Eigen::Vector3d(Eigen::Vector3d::UnitZ())}) {
      out << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
      for (int d = 0; d < 3; ++d) out << load_sections[p].reference_node << ", " << d + 1 << ", " << Number(force(d)) << "\n";
      out << "*NODE PRINT, NSET=LOADREF\nU\n*END STEP\n";
    }
  }
  deck.input = out.str();
  return deck;
}

std::vector<Eigen::Matrix2d> CalculixSolidGuideRingK1(const GuideRingSteelParameters& steel,
                                                      const std::vector<double>& load_theta_rad,
                                                      const CalculixSolidRingOptions& options,
                                                      const std::string& work_dir) {
  const CalculixSolidDeck deck = CalculixSolidGuideRingInput(steel, load_theta_rad, options);
  const std::vector<CalculixDisplacementBlock> blocks = ParseCalculixDisplacements(RunCalculix(deck.input, work_dir));
  if (blocks.size() != 2 * load_theta_rad.size()) {
    throw SolverError("ccx .dat in " + work_dir + ": " + std::to_string(blocks.size()) + " displacement blocks, " +
                      std::to_string(2 * load_theta_rad.size()) + " expected");
  }
  std::vector<Eigen::Matrix2d> k1;
  for (size_t p = 0; p < load_theta_rad.size(); ++p) {
    k1.push_back(CalculixRingK1(blocks[2 * p], blocks[2 * p + 1], deck.reference_nodes[p], load_theta_rad[p],
                                "solid ring model in " + work_dir + ", load point " + std::to_string(p)));
  }
  return k1;
}

}  // namespace simchair
