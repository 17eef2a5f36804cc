// The integrator: events located exactly, continuity at phase changes, the
// tolerance convergence study, and its failures.
#include "dynamics/passage_integrator.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "dynamics_test_support.h"

namespace simchair::passage_integrator_test {
namespace {

using testing::Deg;

// The empty chair of the reference with the synthetic tables, on the reference path.
CarrierModel ChairWithSyntheticTables(double liner_phi_max = 0.6) {
  CarrierModel model = testing::AsymmetricModel();
  CarrierForceModel& f = model.forces;
  f.restraints = {2.4e4, 300.0, 6.0e3, 100.0, 150.0};
  f.liner = SpringCharacteristic(testing::SyntheticLinerTable(liner_phi_max), "phi_rad", "M_Nm", "liner_moment.csv");
  testing::PlaceRingsWithSyntheticTables(&model, Deg(-11.0), Deg(4.0), 2.4, 0.006, 0.5);
  return model;
}

BullWheelPath ReferencePath() {
  BullWheelPathParameters p;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.wrap_angle_rad = M_PI;
  p.straight_before_m = 0.5;  // the chair still swung inside at entry: in guide-ring contact
  p.straight_after_m = 6.0;
  p.lift_m = 0.006;
  p.ramp_length_m = 0.3;
  return BullWheelPath(p);
}

const Eigen::Vector3d kStart(0.12, 0.0, 0.0);

TEST(PassageIntegrator, ContactOnsetsAndReleasesAreLocatedOnTheEventSurface) {
  const CarrierModel model = ChairWithSyntheticTables();
  const PassageResult r = IntegratePassage(model, ReferencePath(), kStart, Eigen::Vector3d::Zero(), IntegratorSettings{});
  int hold_down = 0, guide = 0;
  for (const ContactInterval& c : r.contacts) (c.element == kHoldDownRingElement ? hold_down : guide)++;
  ASSERT_GE(hold_down, 1);
  ASSERT_GE(guide, 1);
  EXPECT_GE(r.statistics.events, 3);
  // Every located event: its boundary samples sit on the event surface.
  const double t_entry = ReferencePath().t_entry_s(), t_exit = ReferencePath().t_exit_s();
  for (const ContactInterval& c : r.contacts) {
    for (double t : {c.t_on_s, c.t_off_s}) {
      if (std::abs(t - t_entry) < 1e-12 || std::abs(t - t_exit) < 1e-12) continue;  // phase change, not an event
      bool found = false;
      for (const PassageSample& s : r.boundary_samples) {
        if (s.t_s != t) continue;
        found = true;
        if (c.element == kHoldDownRingElement) {
          EXPECT_NEAR(s.loads.hold_down_depth_m, 0.0, 1e-11);
        } else {
          EXPECT_NEAR(s.loads.guide_ring_depth_m, 0.0, 1e-11);
        }
      }
      EXPECT_TRUE(found) << t;
    }
  }
}

TEST(PassageIntegrator, StateIsContinuousAndStopsExactlyAtEveryPhaseChange) {
  const BullWheelPath path = ReferencePath();
  const PassageResult r =
      IntegratePassage(ChairWithSyntheticTables(), path, kStart, Eigen::Vector3d::Zero(), IntegratorSettings{});
  for (size_t i = 1; i < path.segments().size(); ++i) {
    const double t = path.segments()[i].t_begin_s;
    std::vector<const PassageSample*> at;
    for (const PassageSample& s : r.boundary_samples)
      if (s.t_s == t) at.push_back(&s);
    ASSERT_GE(at.size(), 2u) << "segment boundary " << t;
    // q is continuous everywhere; q' too, but where the momentum switch
    // jumps it (entry, exit: each side one recorded value).
    const bool jump = path.segments()[i].frame_rate_jumps_at_begin;
    for (const PassageSample* s : at) {
      EXPECT_EQ(s->q, at.front()->q);
      if (!jump) {
        EXPECT_EQ(s->q_dot, at.front()->q_dot);
      }
    }
  }
  ASSERT_EQ(r.rate_jumps.size(), 2u);
  EXPECT_EQ(r.rate_jumps[0].t_s, path.t_entry_s());
  EXPECT_EQ(r.rate_jumps[1].t_s, path.t_exit_s());
  // Entry: Omega switches on; the joint force jumps (sudden centripetal acceleration).
  const double t_entry = path.t_entry_s();
  const PassageSample *before = nullptr, *after = nullptr;
  for (const PassageSample& s : r.boundary_samples)
    if (s.t_s == t_entry) (s.phase == PassagePhase::kStraightBefore ? before : after) = &s;
  ASSERT_TRUE(before && after);
  EXPECT_GT((after->joint.C_1 - before->joint.C_1).norm(), 100.0);
}

// The convergence study behind kDefaultRelativeTolerance (docs/dynamics.md).
TEST(PassageIntegrator, ResultsConvergeAsTheToleranceIsTightened) {
  const CarrierModel model = ChairWithSyntheticTables();
  auto run = [&](double rtol) {
    IntegratorSettings s;
    s.relative_tolerance = rtol;
    s.absolute_tolerance = 0.1 * rtol;
    s.output_interval_s = 0.01;
    return IntegratePassage(model, ReferencePath(), kStart, Eigen::Vector3d::Zero(), s);
  };
  const PassageResult fine = run(1e-12);
  double previous = 1e9;
  for (double rtol : {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    const PassageResult r = run(rtol);
    ASSERT_EQ(r.samples.size(), fine.samples.size());
    double err_q = 0.0, err_m = 0.0, m_max = 0.0;
    for (size_t i = 0; i < r.samples.size(); ++i) {
      err_q = std::max(err_q, (r.samples[i].q - fine.samples[i].q).cwiseAbs().maxCoeff());
      err_m = std::max(err_m, (r.samples[i].joint.MC_1 - fine.samples[i].joint.MC_1).norm());
      m_max = std::max(m_max, fine.samples[i].joint.MC_1.norm());
    }
    std::printf("rtol %.0e: %ld steps, %ld RHS, max |dq| %.2e rad, max |dM_C|/max|M_C| %.2e\n", rtol,
                r.statistics.accepted_steps, r.statistics.rhs_evaluations, err_q, err_m / m_max);
    // Converges: monotone from the default down (above it the error is set by
    // where the contact events land, within a few micro-radians).
    if (rtol <= kDefaultRelativeTolerance) {
      EXPECT_LT(err_q, 1.5 * previous + 1e-12) << rtol;
    }
    EXPECT_LT(err_q, 5e-6) << rtol;
    previous = err_q;
    if (rtol == kDefaultRelativeTolerance) {
      EXPECT_LT(err_q, 1e-6);          // the default: angles to a micro-radian
      EXPECT_LT(err_m / m_max, 1e-5);  // joint moments to 1e-5 of their peak
    }
  }
  EXPECT_LT(previous, 1e-8);
}

TEST(PassageIntegrator, AFailingIntegratorIsASolverError) {
  IntegratorSettings settings;
  settings.max_steps = 20;
  EXPECT_THROW(IntegratePassage(ChairWithSyntheticTables(), ReferencePath(), kStart, Eigen::Vector3d::Zero(), settings),
               SolverError);
  CarrierModel massless = ChairWithSyntheticTables();
  massless.mass.body2_mass_kg = 0.0;
  massless.mass.I_G2_2.setZero();
  massless.mass.grip_mass_kg = 0.0;
  massless.mass.I_G1_1.setZero();
  EXPECT_THROW(IntegratePassage(massless, ReferencePath(), kStart, Eigen::Vector3d::Zero(), IntegratorSettings{}),
               SolverError);
}

TEST(PassageIntegrator, ATableThatDoesNotCoverTheMotionIsAnInputErrorNamingIt) {
  const CarrierModel model = ChairWithSyntheticTables(0.05);  // liner table only +-0.05 rad
  try {
    IntegratePassage(model, ReferencePath(), kStart, Eigen::Vector3d::Zero(), IntegratorSettings{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("liner_moment.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("phi_rad"), std::string::npos) << message;
    EXPECT_NE(message.find("[-0.05, 0.05]"), std::string::npos) << message;
  }
  // Declared linear extension: the same motion is accepted.
  CarrierModel extended = model;
  SpringTable liner = testing::SyntheticLinerTable(0.05);
  liner.metadata.entries.push_back({"out_of_range", "linear"});
  extended.forces.liner = SpringCharacteristic(liner, "phi_rad", "M_Nm", "liner_moment.csv");
  EXPECT_NO_THROW(IntegratePassage(extended, ReferencePath(), kStart, Eigen::Vector3d::Zero(), IntegratorSettings{}));
}

TEST(SpringCharacteristic, PolicyFromMetadata) {
  SpringTable t = testing::SyntheticGuideRingTable();
  EXPECT_EQ(DeclaredOutOfRangePolicy(t, "x"), OutOfRange::kError);
  t.metadata.entries.push_back({"out_of_range", "clamp"});
  EXPECT_EQ(DeclaredOutOfRangePolicy(t, "x"), OutOfRange::kClamp);
  const SpringCharacteristic c(t, "depth_m", "F_h_N", "gr");
  EXPECT_DOUBLE_EQ(c.Value(1.0), c.Value(0.06));
  t.metadata.entries.back().second = "sideways";
  EXPECT_THROW(DeclaredOutOfRangePolicy(t, "x"), InputError);
}

}  // namespace
}  // namespace simchair::passage_integrator_test
