// The 3-D segment model (fe/segment_rubber_contact_model.h) on a coarse
// quarter block: its assembled residual's tangent against central
// differences with the head pressed in (frictionless and with slip), an
// indentation that converges with the head's force balanced by the supports'
// reactions, the volume kept (nearly incompressible) and bad input refused.
#include "fe/segment_rubber_contact_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"
#include "tests/fe/segment_block.h"
#include "tests/support/finite_difference.h"

namespace simchair::segment_rubber_contact_model_test {
namespace {

using simchair::testing::CentralDifferenceJacobian;
using simchair::testing::MakeSegmentBlock;
using simchair::testing::MatchesCentralDifferences;
using simchair::testing::SegmentBlock;

SegmentBlock Coarse() {
  SegmentBlock b;
  b.element_size_m = 0.006;
  b.contact_size_m = 0.004;
  b.half_length_m = 0.008;
  b.contact_radius_m = 0.002;
  return b;
}

TEST(SegmentRubberContactModel, AssembledTangentMatchesCentralDifferences) {
  for (double friction : {0.4}) {   // frictionless is its normal part (the contact test checks it alone)
    SegmentBlock b = Coarse();
    b.friction = friction;
    b.head_length_m = 0.004;
    SegmentRubberContactModel model(MakeSegmentBlock(b));
    // A pressed state: the nodes moved down and sideways under the head
    // (sliding it: some points slip), the head at full depth.
    Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * model.problem().mesh.nodes_m.size());
    for (size_t k = 0; k < model.problem().mesh.nodes_m.size(); ++k) {
      const Eigen::Vector3d& X = model.problem().mesh.nodes_m[k];
      const double bump = std::exp(-(X.x() * X.x() + X.z() * X.z()) / 4e-5) * X.y() / b.thickness_m;
      u.segment<3>(3 * k) = Eigen::Vector3d(2e-4 * bump, -3e-4 * bump, 1e-4 * bump);
    }
    Eigen::VectorXd r;
    Eigen::SparseMatrix<double> K;
    ASSERT_TRUE(model.EvaluateFull(u, 1.0, &r, &K));
    auto residual = [&](const Eigen::VectorXd& v) {
      Eigen::VectorXd rv;
      EXPECT_TRUE(model.EvaluateFull(v, 1.0, &rv, nullptr));
      return rv;
    };
    const Eigen::MatrixXd K_fd = CentralDifferenceJacobian(residual, u, 1e-9);
    const Eigen::MatrixXd Kd(K);
    std::printf("    mu %.1f: %d dofs, |K - K_fd| / |K| = %.2g\n", friction, static_cast<int>(u.size()),
                (Kd - K_fd).norm() / Kd.norm());
    EXPECT_TRUE(MatchesCentralDifferences(Kd, K_fd, 1e-6));
  }
}

TEST(SegmentRubberContactModel, IndentationConvergesWithTheForceBalanced) {
  SegmentBlock b = Coarse();
  b.friction = 0.3;
  SegmentRubberContactModel model(MakeSegmentBlock(b));
  const IncrementReport r = model.AdvanceTo(1.0, Log(Log::Level::kQuiet));
  EXPECT_DOUBLE_EQ(model.load_factor(), 1.0);
  const Eigen::Vector3d f = model.IndenterForce_N();
  std::printf("    %d wedges, %d dofs: F = (%.4g, %.4g, %.4g) N of the quarter, %d Newton iterations, %d cutbacks\n",
              model.elements(), model.dofs(), f.x(), f.y(), f.z(), r.newton_iterations, r.cutbacks);
  EXPECT_GT(f.y(), 0.0);
  // The reactions of the supports balance the head: sum over the y DOFs of
  // R = f_int - f_contact... i.e. the residual without the contact is the
  // supports' reaction, its y sum = - the contact's force on the rubber.
  Eigen::VectorXd res;
  ASSERT_TRUE(model.EvaluateFull(model.displacement(), 1.0, &res, nullptr));
  double free_residual = 0.0, reaction_y = 0.0;
  std::vector<bool> prescribed(res.size(), false);
  for (const auto& [dof, v] : model.problem().prescribed) prescribed[dof] = true;
  for (Eigen::Index i = 0; i < res.size(); ++i) {
    if (!prescribed[i]) free_residual = std::max(free_residual, std::abs(res(i)));
    else if (i % 3 == 1) reaction_y += res(i);
  }
  EXPECT_LT(free_residual, 1e-6 * f.y());
  EXPECT_NEAR(reaction_y, f.y(), 1e-6 * f.y());   // bonded base pushes up what the head pushes down
  EXPECT_NEAR(model.Volume(), model.ReferenceVolume(), 2e-3 * model.ReferenceVolume());
  EXPECT_EQ(model.DeformedGrid().cells.size(), static_cast<size_t>(model.elements()));
  EXPECT_GT(model.ContactWidth_m(Eigen::Vector3d(0, -1, 0), true), 0.0);
}

TEST(SegmentRubberContactModel, BadInputIsRefused) {
  SegmentBlock b = Coarse();
  SegmentRubberProblem p = MakeSegmentBlock(b);
  p.head->start_centre_m.y() -= 0.001;   // starts 1 mm inside the rubber
  EXPECT_THROW(SegmentRubberContactModel{p}, InputError);
  SegmentRubberProblem q = MakeSegmentBlock(b);
  q.mesh.radius_m = 0.5;
  EXPECT_THROW(ApplySegmentFaceKinds(&q, nullptr, EndFaceSupport::kSymmetry), InputError);
}

}  // namespace
}  // namespace simchair::segment_rubber_contact_model_test
