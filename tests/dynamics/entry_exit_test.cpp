// Entry and exit of the bull wheel (docs/dynamics.md "Entry and exit",
// "Initial state", "Entry-swing envelope"): the momentum switch against its
// definition and against the finite transition it is the limit of, the impulse
// only the rope's hold on the grip can give, the paper's q'-continuous switch,
// the entry state and the envelope over the entry swing.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/error.h"
#include "dynamics/carrier_equations_of_motion.h"
#include "dynamics/passage_integrator.h"
#include "stages/simulate_stage.h"
#include "dynamics_test_support.h"
#include "tests/support/finite_difference.h"

namespace simchair::entry_exit_test {
namespace {

// H and P positions only: no ring acts in these checks of the switch.
constexpr ContactPointMotion kPositionsOnly = ContactPointMotion::PositionsOnly();

using testing::CentralDifferenceGradient;
using testing::Deg;
using testing::MatchesCentralDifferences;

BullWheelPathParameters ShortPath(double transition_length_m) {
  BullWheelPathParameters p;
  p.speed_m_per_s = 2.6;
  p.rope_radius_m = 2.4;
  p.wrap_angle_rad = Deg(60.0);
  p.straight_before_m = 1.0;
  p.straight_after_m = 2.0;
  p.transition_length_m = transition_length_m;
  return p;
}

// The asymmetric carrier with the liner and restraints, no rings: every
// coupling of the switch is exercised and nothing else switches.
CarrierModel LinerOnlyModel() {
  CarrierModel model = testing::AsymmetricModel();
  model.forces.restraints = {2.4e4, 300.0, 6.0e3, 100.0, 150.0};
  model.forces.liner =
      SpringCharacteristic(testing::SyntheticLinerTable(), "phi_rad", "M_Nm", "liner_moment.csv");
  return model;
}

// Kinetic energy in the ground frame: (1/2) sum m |v_G|^2 + (1/2) w . I w.
double GroundKineticEnergy(const CarrierModel& model, const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                           const AccompanyingFrameState& frame) {
  const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, q, q_dot, frame, kPositionsOnly);
  const Eigen::Vector3d w1_1 = k.body1.R_0_i.transpose() * k.body1.w_0;
  const Eigen::Vector3d w2_2 = k.body2.R_0_i.transpose() * k.body2.w_0;
  return 0.5 * model.mass.grip_mass_kg * k.G1.v_0.squaredNorm() +
         0.5 * model.mass.body2_mass_kg * k.G2.v_0.squaredNorm() + 0.5 * w1_1.dot(model.mass.I_G1_1 * w1_1) +
         0.5 * w2_2.dot(model.mass.I_G2_2 * w2_2);
}

// Linear momentum of the carrier and its angular momentum about A, ground
// frame, K0 axes.
struct Momentum {
  Eigen::Vector3d P, H_A;
};
Momentum MomentumOf(const CarrierModel& model, const CarrierKinematics& k) {
  const Eigen::Matrix3d I1 = InertiaInK0(k.body1.R_0_i, model.mass.I_G1_1);
  const Eigen::Matrix3d I2 = InertiaInK0(k.body2.R_0_i, model.mass.I_G2_2);
  const double m1 = model.mass.grip_mass_kg, m2 = model.mass.body2_mass_kg;
  return {m1 * k.G1.v_0 + m2 * k.G2.v_0, k.G1.p_0.cross(m1 * k.G1.v_0) + I1 * k.body1.w_0 +
                                             k.G2.p_0.cross(m2 * k.G2.v_0) + I2 * k.body2.w_0};
}

struct SwitchAtEntry {
  AccompanyingFrameState before, after;
};
SwitchAtEntry FramesAtEntry(const BullWheelPath& path) {
  const auto& seg = path.segments();
  for (std::size_t i = 1; i < seg.size(); ++i)
    if (seg[i].frame_rate_jumps_at_begin)
      return {path.StateAt(seg[i - 1], seg[i].t_begin_s), path.StateAt(seg[i], seg[i].t_begin_s)};
  ADD_FAILURE() << "no sudden switch on the path";
  return {};
}

const Eigen::Vector3d kQ(Deg(-6.0), Deg(1.5), Deg(4.0));
const Eigen::Vector3d kQDot(0.12, -0.05, 0.2);

TEST(GeneralizedMomenta, AreTheGradientOfTheGroundKineticEnergyInTheRates) {
  const CarrierModel model = LinerOnlyModel();
  const BullWheelPath path(ShortPath(0.0));
  for (const AccompanyingFrameState& frame : {FramesAtEntry(path).before, FramesAtEntry(path).after}) {
    const CarrierKinematics k = EvaluateCarrierKinematics(model.geometry, kQ, kQDot, frame, kPositionsOnly);
    const Eigen::Vector3d p = GeneralizedMomenta(model.mass, k);
    const Eigen::VectorXd fd = CentralDifferenceGradient(
        [&](const Eigen::VectorXd& q_dot) { return GroundKineticEnergy(model, kQ, q_dot, frame); }, kQDot, 1e-6);
    // Entry by entry, each against its own relative bound as before.
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(MatchesCentralDifferences(p.segment<1>(i), fd.segment<1>(i), 0.0, 1e-7 * std::max(1.0, std::abs(p(i)))))
          << i;
    }
    // Affine in q' with slope M(q).
    const Eigen::Matrix3d M = AssembleEquationsOfMotion(model.mass, k, Eigen::Vector3d::Zero()).M;
    const CarrierKinematics k0 = EvaluateCarrierKinematics(model.geometry, kQ, Eigen::Vector3d::Zero(), frame, kPositionsOnly);
    EXPECT_LT((p - GeneralizedMomenta(model.mass, k0) - M * kQDot).norm(), 1e-10 * p.norm());
  }
}

TEST(MomentumSwitch, KeepsTheGeneralizedMomentaContinuous) {
  const CarrierModel model = LinerOnlyModel();
  const SwitchAtEntry frames = FramesAtEntry(BullWheelPath(ShortPath(0.0)));
  ASSERT_GT((frames.after.w_0 - frames.before.w_0).norm(), 1.0);  // Omega = v / R jumps
  const Eigen::Vector3d q_dot_after = RatesAfterMomentumSwitch(model, frames.before, frames.after, kQ, kQDot);
  const Eigen::Vector3d p_before =
      GeneralizedMomenta(model.mass, EvaluateCarrierKinematics(model.geometry, kQ, kQDot, frames.before, kPositionsOnly));
  const Eigen::Vector3d p_after = GeneralizedMomenta(
      model.mass, EvaluateCarrierKinematics(model.geometry, kQ, q_dot_after, frames.after, kPositionsOnly));
  EXPECT_LT((p_after - p_before).norm(), 1e-9 * p_before.norm());
  // The torsion rate takes about -Omega (the bodies keep their absolute yaw).
  const double Omega = 2.6 / 2.4;
  EXPECT_NEAR(q_dot_after(1) - kQDot(1), -Omega, 0.25 * Omega);
}

TEST(MomentumSwitch, OnlyThePrescribedDirectionsTakeAnImpulse) {
  // The impulse on the carrier is the change of its momentum: a force at A
  // and a moment about A from the rope's hold on the grip. It must do no
  // virtual work on the free coordinates (phi about y0, beta about z1), i.e.
  // the moment impulse is normal to y0 and z1: no spring or damper of the
  // liner could deliver a finite impulse. The paper's switch violates this.
  const CarrierModel model = LinerOnlyModel();
  const SwitchAtEntry frames = FramesAtEntry(BullWheelPath(ShortPath(0.0)));
  const CarrierKinematics before = EvaluateCarrierKinematics(model.geometry, kQ, kQDot, frames.before, kPositionsOnly);
  const Eigen::Vector3d q_dot_after = RatesAfterMomentumSwitch(model, frames.before, frames.after, kQ, kQDot);
  const CarrierKinematics after = EvaluateCarrierKinematics(model.geometry, kQ, q_dot_after, frames.after, kPositionsOnly);
  const CarrierKinematics paper = EvaluateCarrierKinematics(model.geometry, kQ, kQDot, frames.after, kPositionsOnly);
  const Momentum m0 = MomentumOf(model, before), m1 = MomentumOf(model, after), mp = MomentumOf(model, paper);
  const Eigen::Vector3d impulse_moment = m1.H_A - m0.H_A, paper_moment = mp.H_A - m0.H_A;
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitY(), z1 = before.body1.R_0_i.col(2);
  // The rope's moment impulse, about y0 x z1 (the one rotation it
  // prescribes that phi and beta cannot take up), is small; the paper's
  // switch needs one of about the bodies' yaw inertia times Omega about z1.
  ASSERT_GT(impulse_moment.norm(), 1e-3);  // N m s
  EXPECT_LT(impulse_moment.norm(), 0.1 * paper_moment.norm());
  EXPECT_LT(std::abs(impulse_moment.dot(y0)), 1e-9 * impulse_moment.norm());
  EXPECT_LT(std::abs(impulse_moment.dot(z1)), 1e-9 * impulse_moment.norm());
  std::printf("moment impulse about A: momentum switch %.3g N m s, paper switch %.3g N m s (%.3g about z1)\n",
              impulse_moment.norm(), paper_moment.norm(), paper_moment.dot(z1));
  // The chi direction: body 2 alone about the pin takes no impulse either
  // (its generalized momentum, the third component, is continuous above).
  EXPECT_GT(std::abs(paper_moment.dot(z1)), 0.5 * paper_moment.norm());
  // The force impulse turns the body-2 centre of mass's velocity with K0.
  EXPECT_GT((m1.P - m0.P).norm(), 0.0);
}

// Run from the same state at t = 0 with a switch or a transition.
PassageResult RunShort(double transition_length_m, BullWheelParameters::Switch sudden_switch) {
  IntegratorSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.absolute_tolerance = 1e-12;
  settings.sudden_switch = sudden_switch;
  return IntegratePassage(LinerOnlyModel(), BullWheelPath(ShortPath(transition_length_m)),
                          Eigen::Vector3d(Deg(-3.0), 0.0, Deg(2.0)), Eigen::Vector3d::Zero(), settings);
}

TEST(FiniteTransition, ConvergesToTheMomentumSwitchAsItsLengthVanishes) {
  const Eigen::Matrix<double, 6, 1> sudden = RunShort(0.0, BullWheelParameters::Switch::kMomentum).final_state;
  const Eigen::Matrix<double, 6, 1> paper = RunShort(0.0, BullWheelParameters::Switch::kPaper).final_state;
  std::vector<double> errors;
  for (const double L : {0.16, 0.08, 0.04, 0.02}) {
    errors.push_back((RunShort(L, BullWheelParameters::Switch::kMomentum).final_state - sudden).norm());
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], 0.6 * errors[i - 1]) << "halving L should at least nearly halve the difference";
  }
  EXPECT_LT(errors.back(), 2e-3 * (paper - sudden).norm());
  // The paper's switch is not the limit: it differs by far more.
  EXPECT_GT((paper - sudden).norm(), 0.1);
}

TEST(PaperSwitch, KeepsTheRatesContinuousAndJumpsNothing) {
  const PassageResult r = RunShort(0.0, BullWheelParameters::Switch::kPaper);
  EXPECT_TRUE(r.rate_jumps.empty());
  const PassageResult m = RunShort(0.0, BullWheelParameters::Switch::kMomentum);
  ASSERT_EQ(m.rate_jumps.size(), 2u);  // entry and exit
  // Boundary samples on both sides of the entry: q equal, q' jumped by the recorded amount.
  const RateJump& jump = m.rate_jumps.front();
  int seen = 0;
  for (const PassageSample& s : m.boundary_samples) {
    if (s.t_s != jump.t_s) continue;
    const Eigen::Vector3d& expected = s.phase == PassagePhase::kStraightBefore ? jump.q_dot_before : jump.q_dot_after;
    EXPECT_LT((s.q_dot - expected).norm(), 1e-15);
    ++seen;
  }
  EXPECT_GE(seen, 2);
}

// The reference installation's LC5 with the synthetic tables (no file).
struct ReferencePassage {
  Installation installation = LoadInstallation(testing::ReferenceInstallationFile());
  SimulateOptions options;
  PassageTables tables;
  ReferencePassage() {
    options.load_case_id = 5;
    options.speed_m_per_s = 2.6;
    tables = testing::SyntheticTables(installation);
    installation.simulation.output_interval_s = 0.01;
  }
  PassageSimulation Run() const { return SimulatePassage(installation, options, tables); }
};

TEST(EntryState, HoldsPhi0WhereTheChairReachesTheWheel) {
  ReferencePassage p;
  ASSERT_EQ(p.installation.simulation.initial_state, SimulationControls::InitialState::kEntry);
  const PassageSimulation sim = p.Run();
  const double t_arrival = sim.summary.t_initial_s;
  const double L = p.installation.bull_wheel.entry_transition_length_m;
  EXPECT_NEAR(t_arrival, sim.summary.t_entry_s - 0.5 * L / 2.6, 1e-12);
  int found = 0;
  for (const PassageSample& s : sim.result.boundary_samples) {
    if (s.t_s != t_arrival) continue;
    EXPECT_NEAR(s.q(0), p.installation.FindLoadCase(5).phi0_rad, 1e-9);
    EXPECT_LT(s.q_dot.norm(), 1e-12);
    ++found;
  }
  EXPECT_GE(found, 1);
  // The backward sweep is the same motion: integrating forward from its state
  // at t = 0 arrives at phi0 at rest.
  const PassageSample& first = sim.result.samples.front();
  ASSERT_EQ(first.t_s, 0.0);
  const CarrierModel model =
      BuildCarrierModel(p.installation, p.installation.FindLoadCase(5), p.options, p.tables);
  BullWheelPathParameters path_parameters = PathParametersFrom(p.installation.bull_wheel, 2.6);
  path_parameters.straight_after_m = 0.0;
  path_parameters.wrap_angle_rad = Deg(30.0);
  IntegratorSettings settings;
  settings.output_interval_s = 0.01;
  const BullWheelPath path(path_parameters);
  const PassageResult forward = IntegratePassage(model, path, first.q, first.q_dot, settings);
  for (const PassageSample& s : forward.boundary_samples) {
    if (std::abs(s.t_s - t_arrival) > 1e-12) continue;
    EXPECT_NEAR(s.q(0), p.installation.FindLoadCase(5).phi0_rad, 1e-6);
    EXPECT_LT(s.q_dot.norm(), 1e-6);
  }
  // "start": phi0 at t = 0 instead. The chair then swings on the straight and
  // arrives 0.1 mm inside the insert: the ring needs its lead-in (issue 27).
  p.installation.simulation.initial_state = SimulationControls::InitialState::kStart;
  p.installation.hold_down_ring.lead_in_angle_rad = Deg(10.0);
  const PassageSimulation start = p.Run();
  EXPECT_EQ(start.summary.t_initial_s, 0.0);
  EXPECT_NEAR(start.result.samples.front().q(0), p.installation.FindLoadCase(5).phi0_rad, 1e-15);
}

TEST(EntryState, ResultsOnAndAfterTheWheelDoNotDependOnStraightBefore) {
  std::vector<PassageSimulation> runs;
  for (const double straight : {2.0, 5.0, 8.0}) {
    ReferencePassage p;
    p.installation.bull_wheel.straight_before_m = straight;
    runs.push_back(p.Run());
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const PassageSummary& a = runs[0].summary;
    const PassageSummary& b = runs[r].summary;
    // The end of the passage, and every contact event, at the same time after entry.
    EXPECT_LT((runs[0].result.final_state - runs[r].result.final_state).norm(), 1e-7) << r;
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t c = 0; c < a.contacts.size(); ++c) {
      EXPECT_NEAR(a.contacts[c].t_on_s - a.t_entry_s, b.contacts[c].t_on_s - b.t_entry_s, 1e-7);
      EXPECT_NEAR(a.contacts[c].t_off_s - a.t_entry_s, b.contacts[c].t_off_s - b.t_entry_s, 1e-7);
    }
    // The peaks on the wheel, to the output grid's resolution (10 ms here:
    // the grid moves against the entry by the straight's travel time).
    EXPECT_NEAR(a.Peak("MC_abs_Nm").value, b.Peak("MC_abs_Nm").value, 2e-3 * std::abs(a.Peak("MC_abs_Nm").value));
  }
  // With "start", the arbitrary straight decides the phase of arrival, and
  // so the state the chair ends the passage in. (Not necessarily its peak:
  // with the reference's swing damping on the wheel, 1500 N m s/rad, LC5's
  // peak |M_C| moved only 0.2 % between the two straights.)
  std::vector<Eigen::Matrix<double, 6, 1>> start_final;
  for (const double straight : {2.0, 5.0}) {
    ReferencePassage p;
    p.installation.bull_wheel.straight_before_m = straight;
    p.installation.simulation.initial_state = SimulationControls::InitialState::kStart;
    p.installation.hold_down_ring.lead_in_angle_rad = Deg(10.0);  // it may arrive inside the insert (issue 27)
    start_final.push_back(p.Run().result.final_state);
  }
  EXPECT_GT((start_final[0] - start_final[1]).norm(), 1e-3);
}

TEST(EntryState, NeedsHalfTheTransitionOfStraightBefore) {
  ReferencePassage p;
  p.installation.bull_wheel.straight_before_m = 0.1;
  try {
    p.Run();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("straight_before"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("transition_length"), std::string::npos) << e.what();
  }
}

TEST(EntrySwingEnvelope, HoldsEverySinglePassagesPeakAndStartsOnTheFreeSwing) {
  ReferencePassage p;
  p.options.entry_swing_phases = 4;
  // Phase 180 deg arrives at -8.5 deg, 1 mm inside the insert at the entry:
  // with the insert's lead-in it is caught as the insert rises (issue 27).
  p.installation.hold_down_ring.lead_in_angle_rad = Deg(10.0);
  const PassageSimulation sim = p.Run();
  ASSERT_TRUE(sim.summary.envelope.has_value());
  const EntrySwingEnvelope& e = *sim.summary.envelope;
  ASSERT_EQ(e.phases, 4);
  ASSERT_EQ(e.q_entry.size(), 4u);
  // Phase 0 is the load case's own entry state.
  EXPECT_EQ(e.q_entry[0], sim.summary.q0);
  EXPECT_EQ(e.q_dot_entry[0], Eigen::Vector3d::Zero());
  // Half a period on: the other turning point (at rest again, on the other side of the rest angle).
  EXPECT_LT(std::abs(e.q_dot_entry[2](0)), 0.02 * std::abs(e.q_dot_entry[1](0)));
  EXPECT_GT(e.period_s, 1.0);
  EXPECT_LT(e.period_s, 5.0);
  // Every phase's passage, run alone, peaks no higher than the envelope.
  const CarrierModel model = BuildCarrierModel(p.installation, p.installation.FindLoadCase(5), p.options, p.tables);
  const BullWheelPath path(PathParametersFrom(p.installation.bull_wheel, 2.6));
  IntegratorSettings settings;
  settings.output_interval_s = 0.01;
  settings.relative_tolerance = p.installation.simulation.relative_tolerance;
  settings.absolute_tolerance = p.installation.simulation.absolute_tolerance;
  bool some_phase_other_than_0_wins = false;
  for (int k = 0; k < 4; ++k) {
    const PassageResult r =
        IntegratePassage(model, path, PassageStart{sim.summary.t_initial_s, e.q_entry[k], e.q_dot_entry[k], k == 0}, settings);
    double peak = 0.0;
    for (const PassageSample& s : r.samples) peak = std::max(peak, s.joint.MC_1.norm());
    for (const PassageSample& s : r.boundary_samples) peak = std::max(peak, s.joint.MC_1.norm());
    const PeakValue* env = nullptr;
    for (const PeakValue& v : e.peaks)
      if (v.name == "MC_abs_Nm") env = &v;
    ASSERT_NE(env, nullptr);
    EXPECT_GE(std::abs(env->value), peak * (1.0 - 1e-12)) << k;
    if (env->entry_swing_phase == k) {
      EXPECT_NEAR(std::abs(env->value), peak, 1e-9 * peak) << k;
    }
    some_phase_other_than_0_wins |= env->entry_swing_phase != 0;
  }
  (void)some_phase_other_than_0_wins;
  // The single passage's peaks are each at most the envelope's.
  for (std::size_t i = 0; i < e.peaks.size(); ++i) {
    EXPECT_GE(std::abs(e.peaks[i].value), std::abs(sim.summary.peaks[i].value)) << e.peaks[i].name;
  }
  EXPECT_LE(e.phi_min.value, sim.summary.phi_min.value);
  EXPECT_GE(e.phi_max.value, sim.summary.phi_max.value);
}

TEST(EntrySwingEnvelope, TooManyPhasesIsAnInputError) {
  ReferencePassage p;
  p.options.entry_swing_phases = 361;
  EXPECT_THROW(p.Run(), InputError);
  p.options.entry_swing_phases = -1;
  EXPECT_THROW(p.Run(), InputError);
}

}  // namespace
}  // namespace simchair::entry_exit_test
