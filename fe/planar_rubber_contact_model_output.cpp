// The output of PlanarRubberContactModel's converged state
// (planar_rubber_contact_model.h): the indenter's force, the contact points'
// tractions and the contact width, the reactions, the volumes, and the
// deformed grid for ParaView.
#include "fe/planar_rubber_contact_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "fe/rubber_contact_assembly.h"

namespace simchair {

using rubber_contact::ElementDisplacement;
using rubber_contact::ForEachContactState;

Eigen::Vector3d PlanarRubberContactModel::IndenterForce_N() const {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  const auto states = ContactStates();
  for (size_t i = 0; i < states.size(); ++i) f -= contact_points_[i].weight * states[i].traction_Pa;
  return Eigen::Vector3d(f.x(), f.y(), 0.0);
}

// The points pressed beyond 20 x the contact's smoothing pressure are in contact.
double PlanarRubberContactModel::ContactWidth_m(const Eigen::Vector3d& approach, bool mirrored) const {
  if (!problem_.indenter) return 0.0;
  const Eigen::Vector2d across(-approach.y(), approach.x());
  double lo = 1e300, hi = -1e300;
  for (const auto& st : ContactStates()) {
    if (st.pressure_Pa <= 20.0 * problem_.indenter->contact.smoothing_Pa) continue;
    const double c = st.position_m.dot(across);
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  if (mirrored) return hi >= lo ? 2.0 * std::max(std::abs(hi), std::abs(lo)) : 0.0;
  return hi >= lo ? hi - lo : 0.0;
}

std::vector<ContactPointState> PlanarRubberContactModel::ContactStates() const {
  std::vector<ContactPointState> states(contact_points_.size());
  if (!problem_.indenter) return states;
  // The traction follows from multiplier and gap; `slipping` is the one of
  // the increment that produced this state (committed with it).
  std::size_t k = 0;
  ForEachContactState(problem_, contact_points_, u_, PoseAt(load_factor_),
                      [&](const ContactPoint& cp, const Eigen::Vector2d&, const ContactPointState& st) {
                        states[k] = st;
                        states[k].slipping = cp.slipping;
                        ++k;
                      });
  return states;
}

Eigen::VectorXd PlanarRubberContactModel::ReactionForces() const {
  Eigen::VectorXd r;
  EvaluateFull(u_, load_factor_, &r, nullptr);
  return r;
}

double PlanarRubberContactModel::ReferenceVolume() const {
  double v = 0.0;
  for (const auto& e : elements_) v += e.volume;
  return v;
}

double PlanarRubberContactModel::Volume() const {
  double v = 0.0;
  for (size_t e = 0; e < elements_.size(); ++e) {
    const T6Vector ue = ElementDisplacement(u_, problem_.mesh.triangles[e]);
    v += elements_[e].volume * T6Stresses(elements_[e], problem_.material, ue).dilatation;
  }
  return v;
}

ElementDistortion PlanarRubberContactModel::MostDistortedElement() const {
  ElementDistortion worst;
  const auto& mesh = problem_.mesh;
  for (size_t e = 0; e < elements_.size(); ++e) {
    const T6Vector ue = ElementDisplacement(u_, mesh.triangles[e]);
    double ratio = 1.0, min_J = 1e300;
    for (int g = 0; g < kT6GaussPoints; ++g) {
      const Eigen::Matrix3d F = T6DeformationGradient<double>(elements_[e], g, ue);
      const Eigen::Matrix2d C = F.topLeftCorner<2, 2>().transpose() * F.topLeftCorner<2, 2>();
      const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(C).eigenvalues();
      ratio = std::max(ratio, std::sqrt(ev(1) / std::max(ev(0), 1e-300)));
      min_J = std::min(min_J, F.determinant());
    }
    if (ratio <= worst.stretch_ratio) continue;
    worst.element = static_cast<int>(e);
    worst.stretch_ratio = ratio;
    worst.min_jacobian = min_J;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (int a = 0; a < 3; ++a) centroid += (mesh.nodes_m[mesh.triangles[e][a]] + u_.segment<2>(2 * mesh.triangles[e][a])) / 3.0;
    worst.position_m << centroid, 0.0;
  }
  return worst;
}

VtkUnstructuredGrid PlanarRubberContactModel::DeformedGrid() const {
  const auto& mesh = problem_.mesh;
  VtkUnstructuredGrid g;
  const Eigen::Index n = static_cast<Eigen::Index>(mesh.nodes_m.size());
  g.points.resize(n, 3);
  VtkField disp{"displacement_m", Eigen::MatrixXd::Zero(n, 3)};
  for (Eigen::Index k = 0; k < n; ++k) {
    g.points.row(k) << mesh.nodes_m[k].x() + u_(2 * k), mesh.nodes_m[k].y() + u_(2 * k + 1), 0.0;
    disp.values.row(k) << u_(2 * k), u_(2 * k + 1), 0.0;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(mesh.triangles.size());
  VtkField vm{"von_Mises_Pa", Eigen::MatrixXd::Zero(m, 1)}, pr{"pressure_Pa", Eigen::MatrixXd::Zero(m, 1)};
  for (Eigen::Index e = 0; e < m; ++e) {
    const auto& t = mesh.triangles[e];
    g.cells.emplace_back(t.begin(), t.end());
    g.cell_types.push_back(VtkCellType::kQuadraticTriangle);
    const T6StressResult sr = T6Stresses(elements_[e], problem_.material, ElementDisplacement(u_, t));
    vm.values(e, 0) = sr.von_mises_Pa;
    pr.values(e, 0) = sr.pressure_Pa;
  }
  // The deformed points stay Float64; the fields are for colouring and
  // warping a picture (the curves' numbers are in the CSV tables), so single
  // precision: a full reference run stays under 30 MB (issue 15).
  for (VtkField* f : {&disp, &vm, &pr}) f->precision = VtkPrecision::kFloat32;
  g.point_data.push_back(std::move(disp));
  g.cell_data.push_back(std::move(vm));
  g.cell_data.push_back(std::move(pr));
  return g;
}

}  // namespace simchair
