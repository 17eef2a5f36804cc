// Internal to fe: the global residual R(u, s) and tangent K of the 3-D
// segment model (segment_rubber_contact_model.h): the wedges' internal forces
// (two-field with element pressures, or condensed), the head's and the
// obstacles' surface points; the 3-D counterpart of rubber_contact_assembly.h
// with the same row map, pressure rows and kept pattern.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "fe/rubber_contact_assembly.h"
#include "fe/segment_rubber_contact_model.h"

namespace simchair::segment_contact {

Wedge15Vector ElementDisplacement(const Eigen::VectorXd& u, const std::array<int, 15>& w);

struct AssemblyModel {
  const SegmentRubberProblem& problem;
  const std::vector<Wedge15ReferenceData>& elements;
  const std::vector<SurfacePoint>& points;
  const std::vector<std::vector<SurfacePoint>>& obstacle_points;
};

// As rubber_contact::AssemblyOptions / AssemblyOutput: with pressures the
// residual has one pressure row mu r_p,e per element after n_rows and K the
// pressures condensed, K_uu + (K / V_e) g_e g_e^T; g receives the g_e.
struct AssemblyOutput {
  Eigen::VectorXd* residual = nullptr;
  Eigen::SparseMatrix<double>* tangent = nullptr;
  std::vector<Wedge15Vector>* g = nullptr;
  rubber_contact::TangentPattern* pattern = nullptr;
};

// False: an element is inverted.
bool Assemble(const AssemblyModel& model, const HeadPose& pose, const Eigen::VectorXd& u,
              const rubber_contact::AssemblyOptions& options, const AssemblyOutput& out);

inline Eigen::Vector3d SurfacePointPosition(const WedgeMesh15& mesh, const SurfacePoint& sp,
                                            const Eigen::VectorXd& u) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int a = 0; a < 8; ++a) x += sp.N[a] * (mesh.nodes_m[sp.nodes[a]] + u.segment<3>(3 * sp.nodes[a]));
  return x;
}

// f(sp, x, state) for every head point at displacement u, head at `pose`.
template <typename Points, typename F>
void ForEachHeadState(const SegmentRubberProblem& p, Points& points, const Eigen::VectorXd& u,
                      const HeadPose& pose, F&& f) {
  for (auto& sp : points) {
    const Eigen::Vector3d x = SurfacePointPosition(p.mesh, sp, u);
    SurfacePointState state;
    SurfaceTraction<double>(sp, p.head->head, pose, p.head->contact, x, &state);
    f(sp, x, state);
  }
}

// f(sp, state) for the obstacles' points, frictionless.
template <typename Points, typename F>
void ForEachObstacleState(const SegmentRubberProblem& p, Points& points, const Eigen::VectorXd& u, F&& f) {
  for (size_t k = 0; k < points.size(); ++k) {
    const SegmentObstacle& ob = p.head->obstacles[k];
    ContactParameters par = p.head->contact;
    par.friction = 0.0;
    for (auto& sp : points[k]) {
      SurfacePointState state;
      SurfaceTraction<double>(sp, ob.shape, {ob.centre_m, 0.0}, par, SurfacePointPosition(p.mesh, sp, u), &state);
      f(sp, state);
    }
  }
}

}  // namespace simchair::segment_contact
