// The output of SegmentRubberContactModel's converged state
// (segment_rubber_contact_model.h): the head's force, the surface points'
// tractions and the contact width, the volumes, the most distorted element
// and the deformed grid for ParaView (quadratic wedges, von Mises per cell).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "fe/segment_contact_assembly.h"
#include "fe/segment_rubber_contact_model.h"

namespace simchair {

using segment_contact::ElementDisplacement;
using segment_contact::ForEachHeadState;

std::vector<SurfacePointState> SegmentRubberContactModel::ContactStates() const {
  std::vector<SurfacePointState> states(contact_points_.size());
  if (!problem_.head) return states;
  size_t k = 0;
  ForEachHeadState(problem_, contact_points_, u_, PoseAt(load_factor_),
                   [&](const SurfacePoint& sp, const Eigen::Vector3d&, const SurfacePointState& st) {
                     states[k] = st;
                     states[k].slipping = sp.slipping;
                     ++k;
                   });
  return states;
}

Eigen::Vector3d SegmentRubberContactModel::IndenterForce_N() const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  const auto states = ContactStates();
  for (size_t i = 0; i < states.size(); ++i) f -= contact_points_[i].weight * states[i].traction_Pa;
  return f;
}

// The points pressed beyond 20 x the smoothing pressure are in contact; the
// chord across the approach in the section plane (X), as the planar model's.
double SegmentRubberContactModel::ContactWidth_m(const Eigen::Vector3d& approach, bool mirrored) const {
  if (!problem_.head) return 0.0;
  const Eigen::Vector3d across = Eigen::Vector3d::UnitX() - approach * approach.x();
  double lo = 1e300, hi = -1e300;
  for (const auto& st : ContactStates()) {
    if (st.pressure_Pa <= 20.0 * problem_.head->contact.smoothing_Pa) continue;
    const double c = st.position_m.dot(across);
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  if (hi < lo) return 0.0;
  return mirrored ? 2.0 * std::max(std::abs(hi), std::abs(lo)) : hi - lo;
}

double SegmentRubberContactModel::ReferenceVolume() const {
  double v = 0.0;
  for (const auto& e : elements_) v += e.volume;
  return v;
}

double SegmentRubberContactModel::Volume() const {
  double v = 0.0;
  for (size_t e = 0; e < elements_.size(); ++e)
    v += elements_[e].volume *
         Wedge15Stresses(elements_[e], problem_.material, ElementDisplacement(u_, problem_.mesh.wedges[e])).dilatation;
  return v;
}

ElementDistortion SegmentRubberContactModel::MostDistortedElement() const {
  ElementDistortion worst;
  const auto& mesh = problem_.mesh;
  for (size_t e = 0; e < elements_.size(); ++e) {
    const Wedge15Vector ue = ElementDisplacement(u_, mesh.wedges[e]);
    double ratio = 1.0, min_J = 1e300;
    for (int g = 0; g < kWedge15GaussPoints; ++g) {
      const Eigen::Matrix3d F = Wedge15DeformationGradient(elements_[e], g, ue);
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(F.transpose() * F).eigenvalues();
      ratio = std::max(ratio, std::sqrt(ev(2) / std::max(ev(0), 1e-300)));
      min_J = std::min(min_J, F.determinant());
    }
    if (ratio <= worst.stretch_ratio) continue;
    worst.element = static_cast<int>(e);
    worst.stretch_ratio = ratio;
    worst.min_jacobian = min_J;
    worst.position_m.setZero();
    for (int a = 0; a < 6; ++a)
      worst.position_m += (mesh.nodes_m[mesh.wedges[e][a]] + u_.segment<3>(3 * mesh.wedges[e][a])) / 6.0;
  }
  return worst;
}

VtkUnstructuredGrid SegmentRubberContactModel::DeformedGrid() const {
  const auto& mesh = problem_.mesh;
  VtkUnstructuredGrid g;
  const Eigen::Index n = static_cast<Eigen::Index>(mesh.nodes_m.size());
  g.points.resize(n, 3);
  VtkField disp{"displacement_m", Eigen::MatrixXd::Zero(n, 3)};
  for (Eigen::Index k = 0; k < n; ++k) {
    g.points.row(k) = (mesh.nodes_m[k] + u_.segment<3>(3 * k)).transpose();
    disp.values.row(k) = u_.segment<3>(3 * k).transpose();
  }
  const Eigen::Index m = static_cast<Eigen::Index>(mesh.wedges.size());
  VtkField vm{"von_Mises_Pa", Eigen::MatrixXd::Zero(m, 1)}, pr{"pressure_Pa", Eigen::MatrixXd::Zero(m, 1)};
  for (Eigen::Index e = 0; e < m; ++e) {
    const auto& w = mesh.wedges[e];
    g.cells.emplace_back(w.begin(), w.end());
    g.cell_types.push_back(VtkCellType::kQuadraticWedge);
    const Wedge15StressResult sr = Wedge15Stresses(elements_[e], problem_.material, ElementDisplacement(u_, w));
    vm.values(e, 0) = sr.von_mises_Pa;
    pr.values(e, 0) = sr.pressure_Pa;
  }
  for (VtkField* f : {&disp, &vm, &pr}) f->precision = VtkPrecision::kFloat32;
  g.point_data.push_back(std::move(disp));
  g.cell_data.push_back(std::move(vm));
  g.cell_data.push_back(std::move(pr));
  return g;
}

}  // namespace simchair
