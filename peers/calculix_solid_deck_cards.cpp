#include "peers/calculix_solid_deck_cards.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace simchair::calculix_solid {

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

}  // namespace simchair::calculix_solid
