#include "fe/segment_contact_assembly.h"

#include <cstddef>

namespace simchair::segment_contact {
namespace {

struct DofRows {
  const std::vector<int>* map;
  int operator()(int global) const { return map ? (*map)[global] : global; }
};

template <std::size_t N, typename Block>
void AddBlock(const std::array<int, N>& nodes, const Block& K_local, const DofRows& rows,
              std::vector<Eigen::Triplet<double>>* triplets) {
  for (std::size_t a = 0; a < N; ++a)
    for (int i = 0; i < 3; ++i) {
      const int row = rows(3 * nodes[a] + i);
      if (row < 0) continue;
      for (std::size_t b = 0; b < N; ++b)
        for (int j = 0; j < 3; ++j) {
          const int col = rows(3 * nodes[b] + j);
          if (col >= 0) triplets->emplace_back(row, col, K_local(3 * a + i, 3 * b + j));
        }
    }
}

// One element's force (and K); two-field with p_e: its pressure row
// mu (v_e - V_e - V_e p_e / K) and g_e. False: inverted.
bool ElementForce(const SegmentRubberProblem& p, const Wedge15ReferenceData& d, const Wedge15Vector& ue,
                  const double* p_e, bool tangent, Wedge15Tangent* t, double* pressure_row) {
  const HyperelasticMaterial& m = p.material;
  if (tangent) {
    if (!Wedge15ForceAndTangent(d, m, ue, p_e, t)) return false;
    if (p_e) t->K.noalias() += (m.bulk_modulus_Pa / d.volume) * t->g * t->g.transpose();
  } else if (!Wedge15InternalForce(d, m, ue, p_e, &t->f, &t->volume)) {
    return false;
  }
  if (p_e) *pressure_row = m.ShearModulus_Pa() * (t->volume - d.volume - d.volume * *p_e / m.bulk_modulus_Pa);
  return true;
}

bool AssembleElements(const AssemblyModel& model, const Eigen::VectorXd& u, const Eigen::VectorXd* pressures,
                      const DofRows& rows, Eigen::VectorXd* full, std::vector<Eigen::Triplet<double>>* triplets,
                      Eigen::VectorXd* pressure_rows, std::vector<Wedge15Vector>* g) {
  const auto& wedges = model.problem.mesh.wedges;
  Wedge15Tangent t;
  for (std::size_t e = 0; e < model.elements.size(); ++e) {
    const Eigen::Index ie = static_cast<Eigen::Index>(e);
    if (!ElementForce(model.problem, model.elements[e], ElementDisplacement(u, wedges[e]),
                      pressures ? &(*pressures)(ie) : nullptr, triplets != nullptr, &t,
                      pressures ? &(*pressure_rows)(ie) : nullptr))
      return false;
    for (int a = 0; a < 15; ++a) full->segment<3>(3 * wedges[e][a]) += t.f.segment<3>(3 * a);
    if (triplets) AddBlock(wedges[e], t.K, rows, triplets);
    if (g && triplets) (*g)[e] = t.g;
  }
  return true;
}

void AssembleSurface(const SegmentRubberProblem& p, const RigidHead& head, const ContactParameters& par,
                     const std::vector<SurfacePoint>& points, const HeadPose& pose, const Eigen::VectorXd& u,
                     const DofRows& rows, Eigen::VectorXd* full, std::vector<Eigen::Triplet<double>>* triplets) {
  Eigen::Matrix<double, 24, 1> r;
  Eigen::Matrix<double, 24, 24> K;
  Eigen::Matrix<double, 8, 3> x;
  for (const auto& sp : points) {
    for (int a = 0; a < 8; ++a) x.row(a) = (p.mesh.nodes_m[sp.nodes[a]] + u.segment<3>(3 * sp.nodes[a])).transpose();
    SurfacePointResidualAndTangent(sp, head, pose, par, x, &r, triplets ? &K : nullptr, nullptr);
    for (int a = 0; a < 8; ++a) full->segment<3>(3 * sp.nodes[a]) += r.segment<3>(3 * a);
    if (triplets) AddBlock(sp.nodes, K, rows, triplets);
  }
}

}  // namespace

Wedge15Vector ElementDisplacement(const Eigen::VectorXd& u, const std::array<int, 15>& w) {
  Wedge15Vector ue;
  for (int a = 0; a < 15; ++a) ue.segment<3>(3 * a) = u.segment<3>(3 * w[a]);
  return ue;
}

bool Assemble(const AssemblyModel& model, const HeadPose& pose, const Eigen::VectorXd& u,
              const rubber_contact::AssemblyOptions& options, const AssemblyOutput& out) {
  const SegmentRubberProblem& p = model.problem;
  const std::vector<int>* map = options.map;
  const Eigen::Index n_rows = map ? options.n_rows : u.size();
  const Eigen::VectorXd* pressures = options.pressures_Pa;
  Eigen::VectorXd full = Eigen::VectorXd::Zero(u.size());
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<Eigen::Triplet<double>>* const tangent = out.tangent ? &triplets : nullptr;
  std::size_t n_points = model.points.size();
  for (const auto& o : model.obstacle_points) n_points += o.size();
  if (tangent) triplets.reserve(model.elements.size() * 45 * 45 + n_points * 24 * 24);
  const DofRows rows{map};
  Eigen::VectorXd pressure_rows(pressures ? static_cast<Eigen::Index>(model.elements.size()) : 0);
  if (tangent && out.g) out.g->resize(model.elements.size());
  if (!AssembleElements(model, u, pressures, rows, &full, tangent, &pressure_rows, out.g)) return false;
  if (p.head) {
    AssembleSurface(p, p.head->head, p.head->contact, model.points, pose, u, rows, &full, tangent);
    ContactParameters frictionless = p.head->contact;
    frictionless.friction = 0.0;
    for (std::size_t k = 0; k < model.obstacle_points.size(); ++k) {
      const SegmentObstacle& ob = p.head->obstacles[k];
      AssembleSurface(p, ob.shape, frictionless, model.obstacle_points[k], {ob.centre_m, 0.0}, u, rows, &full, tangent);
    }
  }
  out.residual->resize(n_rows + pressure_rows.size());
  if (map) {
    for (Eigen::Index k = 0; k < full.size(); ++k)
      if ((*map)[k] >= 0) (*out.residual)((*map)[k]) = full(k);
  } else {
    out.residual->head(full.size()) = full;
  }
  out.residual->tail(pressure_rows.size()) = pressure_rows;
  if (out.tangent) rubber_contact::TangentFromTriplets(triplets, n_rows, out.pattern, out.tangent);
  return true;
}

}  // namespace simchair::segment_contact
