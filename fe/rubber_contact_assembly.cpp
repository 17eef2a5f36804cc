#include "fe/rubber_contact_assembly.h"

#include <algorithm>
#include <cstddef>

namespace simchair::rubber_contact {
namespace {

// A global DOF's row (and column) in the assembled system, -1 if dropped.
struct DofRows {
  const std::vector<int>* map;  // null: every DOF, in place
  int operator()(int global) const { return map ? (*map)[global] : global; }
};

// The triplets of one element's or contact point's 2N x 2N block over its N nodes.
template <std::size_t N, typename Block>
void AddBlock(const std::array<int, N>& nodes, const Block& K_local, const DofRows& rows,
              std::vector<Eigen::Triplet<double>>* triplets) {
  for (std::size_t a = 0; a < N; ++a) {
    for (int i = 0; i < 2; ++i) {
      const int row = rows(2 * nodes[a] + i);
      if (row < 0) continue;
      for (std::size_t b = 0; b < N; ++b)
        for (int j = 0; j < 2; ++j) {
          const int col = rows(2 * nodes[b] + j);
          if (col >= 0) triplets->emplace_back(row, col, K_local(2 * a + i, 2 * b + j));
        }
    }
  }
}

// Scratch of the element loop, reused from one element to the next.
struct ElementScratch {
  T6Vector fe;
  T6Matrix Ke;
  T6MixedTangent mixed;
};

// One element's force fe (and with `tangent` its Ke); two-field with a
// pressure p_e, whose pressure row mu r_p,e is returned and whose g_e goes to
// *g_e. False: inverted.
bool ElementForce(const RubberContactProblem& p, const T6ReferenceData& element, const T6Vector& ue,
                  const double* p_e, bool tangent, ElementScratch* w, double* pressure_row, T6Vector* g_e) {
  if (!p_e) {
    if (tangent) return T6ForceAndTangent(element, p.material, ue, &w->fe, &w->Ke);
    return T6InternalForce<double>(element, p.material, ue, &w->fe);
  }
  const double V = element.volume;
  if (tangent) {
    if (!T6MixedForceAndTangent(element, p.material, ue, *p_e, &w->mixed)) return false;
    w->fe = w->mixed.f_u;
    w->Ke = w->mixed.K_uu + (p.material.bulk_modulus_Pa / V) * w->mixed.g * w->mixed.g.transpose();
    if (g_e) *g_e = w->mixed.g;
  } else {
    if (!T6MixedInternalForce<double>(element, p.material, ue, *p_e, &w->fe, &w->mixed.volume)) return false;
  }
  *pressure_row = p.material.ShearModulus_Pa() * (w->mixed.volume - V - V * *p_e / p.material.bulk_modulus_Pa);
  return true;
}

bool AssembleElements(const RubberContactProblem& p, const std::vector<T6ReferenceData>& elements,
                      const Eigen::VectorXd& u, const Eigen::VectorXd* pressures_Pa, const DofRows& rows,
                      Eigen::VectorXd* full, std::vector<Eigen::Triplet<double>>* triplets,
                      Eigen::VectorXd* pressure_rows, std::vector<T6Vector>* g) {
  ElementScratch w;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& t = p.mesh.triangles[e];
    const Eigen::Index ie = static_cast<Eigen::Index>(e);
    if (!ElementForce(p, elements[e], ElementDisplacement(u, t), pressures_Pa ? &(*pressures_Pa)(ie) : nullptr,
                      triplets != nullptr, &w, pressures_Pa ? &(*pressure_rows)(ie) : nullptr,
                      g ? &(*g)[e] : nullptr)) {
      return false;
    }
    for (int a = 0; a < 6; ++a) full->segment<2>(2 * t[a]) += w.fe.segment<2>(2 * a);
    if (triplets) AddBlock(t, w.Ke, rows, triplets);
  }
  return true;
}

void AssembleContact(const RubberContactProblem& p, const RigidIndenter& indenter, const ContactParameters& par,
                     const std::vector<ContactPoint>& points, const IndenterPose& pose,
                     const Eigen::VectorXd& u, const DofRows& rows, Eigen::VectorXd* full,
                     std::vector<Eigen::Triplet<double>>* triplets) {
  Eigen::Matrix<double, 6, 1> rc;
  Eigen::Matrix<double, 6, 6> Kc;
  for (const auto& cp : points) {
    Eigen::Matrix<double, 3, 2> x_edge;
    for (int i = 0; i < 3; ++i)
      x_edge.row(i) = (p.mesh.nodes_m[cp.nodes[i]] + u.segment<2>(2 * cp.nodes[i])).transpose();
    ContactPointResidualAndTangent(cp, indenter, pose, par, x_edge, &rc,
                                   triplets ? &Kc : nullptr, nullptr);
    for (int i = 0; i < 3; ++i) full->segment<2>(2 * cp.nodes[i]) += rc.segment<2>(2 * i);
    if (triplets) AddBlock(cp.nodes, Kc, rows, triplets);
  }
}

}  // namespace

// K from the triplets through the kept pattern, or (first call, or the
// pattern changed) by setFromTriplets, recording the pattern.
void TangentFromTriplets(const std::vector<Eigen::Triplet<double>>& triplets, Eigen::Index n_rows,
                         TangentPattern* pattern, Eigen::SparseMatrix<double>* K) {
  if (pattern && pattern->slot.size() == triplets.size() && pattern->K.rows() == n_rows) {
    Eigen::SparseMatrix<double>& P = pattern->K;
    double* values = P.valuePtr();
    const int* rows = P.innerIndexPtr();
    std::fill(values, values + P.nonZeros(), 0.0);
    bool same = true;
    for (std::size_t k = 0; k < triplets.size() && same; ++k) {
      const int slot = pattern->slot[k];
      same = rows[slot] == triplets[k].row() && pattern->column[k] == triplets[k].col();
      values[slot] += triplets[k].value();
    }
    if (same) {
      *K = P;
      return;
    }
  }
  K->resize(n_rows, n_rows);
  K->setFromTriplets(triplets.begin(), triplets.end());
  if (!pattern) return;
  pattern->K = *K;
  pattern->slot.resize(triplets.size());
  pattern->column.resize(triplets.size());
  for (std::size_t k = 0; k < triplets.size(); ++k) {
    const int c = triplets[k].col();
    const int* begin = K->innerIndexPtr() + K->outerIndexPtr()[c];
    const int* end = K->innerIndexPtr() + K->outerIndexPtr()[c + 1];
    pattern->slot[k] = static_cast<int>(std::lower_bound(begin, end, triplets[k].row()) - K->innerIndexPtr());
    pattern->column[k] = c;
  }
}

T6Coordinates ElementCoordinates(const TriangleMesh6& mesh, const std::array<int, 6>& t) {
  T6Coordinates X;
  for (int a = 0; a < 6; ++a) X.row(a) = mesh.nodes_m[t[a]].transpose();
  return X;
}

T6Vector ElementDisplacement(const Eigen::VectorXd& u, const std::array<int, 6>& t) {
  T6Vector ue;
  for (int a = 0; a < 6; ++a) ue.segment<2>(2 * a) = u.segment<2>(2 * t[a]);
  return ue;
}

bool Assemble(const AssemblyModel& model, const IndenterPose& pose, const Eigen::VectorXd& u, double s,
              const AssemblyOptions& options, const AssemblyOutput& out) {
  const RubberContactProblem& p = model.problem;
  const std::vector<T6ReferenceData>& elements = model.elements;
  const std::vector<ContactPoint>& points = model.points;
  const ObstaclePoints& obstacle_points = model.obstacle_points;
  const std::vector<int>* map = options.map;
  const Eigen::Index n_rows = map ? options.n_rows : u.size();
  const Eigen::VectorXd* pressures_Pa = options.pressures_Pa;
  Eigen::VectorXd* r = out.residual;
  Eigen::SparseMatrix<double>* K = out.tangent;
  std::vector<T6Vector>* g = out.g;
  TangentPattern* pattern = out.pattern;
  Eigen::VectorXd full = Eigen::VectorXd::Zero(u.size());
  std::vector<Eigen::Triplet<double>> triplets;
  std::size_t n_points = points.size();
  for (const auto& o : obstacle_points) n_points += o.size();
  if (K) triplets.reserve(elements.size() * (pressures_Pa ? 169 : 144) + n_points * 36);
  const DofRows rows{map};
  Eigen::VectorXd pressure_rows(pressures_Pa ? static_cast<Eigen::Index>(elements.size()) : 0);
  if (K && g) g->resize(elements.size());
  std::vector<Eigen::Triplet<double>>* const tangent = K ? &triplets : nullptr;
  if (!AssembleElements(p, elements, u, pressures_Pa, rows, &full, tangent, &pressure_rows, K ? g : nullptr)) {
    return false;
  }
  if (p.indenter) {
    AssembleContact(p, p.indenter->indenter, p.indenter->contact, points, pose, u, rows, &full, tangent);
    ContactParameters frictionless = p.indenter->contact;
    frictionless.friction = 0.0;
    for (size_t k = 0; k < obstacle_points.size(); ++k) {
      const RigidObstacle& ob = p.indenter->obstacles[k];
      AssembleContact(p, ob.shape, frictionless, obstacle_points[k], {ob.centre_m, 0.0}, u, rows, &full, tangent);
    }
  }
  if (p.external_force.size() == full.size()) full -= s * p.external_force;
  r->resize(n_rows + pressure_rows.size());
  if (map) {
    for (Eigen::Index k = 0; k < full.size(); ++k)
      if ((*map)[k] >= 0) (*r)((*map)[k]) = full(k);
  } else {
    r->head(full.size()) = full;
  }
  r->tail(pressure_rows.size()) = pressure_rows;
  if (K) TangentFromTriplets(triplets, n_rows, pattern, K);
  return true;
}

}  // namespace simchair::rubber_contact
