// The passage on the reference installation with the default entry and exit
// (docs/dynamics.md "Entry and exit", "Initial state", "Entry-swing
// envelope"): the finite transition of K0 over the grip's jaws, the momentum
// switch it converges to, and Table 1's phi0 held where the chair reaches the
// wheel. Prints the tables docs/dynamics.md quotes (what each modelling choice
// does to the peak loads), asserts the relations the independent
// derivation found, and compares load case 6 with its golden file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "stages/simulate_stage.h"
#include "dynamics_test_support.h"
#include "golden_peaks.h"

namespace simchair {
namespace {

enum class Model { kPaperStart, kMomentumStart, kTransitionStart, kDefault };
const char* ModelName(Model m) {
  switch (m) {
    case Model::kPaperStart: return "paper switch, phi0 at start";
    case Model::kMomentumStart: return "momentum switch, phi0 at start";
    case Model::kTransitionStart: return "0.30 m transition, phi0 at start";
    case Model::kDefault: return "0.30 m transition, phi0 at entry (default)";
  }
  return "?";
}

class EntryAndExit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    installation_ = new Installation(LoadInstallation(testing::ReferenceInstallationFile()));
    tables_ = new PassageTables(testing::ReferenceTables());
  }
  static void TearDownTestSuite() {
    delete installation_;
    delete tables_;
  }
  static Installation With(Model m) {
    Installation inst = *installation_;
    const bool sudden = m == Model::kPaperStart || m == Model::kMomentumStart;
    if (sudden) inst.bull_wheel.entry_transition_length_m = 0.0;
    inst.bull_wheel.entry_switch =
        m == Model::kPaperStart ? BullWheelParameters::Switch::kPaper : BullWheelParameters::Switch::kMomentum;
    inst.simulation.initial_state =
        m == Model::kDefault ? SimulationControls::InitialState::kEntry : SimulationControls::InitialState::kStart;
    return inst;
  }
  static PassageSimulation Run(const Installation& inst, int load_case, double speed, bool rings = true,
                               int phases = 0) {
    SimulateOptions o;
    o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
    o.load_case_id = load_case;
    o.speed_m_per_s = speed;
    o.output_interval_s = 1e-3;
    o.hold_down_ring_on = o.guide_ring_on = rings;
    if (phases > 0) o.entry_swing_phases = phases;
    PassageTables tables = *tables_;
    if (!rings) tables.hold_down.reset(), tables.guide_ring.reset();
    return SimulatePassage(inst, o, tables);
  }
  static Installation* installation_;
  static PassageTables* tables_;
};
Installation* EntryAndExit::installation_ = nullptr;
PassageTables* EntryAndExit::tables_ = nullptr;

double MaxAbsBeta(const PassageResult& r) {
  double m = 0.0;
  for (const PassageSample& s : r.samples) m = std::max(m, std::abs(s.q(1)));
  return m;
}

TEST_F(EntryAndExit, DefaultsAreTheFiniteTransitionAndTheEntryState) {
  EXPECT_EQ(installation_->bull_wheel.entry_transition_length_m, 0.30);
  EXPECT_EQ(installation_->simulation.initial_state, SimulationControls::InitialState::kEntry);
}

// The independent derivation (Omega ramped over tau -> 0; LC6 at
// 2.6 m/s, a linear liner, no rings) found the torsion beta 10.3 deg and
// |M_Cz| 2.0 kN m with the momenta continuous against 0.77 deg and 0.43 kN m
// with the rates continuous. With the reference's fitted liner the figures
// differ, the ratio is what must hold: several times.
TEST_F(EntryAndExit, TheRatesContinuousSwitchUnderestimatesTheTorsionSeveralTimes) {
  std::printf("LC6 2.6 m/s, rings off:\n");
  std::map<Model, std::pair<double, double>> beta_mcz;
  for (Model m : {Model::kPaperStart, Model::kMomentumStart, Model::kTransitionStart}) {
    const PassageSimulation p = Run(With(m), 6, 2.6, false);
    beta_mcz[m] = {MaxAbsBeta(p.result), std::abs(p.summary.Peak("MC_z_Nm").value)};
    std::printf("  %-36s max|beta| %6.2f deg  max|M_Cz| %6.0f N m  max|M_C| %6.0f N m\n", ModelName(m),
                beta_mcz[m].first * 180 / M_PI, beta_mcz[m].second, p.summary.Peak("MC_abs_Nm").value);
  }
  const auto& paper = beta_mcz[Model::kPaperStart];
  const auto& momentum = beta_mcz[Model::kMomentumStart];
  const auto& transition = beta_mcz[Model::kTransitionStart];
  EXPECT_GT(momentum.first, 4.0 * paper.first);
  EXPECT_GT(momentum.second, 3.0 * paper.second);
  // Over 0.30 m (0.115 s, short against the torsion period) the transition
  // gives nearly the sudden momentum switch's torsion.
  EXPECT_NEAR(transition.first, momentum.first, 0.15 * momentum.first);
}

// Each modelling choice on the reference (all six load cases at 2.6 m/s,
// rings on): the table docs/dynamics.md quotes.
TEST_F(EntryAndExit, WhatEachChoiceDoesToThePeakLoads) {
  std::printf("| model | LC | peak abs(M_C) N m | peak abs(C) N m | peak abs(M_Cz) N m | max abs(beta) deg | ring contacts |\n");
  std::map<Model, std::map<int, double>> beta;
  for (Model m : {Model::kPaperStart, Model::kMomentumStart, Model::kTransitionStart, Model::kDefault}) {
    for (int lc = 1; lc <= 6; ++lc) {
      const PassageSimulation p = Run(With(m), lc, 2.6);
      beta[m][lc] = MaxAbsBeta(p.result);
      std::printf("| %s | %d | %.0f | %.0f | %.0f | %.2f | %zu |\n", ModelName(m), lc,
                  p.summary.Peak("MC_abs_Nm").value, p.summary.Peak("C_abs_N").value,
                  std::abs(p.summary.Peak("MC_z_Nm").value), beta[m][lc] * 180 / M_PI, p.summary.contacts.size());
    }
  }
  // The momentum switch twists every chair at least twice as far as the
  // paper's (the peak |M_C| of a ring contact can be set by other loads) --
  // but LC4, whose three ring contacts twist it themselves: with the rings
  // fixed to the wheel their force at H and P, off the plane y0 = 0, is along
  // the wheel's radius there, with a moment about z1 (paper switch 4.64 deg
  // against 4.23 deg when the rings moved with A; momentum switch 8.49 against
  // 10.51 deg).
  for (int lc = 1; lc <= 6; ++lc) {
    EXPECT_GT(beta[Model::kMomentumStart][lc], (lc == 4 ? 1.6 : 2.0) * beta[Model::kPaperStart][lc]) << lc;
    EXPECT_NEAR(beta[Model::kTransitionStart][lc], beta[Model::kMomentumStart][lc],
                0.25 * beta[Model::kMomentumStart][lc]) << lc;  // 0.30 m over 0.12 s: the torsion builds up a little less
  }
}

// Issue 14 "curves that cover the motion": the reference's insert curve
// (computed to 65 % of the insert, 16.25 mm), cushion table and liner curve
// (the pull test's range) cover every contact and every swing in the liner
// of the 30 passages of `simchair run` (six load cases, the file's five
// speeds, defaults): no table is left for its linear extension. (Before the
// reference's revision, LC3-LC6 swung past the liner's range at 2.6-2.8 m/s.)
TEST_F(EntryAndExit, TheRingCurvesCoverTheMotionOfAllThirtyPassages) {
  const Installation& inst = *installation_;
  ASSERT_EQ(inst.rope.speeds_m_per_s.size(), 5u);
  double deepest = 0.0;
  int passages = 0, liner_beyond = 0;
  for (const LoadCase& lc : inst.load_cases) {
    for (double v : inst.rope.speeds_m_per_s) {
      SimulateOptions o;
      o.refuse_contact_inside_ring_at_entry = false;  // the paper's model: rings in place at entry, whatever the swing
      o.load_case_id = lc.id;
      o.speed_m_per_s = v;
      o.output_interval_s = 1e-3;
      const PassageSimulation p = SimulatePassage(inst, o, *tables_);
      ++passages;
      for (const PassageSample& s : p.result.samples)
        if (s.contact[kHoldDownRingElement]) deepest = std::max(deepest, s.loads.hold_down_depth_m);
      for (const TableExcursion& e : p.summary.table_excursions) {
        ADD_FAILURE() << "LC" << lc.id << " at " << v << " m/s: " << e.table << " " << e.argument << " reached "
                      << e.reached;
        liner_beyond += e.table == "liner";
      }
    }
  }
  std::printf("30 passages: deepest insert depth %.2f mm of the computed %.2f mm; liner range left in %d\n",
              1e3 * deepest, 1e3 * inst.hold_down_ring.model.max_depth_fraction * inst.hold_down_ring.insert_thickness_m,
              liner_beyond);
  EXPECT_EQ(passages, 30);
  EXPECT_GT(deepest, 0.010);  // the old 10 mm curve did not cover it
  EXPECT_LT(deepest, inst.hold_down_ring.model.max_depth_fraction * inst.hold_down_ring.insert_thickness_m);
}

// "start" makes the loads hinge on the arbitrary straight_before; "entry" does not.
TEST_F(EntryAndExit, StraightBeforeMovesTheStartStateOnlyNotTheEntryState) {
  std::printf("| straight_before m | LC4 peak abs(M_C), start | LC4 peak abs(M_C), entry |\n");
  double start_min = 1e300, start_max = 0.0, entry_min = 1e300, entry_max = 0.0;
  for (double straight : {2.0, 3.5, 5.0, 6.5, 8.0}) {
    Installation start = With(Model::kTransitionStart), entry = With(Model::kDefault);
    start.bull_wheel.straight_before_m = entry.bull_wheel.straight_before_m = straight;
    const double a = Run(start, 4, 2.6).summary.Peak("MC_abs_Nm").value;
    const double b = Run(entry, 4, 2.6).summary.Peak("MC_abs_Nm").value;
    std::printf("| %.1f | %.0f | %.0f |\n", straight, a, b);
    start_min = std::min(start_min, a), start_max = std::max(start_max, a);
    entry_min = std::min(entry_min, b), entry_max = std::max(entry_max, b);
  }
  EXPECT_GT(start_max, 1.2 * start_min);
  // 1 ms output grid against the entry instant: the peak is sampled within 1e-3 of itself.
  EXPECT_LT(entry_max - entry_min, 1e-3 * entry_max);
}

// The envelope over 16 entry-swing phases against the single passage.
TEST_F(EntryAndExit, EnvelopeOverTheEntrySwing) {
  std::printf("| LC | single passage peak abs(M_C) N m | envelope (16 phases) N m | phase deg | period s |\n");
  for (int lc = 1; lc <= 6; ++lc) {
    const PassageSimulation p = Run(With(Model::kDefault), lc, 2.6, true, 16);
    ASSERT_TRUE(p.summary.envelope.has_value());
    const EntrySwingEnvelope& e = *p.summary.envelope;
    const PeakValue* env = nullptr;
    for (const PeakValue& v : e.peaks)
      if (v.name == "MC_abs_Nm") env = &v;
    ASSERT_NE(env, nullptr);
    std::printf("| %d | %.0f | %.0f | %.1f | %.3f |\n", lc, p.summary.Peak("MC_abs_Nm").value, env->value,
                360.0 * env->entry_swing_phase / 16, e.period_s);
    EXPECT_GE(env->value, p.summary.Peak("MC_abs_Nm").value);
  }
}

double MaxAbsOver(const PassageResult& r, double t0, double t1, int coordinate, bool moment_y = false) {
  double m = 0.0;
  for (const PassageSample& s : r.samples)
    if (s.t_s >= t0 && s.t_s <= t1) m = std::max(m, std::abs(moment_y ? s.joint.MC_1.y() : s.q(coordinate)));
  return m;
}

// The paper's statements with the defaults on the revised reference (issue 14
// "a reference on which the paper holds", data/reference/SOURCE.md): all
// hold but LC5's greatest load at entry since issue 30 (below). tests/pipeline/reference_run_regression_test.cpp checks the same on
// `simchair run`'s files; here on the 1 ms samples of SimulatePassage. A
// change of any is a change of the model or the data and must be looked at.
TEST_F(EntryAndExit, PaperFindingsWithTheDefaults) {
  const PassageSimulation lc6 = Run(*installation_, 6, 2.6);
  const double t0 = lc6.summary.t_entry_s, t1 = lc6.summary.t_exit_s, mid = 0.5 * (t0 + t1);
  const double t_end = lc6.summary.duration_s;
  // 1. LC1 touches neither ring at 2.6 m/s.
  const bool lc1_free = Run(*installation_, 1, 2.6).summary.contacts.empty();
  // 2. LC6 loads the grip most of the six (|C| and |M_C|), single passage.
  bool lc6_most = true;
  for (int lc = 1; lc <= 5; ++lc) {
    const PassageSimulation p = Run(*installation_, lc, 2.6);
    lc6_most &= p.summary.Peak("MC_abs_Nm").value < lc6.summary.Peak("MC_abs_Nm").value &&
                p.summary.Peak("C_abs_N").value < lc6.summary.Peak("C_abs_N").value;
  }
  // 3. LC6: M_Cy grows with the dwell time (its largest value and its mean
  // over the second half of the wheel at least 1.3 times the first half's).
  double mean_first = 0.0, mean_second = 0.0;
  int n_first = 0, n_second = 0;
  for (const PassageSample& s : lc6.result.samples) {
    if (s.t_s >= t0 && s.t_s < mid) mean_first += std::abs(s.joint.MC_1.y()), ++n_first;
    if (s.t_s >= mid && s.t_s <= t1) mean_second += std::abs(s.joint.MC_1.y()), ++n_second;
  }
  mean_first /= n_first, mean_second /= n_second;
  const bool dwell = MaxAbsOver(lc6.result, mid, t1, 0, true) > 1.3 * MaxAbsOver(lc6.result, t0, mid, 0, true) &&
                     mean_second > 1.3 * mean_first;
  // 4. beta set off at entry and at exit, dying out after it.
  const bool torsion = MaxAbsOver(lc6.result, t0, t0 + 1.0, 1) > 1e-3 &&
                       MaxAbsOver(lc6.result, t1, t1 + 1.0, 1) > 1e-3 &&
                       MaxAbsOver(lc6.result, t_end - 1.0, t_end, 1) < 0.5 * MaxAbsOver(lc6.result, t1, t1 + 2.0, 1);
  // 5. LC5: the greatest load at entry -- the insert contact begins within the
  // entry jolt (lift ramp + K0 transition) and every peak falls in that first
  // compression, before the insert first gives way (depth 1 % below its
  // largest so far). Within 0.1 s of the entry instant it does not (printed).
  const PassageSimulation lc5 = Run(*installation_, 5, 2.6);
  const Installation& inst = *installation_;
  const double jolt_s =
      (inst.bull_wheel.entry_ramp_length_m + inst.bull_wheel.entry_transition_length_m) / lc5.summary.speed_m_per_s;
  double t_on = -1.0, t_gives_way = lc5.summary.duration_s, deepest = 0.0;
  for (const PassageSample& s : lc5.result.samples) {
    const double d = s.contact[kHoldDownRingElement] ? s.loads.hold_down_depth_m : 0.0;
    if (s.t_s < lc5.summary.t_entry_s || (t_on < 0.0 && d <= 0.0)) continue;
    if (t_on < 0.0) t_on = s.t_s;
    if (d >= deepest) {
      deepest = d;
    } else if (d < 0.99 * deepest) {
      t_gives_way = s.t_s;
      break;
    }
  }
  bool lc5_entry = t_on >= 0.0 && t_on <= lc5.summary.t_entry_s + jolt_s;
  bool lc5_within_0_1_s = true;
  for (const char* name : {"MC_abs_Nm", "MC_y_Nm", "C_abs_N", "Mb_AA_y_Nm", "N_AA_N", "Q_AA_x_N"}) {
    const PeakValue& peak = lc5.summary.Peak(name);
    lc5_entry &= peak.t_s >= lc5.summary.t_entry_s && peak.t_s <= t_gives_way;
    lc5_within_0_1_s &= peak.t_s <= lc5.summary.t_entry_s + 0.1;
  }
  // 6. In contact at phi = -7.4 deg in the nominal state (Fig. 8).
  const bool fig8 = inst.hold_down_ring.contact_angle_rad > -7.4 * M_PI / 180;
  std::printf("with the defaults: LC1 free %s, LC6 most %s, M_Cy grows %s (mean %.0f -> %.0f N m), torsion at "
              "entry/exit %s, LC5 at entry %s (contact %.3f s after entry, gives way at %.3f s; peak |M_C| %.0f N m "
              "%.3f s after entry; within 0.1 s: %s), Fig. 8 %s\n",
              lc1_free ? "yes" : "no", lc6_most ? "yes" : "no", dwell ? "yes" : "no", mean_first, mean_second,
              torsion ? "yes" : "no", lc5_entry ? "yes" : "no", t_on - lc5.summary.t_entry_s,
              t_gives_way - lc5.summary.t_entry_s, lc5.summary.Peak("MC_abs_Nm").value,
              lc5.summary.Peak("MC_abs_Nm").t_s - lc5.summary.t_entry_s, lc5_within_0_1_s ? "yes" : "no",
              fig8 ? "yes" : "no");
  EXPECT_TRUE(lc1_free);
  EXPECT_TRUE(lc6_most);
  EXPECT_TRUE(dwell);
  EXPECT_TRUE(torsion);
  // Held until issue 30 calibrated the insert's contact_length (0.080 -> 0.018
  // m, data/reference/SOURCE.md): the 4.4 x softer insert lets LC5 swing out
  // farther, and its largest |M_C| now comes 1.8 s after entry, late on the
  // wheel (2865 N m; the first compression gives way at 0.75 s). The paper's
  // mechanism, the insert pressed from the instant of entry, still gives the
  // entry peak (passage_findings_regression_test.cpp,
  // LoadCase5GreatestLoadAtEntryWhenTheHoldDownRingActsAtEntry).
  EXPECT_FALSE(lc5_entry);
  EXPECT_TRUE(fig8);
}

// Golden regression: every peak of load case 6 at 2.6 m/s with the defaults.
// Tolerance 1e-6 relative (+ 1e-6 of the largest peak of the same unit), far
// above the integrator's reproducibility at the default tolerance and far
// below any change of the model. SIMCHAIR_UPDATE_GOLDEN=1 rewrites the file.
TEST_F(EntryAndExit, LoadCase6PeaksMatchTheGoldenFile) {
  testing::ExpectPeaksMatchGoldenFile(Run(*installation_, 6, 2.6).summary, "lc6_2.6mps_peaks_entry.csv", 1e-6,
                                      "peaks of LC6 at 2.6 m/s, reference installation with its defaults (0.30 m "
                                      "transition, phi0 at entry), tests/dynamics/reference_tables "
                                      "(passage_entry_regression_test)");
}

}  // namespace
}  // namespace simchair
