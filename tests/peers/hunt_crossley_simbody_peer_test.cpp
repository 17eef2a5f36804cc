// The rings' damped contact (issue 27, dynamics/ring_contact_damping.h) against
// Simbody 3.7's HuntCrossleyForce, where the two laws are the same: a Hertzian
// sphere on a plane, f = k x^(3/2) (1 + 3/2 c_S x') in Simbody, F = F_el(d)
// (1 + c d') here with F_el = k d^(3/2) and c = 3/2 c_S.
//
// The hanger head (a sphere of 20 mm, 100 kg of carrier behind it, no
// gravity) is thrown obliquely at the hold-down insert's face; simchair's side
// is the ring contact as the passage evaluates it -- HoldDownInsertContact's
// depth and normal on the wheel's (r, z) half-plane, HoldDownDepthRate_m_per_s,
// HuntCrossleyForce_N -- integrated by Boost.Odeint's Dormand-Prince (rtol
// 1e-12); Simbody's side its GeneralContactSubsystem with a Sphere and a
// HalfSpace at the insert's place, integrated by Runge-Kutta-Merson
// (accuracy 1e-10). Asserted: the paths agree to 1e-5 of the deepest
// penetration, the rebound velocities to 1e-5 of the impact's, both
// restitutions equal the closed form of the law (ring_contact_damping_test.cpp)
// to 1e-4, and a peer given c instead of 3/2 c_S disagrees clearly.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>

#include "dynamics/bull_wheel_path.h"
#include "dynamics/hold_down_ring_contact.h"
#include "dynamics/ring_contact_damping.h"
#include "peers/simbody/simbody_hunt_crossley_impact.h"
#include "tests/support/hunt_crossley_restitution.h"

namespace simchair::peers {
namespace {

constexpr double kMass_kg = 100.0, kRadius_m = 0.02, kModulus_Pa = 1e7;
constexpr double kInsertNormal_rad = 30.0 * M_PI / 180.0;
const Eigen::Vector2d kInsertPoint_rz(2.5, -0.15);
constexpr double kWheelRadiusOfA_m = 2.4;

// Simbody's effective stiffness for two surfaces of the same modulus.
double HertzStiffness() { return 4.0 / 3.0 * std::sqrt(kRadius_m) * kModulus_Pa / std::pow(2.0, 1.5); }

Eigen::Vector2d InsertNormal() { return Eigen::Vector2d(-std::cos(kInsertNormal_rad), -std::sin(kInsertNormal_rad)); }

engine::HalfSpaceImpact Impact(double dissipation_s_per_m) {
  engine::HalfSpaceImpact impact;
  impact.mass_kg = kMass_kg;
  impact.sphere_radius_m = kRadius_m;
  impact.modulus_Pa = kModulus_Pa;
  impact.dissipation_s_per_m = dissipation_s_per_m;
  impact.plane_point = kInsertPoint_rz;
  impact.plane_normal = InsertNormal();
  const Eigen::Vector2d n = InsertNormal(), t(-n.y(), n.x());
  // 1 mm clear, coming in at 0.1 m/s against the normal and sliding at 0.05 m/s along the face.
  impact.centre0 = kInsertPoint_rz + (kRadius_m + 0.001) * n + 0.01 * t;
  impact.velocity0 = -0.1 * n + 0.05 * t;
  impact.duration_s = 0.4;  // the contact lasts ~0.2 s
  impact.sample_interval_s = 1e-3;
  return impact;
}

// simchair's ring contact on the same throw: the head's contact point H = centre - R n.
std::vector<engine::ImpactSample> SimchairImpact(const engine::HalfSpaceImpact& impact, double damping_s_per_m) {
  HoldDownInsert insert;
  insert.point_rz = kInsertPoint_rz;
  insert.normal_rad = kInsertNormal_rad;
  AccompanyingFrameState frame;
  frame.phase = PassagePhase::kBullWheel;
  frame.p_WA_W = Eigen::Vector3d(kWheelRadiusOfA_m, 0.0, 0.0);
  const double k = HertzStiffness();
  using State = std::array<double, 4>;  // r, z of the centre and their rates
  const auto rhs = [&](const State& x, State& dxdt, double) {
    const Eigen::Vector2d centre(x[0], x[1]);
    const Eigen::Vector2d H = centre - kRadius_m * InsertNormal();
    const Eigen::Vector3d p_AH_0(H.x() - kWheelRadiusOfA_m, 0.0, H.y()), v_H_0(x[2], 0.0, x[3]);
    const HoldDownContact c = HoldDownInsertContact(insert, p_AH_0, frame);
    double F = 0.0;
    if (c.depth_m > 0.0)
      F = HuntCrossleyForce_N(k * std::pow(c.depth_m, 1.5), damping_s_per_m,
                              HoldDownDepthRate_m_per_s(insert, c, v_H_0, frame));
    dxdt = {x[2], x[3], F * c.normal_0.x() / kMass_kg, F * c.normal_0.z() / kMass_kg};
  };
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(1e-14, 1e-12, odeint::runge_kutta_dopri5<State>());
  State x = {impact.centre0.x(), impact.centre0.y(), impact.velocity0.x(), impact.velocity0.y()};
  std::vector<engine::ImpactSample> samples;
  std::vector<double> times;
  for (double t = 0.0; t <= impact.duration_s + 1e-12; t += impact.sample_interval_s) times.push_back(t);
  odeint::integrate_times(stepper, rhs, x, times.begin(), times.end(), 1e-5, [&](const State& s, double t) {
    samples.push_back({t, Eigen::Vector2d(s[0], s[1]), Eigen::Vector2d(s[2], s[3])});
  });
  return samples;
}

double ClosedFormRestitution(double x) { return testing::HuntCrossleyRestitution(x); }

struct Comparison {
  double max_path_difference_m = 0.0, max_velocity_difference_m_per_s = 0.0, deepest_m = 0.0;
  double restitution_simbody = 0.0, restitution_simchair = 0.0;
};

Comparison Compare(const std::vector<engine::ImpactSample>& a, const std::vector<engine::ImpactSample>& b) {
  Comparison c;
  const Eigen::Vector2d n = InsertNormal();
  const std::size_t count = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < count; ++i) {
    c.max_path_difference_m = std::max(c.max_path_difference_m, (a[i].centre - b[i].centre).norm());
    c.max_velocity_difference_m_per_s = std::max(c.max_velocity_difference_m_per_s, (a[i].velocity - b[i].velocity).norm());
    c.deepest_m = std::max(c.deepest_m, kRadius_m - n.dot(a[i].centre - kInsertPoint_rz));
  }
  const double v_in = -n.dot(a.front().velocity);
  c.restitution_simbody = n.dot(a[count - 1].velocity) / v_in;
  c.restitution_simchair = n.dot(b[count - 1].velocity) / v_in;
  return c;
}

TEST(HuntCrossleySimbodyPeer, TheDampedInsertContactAgreesWithSimbodysHuntCrossleyForce) {
  for (const double eta : {0.0, 0.1, 0.4}) {
    const double c = HuntCrossleyDamping_s_per_m(eta);  // simchair's; Simbody's c_S = 2/3 c
    const engine::HalfSpaceImpact impact = Impact(c / 1.5);
    const engine::ImpactResult simbody = engine::SimulateHalfSpaceImpact(impact);
    const std::vector<engine::ImpactSample> ours = SimchairImpact(impact, c);
    ASSERT_EQ(simbody.samples.size(), ours.size());
    const Comparison cmp = Compare(simbody.samples, ours);
    std::printf("  loss factor %.2f (c = %.4f s/m): deepest %.4f mm, max |d path| %.2e m, max |d v| %.2e m/s, "
                "e Simbody %.6f, simchair %.6f, closed form %.6f; Simbody %ld steps\n",
                eta, c, 1e3 * cmp.deepest_m, cmp.max_path_difference_m, cmp.max_velocity_difference_m_per_s,
                cmp.restitution_simbody, cmp.restitution_simchair, ClosedFormRestitution(c * 0.1), simbody.steps);
    ASSERT_GT(cmp.deepest_m, 1e-3);  // it did press in (a few mm)
    EXPECT_LT(cmp.max_path_difference_m, 1e-5 * cmp.deepest_m) << eta;
    EXPECT_LT(cmp.max_velocity_difference_m_per_s, 1e-5 * 0.1) << eta;
    EXPECT_NEAR(cmp.restitution_simbody, ClosedFormRestitution(c * 0.1), 1e-4) << eta;
    EXPECT_NEAR(cmp.restitution_simchair, ClosedFormRestitution(c * 0.1), 1e-4) << eta;
    EXPECT_LT(cmp.restitution_simchair, eta > 0.0 ? 0.999 : 1.0 + 1e-6);
  }
}

TEST(HuntCrossleySimbodyPeer, APeerWithoutSimbodysThreeHalvesIsAClearDisagreement) {
  const double c = HuntCrossleyDamping_s_per_m(0.1);
  const Comparison cmp = Compare(engine::SimulateHalfSpaceImpact(Impact(c)).samples, SimchairImpact(Impact(c), c));
  EXPECT_GT(std::abs(cmp.restitution_simbody - cmp.restitution_simchair), 1e-2);
  EXPECT_GT(cmp.max_path_difference_m, 1e-2 * cmp.deepest_m);
}

}  // namespace
}  // namespace simchair::peers
