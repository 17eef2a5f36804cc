// The independent second derivation: Lagrange's equations derived symbolically
// (tests/dynamics/reference/lagrange_reference.py, sympy) and integrated with
// fixed-step RK4, on a full passage with every force acting (liner, torsion,
// rope restraint, damping, lift ramps, both rings fixed to the wheel with
// contact onsets and releases, the cushion's F_v over the offset). The
// Newton-Euler/AD model here must follow the same trajectory.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dynamics/passage_integrator.h"
#include "dynamics_test_support.h"

namespace simchair::lagrange_reference_test {
namespace {

struct ReferenceRow {
  double t;
  Eigen::Vector3d q, q_dot;
  int hold_down, guide_ring;
};

std::vector<ReferenceRow> ReadReference(std::vector<std::pair<double, std::string>>* events) {
  std::ifstream in(std::string(SIMCHAIR_SOURCE_DIR) + "/tests/dynamics/reference/lagrange_passage.csv");
  EXPECT_TRUE(in.good());
  std::vector<ReferenceRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# event", 0) == 0) {
      double t = 0.0;
      std::sscanf(line.c_str(), "# event t_s=%lf", &t);
      events->push_back({t, line.find("hold_down") != std::string::npos ? "hold_down" : "guide_ring"});
      continue;
    }
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    ReferenceRow r;
    s >> r.t >> r.q(0) >> r.q(1) >> r.q(2) >> r.q_dot(0) >> r.q_dot(1) >> r.q_dot(2) >> r.hold_down >> r.guide_ring;
    rows.push_back(r);
  }
  return rows;
}

// The model of lagrange_reference.py's PARAMETERS, built here independently.
CarrierModel ReferenceModel() {
  CarrierModel model = testing::AsymmetricModel();
  CarrierForceModel& f = model.forces;
  f.restraints = {2.4e4, 300.0, 6.0e3, 100.0, 150.0};
  Eigen::VectorXd x(2), y(2);
  x << -1.0, 1.0;
  y << 5000.0, -5000.0;
  f.liner = SpringCharacteristic(x, y, OutOfRange::kError, "liner M = -5000 phi");
  // The rings fixed to the wheel, placed as lagrange_reference.py's ring_places().
  const Eigen::Vector3d p_AH_1 = model.geometry.p_AC_1 + model.geometry.p_CH_2;
  const Eigen::Vector3d p_AP_1 = model.geometry.p_AC_1 + model.geometry.p_CP_2;
  const InsertPlacement insert = InsertPlacementAt(p_AH_1, 2.4 + 0.006, testing::Deg(-11.0));
  f.hold_down_insert.point_rz = insert.point_rz;
  f.hold_down_insert.normal_rad = insert.normal_rad;
  f.hold_down_insert.rope_radius_m = 2.4;
  f.hold_down_insert.entry_s_m = 1.0;
  x << 0.0, 1.0;
  y << 0.0, 3.0e4 / (0.18 * 0.18);
  f.hold_down = SpringCharacteristic(x, y, OutOfRange::kLinearExtension, "insert F = 3e4 / lever^2 d");
  f.guide_ring_cushion.tube_rz = TubeCentreAt(p_AP_1, 2.4 + 0.006, 0.12, testing::Deg(2.0));
  f.guide_ring_cushion.reach_m = 0.12;
  // F_h = 2e5 d, F_v = (-0.3 + 10 o) F_h: linear in d and in o, so that two
  // offsets' linear curves give it exactly.
  std::vector<SpringCharacteristic> F_h, F_v;
  const std::vector<double> offsets = {-0.05, 0.05};
  for (double o : offsets) {
    y << 0.0, 2.0e5;
    F_h.emplace_back(x, y, OutOfRange::kLinearExtension, "guide ring F_h = 2e5 d");
    y << 0.0, (-0.3 + 10.0 * o) * 2.0e5;
    F_v.emplace_back(x, y, OutOfRange::kLinearExtension, "guide ring F_v = (-0.3 + 10 o) F_h");
  }
  f.guide_ring.emplace(offsets, F_h, F_v, OutOfRange::kLinearExtension, "guide ring");
  return model;
}

TEST(LagrangeReference, NewtonEulerFollowsTheSymbolicLagrangePassage) {
  std::vector<std::pair<double, std::string>> reference_events;
  const std::vector<ReferenceRow> reference = ReadReference(&reference_events);
  ASSERT_GT(reference.size(), 400u);
  ASSERT_GE(reference_events.size(), 3u);
  BullWheelPathParameters p;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.wrap_angle_rad = M_PI;
  p.straight_before_m = 1.0;
  p.straight_after_m = 2.0;
  p.lift_m = 0.006;
  p.ramp_length_m = 0.3;
  IntegratorSettings settings;
  settings.relative_tolerance = 1e-11;
  settings.absolute_tolerance = 1e-12;
  settings.output_interval_s = 0.01;
  settings.sudden_switch = BullWheelParameters::Switch::kPaper;  // the sympy derivation keeps q' continuous at entry and exit
  const PassageResult r =
      IntegratePassage(ReferenceModel(), BullWheelPath(p), Eigen::Vector3d(0.15, 0.0, 0.02), Eigen::Vector3d::Zero(),
                       settings);
  ASSERT_EQ(r.samples.size(), reference.size());
  double worst_q = 0.0, worst_rate = 0.0;
  for (size_t i = 0; i < reference.size(); ++i) {
    ASSERT_NEAR(r.samples[i].t_s, reference[i].t, 1e-9);
    worst_q = std::max(worst_q, (r.samples[i].q - reference[i].q).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, (r.samples[i].q_dot - reference[i].q_dot).cwiseAbs().maxCoeff());
    EXPECT_EQ(r.samples[i].contact[kHoldDownRingElement] ? 1 : 0, reference[i].hold_down) << "t = " << reference[i].t;
    EXPECT_EQ(r.samples[i].contact[kGuideRingElement] ? 1 : 0, reference[i].guide_ring) << "t = " << reference[i].t;
  }
  // RK4 at 1e-4 s and DOPRI5 at 1e-11 agree to ~1e-9; 1e-7 rad leaves room for
  // the event-location differences, far below any modelling difference.
  EXPECT_LT(worst_q, 1e-7);
  EXPECT_LT(worst_rate, 1e-6);
  // Contact events at the same instants.
  std::vector<double> ours;
  for (const ContactInterval& c : r.contacts) {
    if (c.t_on_s > p.straight_before_m / 2.6 + 1e-9) ours.push_back(c.t_on_s);
    if (c.t_off_s < BullWheelPath(p).t_exit_s() - 1e-9) ours.push_back(c.t_off_s);
  }
  std::sort(ours.begin(), ours.end());
  ASSERT_EQ(ours.size(), reference_events.size());
  for (size_t i = 0; i < ours.size(); ++i) EXPECT_NEAR(ours[i], reference_events[i].first, 1e-7);
}

}  // namespace
}  // namespace simchair::lagrange_reference_test
