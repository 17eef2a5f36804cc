// Consistent contact tangents (fe/frictional_contact.h): the 6x6 tangent of a
// contact Gauss point equals central finite differences of its residual for
// every indenter shape, frictionless, sticking and slipping, and for a circle
// that has turned since the last converged state (the head on the grip turned
// about A); the whole model's tangent (elements + contact) equals finite
// differences of its residual.
#include <gtest/gtest.h>

#include <cmath>

#include "fe/frictional_contact.h"
#include "fe/planar_rubber_contact_model.h"
#include "tests/support/finite_difference.h"

namespace simchair::contact_tangent_test {
namespace {

struct Case {
  const char* name;
  RigidIndenter indenter;
  Eigen::Vector2d centre;
  double angle_rad = 0.0;   // turned since the history's state (theta - theta_n)
  IndenterPose pose() const { return {centre, angle_rad}; }
};

std::vector<Case> Cases() {
  RigidIndenter circle;
  circle.radius_m = 0.03;
  RigidIndenter flat;
  flat.shape = RigidIndenter::Shape::kFlat;
  flat.face_normal = Eigen::Vector2d(0.2, -1.0).normalized();
  RigidIndenter punch;
  punch.shape = RigidIndenter::Shape::kRoundedPunch;
  punch.radius_m = 0.004;
  punch.half_width_m = 0.010;
  punch.half_height_m = 0.02;
  punch.face_normal = Eigen::Vector2d(0.0, -1.0);
  // Each centre puts the edge below (0.000 .. 0.004, 0.0100) slightly inside the steel.
  return {{"circle", circle, Eigen::Vector2d(0.001, 0.0100 + 0.03 - 0.0004)},
          {"flat", flat, Eigen::Vector2d(0.0, 0.0096)},
          {"punch_corner", punch, Eigen::Vector2d(-0.0045, 0.0100 + 0.02 - 0.0003)},
          {"turned_circle", circle, Eigen::Vector2d(0.001, 0.0100 + 0.03 - 0.0004), 0.05}};
}

Eigen::Matrix<double, 3, 2> Edge() {
  Eigen::Matrix<double, 3, 2> x;
  x << 0.0, 0.0100, 0.0021, 0.01003, 0.0040, 0.0100;
  return x;
}

// Returns false (nothing checked) when the point is not clearly in contact.
bool CheckPoint(const ContactPoint& cp, const Case& c, const ContactParameters& par, bool expect_slip) {
  const Eigen::Matrix<double, 3, 2> x = Edge();
  Eigen::Matrix<double, 6, 1> r;
  Eigen::Matrix<double, 6, 6> K;
  ContactPointState st;
  ContactPointResidualAndTangent(cp, c.indenter, c.pose(), par, x, &r, &K, &st);
  if (st.pressure_Pa < 1e5) return false;
  if (par.friction > 0.0) {
    EXPECT_EQ(st.slipping, expect_slip) << c.name;
  }
  // The edge's nodal coordinates as one vector, x(j / 2, j % 2) = flat(j).
  const auto residual = [&](const Eigen::VectorXd& flat) {
    Eigen::Matrix<double, 3, 2> y;
    for (int j = 0; j < 6; ++j) y(j / 2, j % 2) = flat(j);
    Eigen::Matrix<double, 6, 1> ry;
    ContactPointResidualAndTangent(cp, c.indenter, c.pose(), par, y, &ry, nullptr, nullptr);
    return Eigen::VectorXd(ry);
  };
  Eigen::VectorXd flat(6);
  for (int j = 0; j < 6; ++j) flat(j) = x(j / 2, j % 2);
  EXPECT_TRUE(testing::MatchesCentralDifferences(K, testing::CentralDifferenceJacobian(residual, flat, 1e-9), 1e-6))
      << c.name;
  if (par.friction == 0.0) {
    EXPECT_LT((K - K.transpose()).norm(), 1e-9 * K.norm()) << c.name;
  }
  return true;
}

ContactPoint PointOnEdge(double s_param) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, 0.0100}, {0.0020, 0.0100}, {0.0040, 0.0100}};
  auto pts = MakeContactPoints({{0, 1, 2}}, nodes, PlanarKinematics::kPlaneStrain, Eigen::Vector2d::Zero());
  return pts[static_cast<int>(s_param)];
}

TEST(ContactTangent, FrictionlessStickAndSlipMatchFiniteDifferences) {
  for (const auto& c : Cases()) {
    int checked = 0;
    for (int k = 0; k < kContactPointsPerEdge; ++k) {
      ContactPoint cp = PointOnEdge(k);
      ContactParameters par{1e10, 1e10, 0.0};
      if (!CheckPoint(cp, c, par, false)) continue;
      ++checked;
      // Stick: the history where the indenter's surface point now under the
      // rubber point was (almost: 0.1 um off), the indenter's centre where it
      // is; for the turned circle the surface point turned back about it.
      par.friction = 0.5;
      cp.indenter_centre_m = c.centre;
      cp.indenter_angle_rad = 0.0;
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      const auto e = Edge();
      for (int i = 0; i < 3; ++i) x += cp.N[i] * e.row(i).transpose();
      const Eigen::Rotation2Dd back(-c.angle_rad);
      cp.position_m = c.centre + back * (x - Eigen::Vector2d(1e-7, 0.0) - c.centre);
      CheckPoint(cp, c, par, false);
      // Slip: a large tangential motion since the last converged state.
      cp.position_m = c.centre + back * (x - Eigen::Vector2d(5e-3, 0.0) - c.centre);
      CheckPoint(cp, c, par, true);
      if (c.angle_rad != 0.0) {
        // The turn alone, 0.05 rad at 30 mm (1.5 mm at the surface), slips a
        // point whose history is where the rubber point is now.
        cp.position_m = x;
        CheckPoint(cp, c, par, true);
      }
    }
    EXPECT_GE(checked, 2) << c.name;
  }
}

TEST(ContactTangent, AxisymmetricWeightIsTheRing) {
  std::vector<Eigen::Vector2d> nodes = {{0.01, 0.0}, {0.015, 0.0}, {0.02, 0.0}};
  auto pts = MakeContactPoints({{0, 1, 2}}, nodes, PlanarKinematics::kAxisymmetric, Eigen::Vector2d::Zero());
  double area = 0.0;
  for (const auto& p : pts) area += p.weight;
  EXPECT_NEAR(area, M_PI * (0.02 * 0.02 - 0.01 * 0.01), 1e-15);
}

// The assembled tangent of a pressed block with friction (unsymmetric) at a
// converged state, perturbed, against central differences of the residual.
TEST(ContactTangent, ModelTangentMatchesFiniteDifferences) {
  RubberProfile profile = RectangularInsertHalfProfile(0.01, 0.008);
  MeshSizing sizing;
  sizing.element_size_m = 0.003;
  sizing.contact_element_size_m = 0.003;
  RubberContactProblem p;
  p.mesh = MeshRubberSection(profile, sizing);
  p.material = HyperelasticMaterial{0.55e6, 0.14e6, 1.0e9};
  IndenterLoading ind;
  ind.indenter.radius_m = 0.02;
  ind.start_centre_m = Eigen::Vector2d(0.002, 0.008 + 0.02);
  ind.end_centre_m = Eigen::Vector2d(0.004, 0.008 + 0.02 - 0.0015);
  ind.contact = ContactParameters{3e9, 3e9, 0.4};
  ApplyProfileEdgeKinds(&p, &ind);
  p.indenter = ind;
  PlanarRubberContactModel model(p);
  model.AdvanceTo(0.5, Log(Log::Level::kQuiet));
  int active = 0;
  for (const auto& st : model.ContactStates()) active += st.pressure_Pa > 0.0;
  ASSERT_GT(active, 2);
  Eigen::VectorXd u = model.displacement();
  u += 1e-7 * Eigen::VectorXd::LinSpaced(u.size(), -1.0, 1.0);
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> K;
  ASSERT_TRUE(model.EvaluateFull(u, 0.7, &r, &K));
  const Eigen::MatrixXd Kd = Eigen::MatrixXd(K);
  const auto residual = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd rv;
    if (!model.EvaluateFull(v, 0.7, &rv, nullptr)) ADD_FAILURE() << "the model could not be evaluated";
    return rv;
  };
  const Eigen::MatrixXd K_fd = testing::CentralDifferenceJacobian(residual, u, 1e-9);
  double err = 0.0;  // the worst column, as before the shared checker
  for (Eigen::Index j = 0; j < u.size(); ++j) err = std::max(err, (K_fd.col(j) - Kd.col(j)).norm());
  EXPECT_LT(err, 1e-6 * Kd.norm());
  EXPECT_GT((Kd - Kd.transpose()).norm(), 1e-8 * Kd.norm());  // friction: unsymmetric
}

}  // namespace
}  // namespace simchair::contact_tangent_test
