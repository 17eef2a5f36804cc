#include "dynamics/simulate_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/mass_properties.h"
#include "core/plot_decimation.h"
#include "dynamics/passage_table_checks.h"
#include "fe/rubber_stage.h"
#include "core/table_provenance.h"
#include "dynamics/section_stress_history.h"
#include "simchair/version.h"

namespace simchair {

namespace {

struct Column {
  const char* name;
  std::function<double(const PassageSample&)> get;
  bool is_load;  // gets a peak in the summary
};

const std::vector<Column>& TimeseriesColumns() {
  static const std::vector<Column> columns = {
      {"t_s", [](const PassageSample& s) { return s.t_s; }, false},
      {"s_m", [](const PassageSample& s) { return s.s_m; }, false},
      {"phase", [](const PassageSample& s) { return static_cast<double>(s.phase); }, false},
      {"phi_rad", [](const PassageSample& s) { return s.q(0); }, false},
      {"beta_rad", [](const PassageSample& s) { return s.q(1); }, false},
      {"chi_rad", [](const PassageSample& s) { return s.q(2); }, false},
      {"phi_dot_rad_s", [](const PassageSample& s) { return s.q_dot(0); }, false},
      {"beta_dot_rad_s", [](const PassageSample& s) { return s.q_dot(1); }, false},
      {"chi_dot_rad_s", [](const PassageSample& s) { return s.q_dot(2); }, false},
      {"C_x_N", [](const PassageSample& s) { return s.joint.C_1.x(); }, true},
      {"C_y_N", [](const PassageSample& s) { return s.joint.C_1.y(); }, true},
      {"C_z_N", [](const PassageSample& s) { return s.joint.C_1.z(); }, true},
      {"MC_x_Nm", [](const PassageSample& s) { return s.joint.MC_1.x(); }, true},
      {"MC_y_Nm", [](const PassageSample& s) { return s.joint.MC_1.y(); }, true},
      {"MC_z_Nm", [](const PassageSample& s) { return s.joint.MC_1.z(); }, true},
      {"phi_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(0); }, false},
      {"beta_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(1); }, false},
      {"chi_ddot_rad_s2", [](const PassageSample& s) { return s.q_ddot(2); }, false},
      {"C2_x_N", [](const PassageSample& s) { return s.joint.C_2.x(); }, true},
      {"C2_y_N", [](const PassageSample& s) { return s.joint.C_2.y(); }, true},
      {"C2_z_N", [](const PassageSample& s) { return s.joint.C_2.z(); }, true},
      {"MC2_x_Nm", [](const PassageSample& s) { return s.joint.MC_2.x(); }, true},
      {"MC2_y_Nm", [](const PassageSample& s) { return s.joint.MC_2.y(); }, true},
      {"MC2_z_Nm", [](const PassageSample& s) { return s.joint.MC_2.z(); }, true},
      {"A_x_N", [](const PassageSample& s) { return s.joint.A_1.x(); }, true},
      {"A_y_N", [](const PassageSample& s) { return s.joint.A_1.y(); }, true},
      {"A_z_N", [](const PassageSample& s) { return s.joint.A_1.z(); }, true},
      {"MA_x_Nm", [](const PassageSample& s) { return s.joint.MA_1.x(); }, true},
      {"MA_y_Nm", [](const PassageSample& s) { return s.joint.MA_1.y(); }, true},
      {"MA_z_Nm", [](const PassageSample& s) { return s.joint.MA_1.z(); }, true},
      {"N_AA_N", [](const PassageSample& s) { return s.section.N_N; }, true},
      {"Q_AA_x_N", [](const PassageSample& s) { return s.section.Q_x_N; }, true},
      {"Q_AA_y_N", [](const PassageSample& s) { return s.section.Q_y_N; }, true},
      {"T_AA_Nm", [](const PassageSample& s) { return s.section.T_Nm; }, true},
      {"Mb_AA_x_Nm", [](const PassageSample& s) { return s.section.Mb_x_Nm; }, true},
      {"Mb_AA_y_Nm", [](const PassageSample& s) { return s.section.Mb_y_Nm; }, true},
      {"liner_M_Nm", [](const PassageSample& s) { return s.loads.liner_moment_Nm; }, true},
      {"torsion_M_Nm", [](const PassageSample& s) { return s.loads.torsion_moment_Nm; }, true},
      {"hold_down_contact", [](const PassageSample& s) { return s.contact.hold_down ? 1.0 : 0.0; }, false},
      {"hold_down_M_Nm", [](const PassageSample& s) { return s.loads.hold_down_moment_Nm; }, true},
      {"guide_ring_contact", [](const PassageSample& s) { return s.contact.guide_ring ? 1.0 : 0.0; }, false},
      {"guide_ring_depth_m", [](const PassageSample& s) { return s.loads.guide_ring_depth_m; }, false},
      {"guide_ring_F_h_N", [](const PassageSample& s) { return s.loads.guide_ring_F_h_N; }, true},
      {"guide_ring_F_v_N", [](const PassageSample& s) { return s.loads.guide_ring_F_v_N; }, true},
      {"energy_J", [](const PassageSample& s) { return s.energy_J; }, false},
  };
  return columns;
}

const char* PhaseName(PassagePhase phase) {
  switch (phase) {
    case PassagePhase::kStraightBefore: return "straight before";
    case PassagePhase::kBullWheel: return "bull wheel";
    case PassagePhase::kStraightAfter: return "straight after";
  }
  return "?";
}

void Track(PeakValue* peak, double value, const PassageSample& s) {
  if (std::abs(value) > std::abs(peak->value)) {
    peak->value = value;
    peak->t_s = s.t_s;
    peak->phase = s.phase;
  }
}

PassageSummary Summarize(const PassageResult& result) {
  PassageSummary summary;
  std::vector<const PassageSample*> all;
  for (const PassageSample& s : result.samples) all.push_back(&s);
  for (const PassageSample& s : result.boundary_samples) all.push_back(&s);
  // Samples outer, columns inner: each sample is read once (a passage's
  // samples are several MB; a pass per column would stream them 37 times).
  std::vector<const Column*> loads;
  for (const Column& c : TimeseriesColumns())
    if (c.is_load) loads.push_back(&c);
  summary.peaks.reserve(loads.size() + 3);
  for (const Column* c : loads) summary.peaks.push_back(PeakValue{c->name});
  for (const PassageSample* s : all)
    for (size_t i = 0; i < loads.size(); ++i) Track(&summary.peaks[i], loads[i]->get(*s), *s);
  PeakValue c_abs{"C_abs_N"}, mc_abs{"MC_abs_Nm"}, ma_abs{"MA_abs_Nm"};
  double max_mc_x = 0.0, max_ma_free = 0.0;
  summary.phi_min = {"phi_min_rad", std::numeric_limits<double>::infinity()};
  summary.phi_max = {"phi_max_rad", -std::numeric_limits<double>::infinity()};
  summary.hold_down_moment_peak = {"hold_down_M_Nm"};
  summary.guide_ring_force_peak = {"guide_ring_F_N"};
  for (const PassageSample* s : all) {
    Track(&c_abs, s->joint.C_1.norm(), *s);
    Track(&mc_abs, s->joint.MC_1.norm(), *s);
    Track(&ma_abs, s->joint.MA_1.norm(), *s);
    max_mc_x = std::max(max_mc_x, std::abs(s->joint.MC_pin_axis_Nm));
    max_ma_free = std::max({max_ma_free, std::abs(s->joint.MA_about_y0_Nm), std::abs(s->joint.MA_about_z1_Nm)});
    if (s->q(0) < summary.phi_min.value) summary.phi_min = {"phi_min_rad", s->q(0), s->t_s, s->phase};
    if (s->q(0) > summary.phi_max.value) summary.phi_max = {"phi_max_rad", s->q(0), s->t_s, s->phase};
    Track(&summary.hold_down_moment_peak, s->loads.hold_down_moment_Nm, *s);
    Track(&summary.guide_ring_force_peak, std::hypot(s->loads.guide_ring_F_h_N, s->loads.guide_ring_F_v_N), *s);
  }
  summary.peaks.push_back(c_abs);
  summary.peaks.push_back(mc_abs);
  summary.peaks.push_back(ma_abs);
  summary.mc_pin_axis_ratio = mc_abs.value > 0.0 ? max_mc_x / mc_abs.value : 0.0;
  summary.ma_free_axes_ratio = ma_abs.value > 0.0 ? max_ma_free / ma_abs.value : 0.0;
  summary.contacts = result.contacts;
  summary.statistics = result.statistics;
  return summary;
}

IntegratorSettings SettingsFor(const Installation& installation, const SimulateOptions& options) {
  IntegratorSettings settings;
  const SimulationControls& sim = installation.simulation;
  settings.relative_tolerance = options.relative_tolerance.value_or(
      sim.relative_tolerance > 0.0 ? sim.relative_tolerance : kDefaultRelativeTolerance);
  settings.absolute_tolerance = options.absolute_tolerance.value_or(
      sim.absolute_tolerance > 0.0 ? sim.absolute_tolerance : kDefaultAbsoluteTolerance);
  settings.output_interval_s = options.output_interval_s > 0.0   ? options.output_interval_s
                               : sim.output_interval_s > 0.0 ? sim.output_interval_s
                                                             : 1e-3;
  return settings;
}

// The modelled range (core/installation.h); the warning band is the caller's.
void CheckSpeed(double speed) { CheckRopeSpeed(speed, "--speed"); }

// The samples a passage keeps are bounded (kMaximumTimeseriesRows): a clear
// error before integrating instead of an allocation failure or hours of output.
void CheckTimeseriesRows(double duration_s, double output_interval_s, int load_case_id, double speed_m_per_s) {
  const double rows = std::floor(duration_s / output_interval_s) + 1.0;
  if (!(rows <= static_cast<double>(kMaximumTimeseriesRows))) {
    std::ostringstream message;
    message << "LC" << load_case_id << " at " << speed_m_per_s << " m/s: a passage of " << duration_s
            << " s sampled every " << output_interval_s << " s gives " << rows << " time-series rows, more than the "
            << kMaximumTimeseriesRows << " simchair keeps; expected a larger output interval (--dt-out, "
               "[simulation] output_interval) of at least "
            << duration_s / static_cast<double>(kMaximumTimeseriesRows - 1) << " s";
    throw InputError(message.str());
  }
}

SpringTable ReadTable(const std::filesystem::path& file, const std::vector<std::string>& columns,
                      const char* option, TableLayout layout = TableLayout::kCurve) {
  if (file.empty()) throw InputError(std::string("no table given for ") + option);
  if (!std::filesystem::exists(file)) {
    throw InputError(file.string() + ": not found (" + option +
                     "; write it with the stage that produces it, or name another file)");
  }
  TableReadOptions read;
  read.required_columns = columns;
  read.layout = layout;
  return ReadSpringTable(file, read);
}

}  // namespace

const PeakValue& PassageSummary::Peak(const std::string& name) const {
  for (const PeakValue& p : peaks)
    if (p.name == name) return p;
  throw std::out_of_range("no peak named " + name);
}

PassageTables ReadPassageTables(const SimulateOptions& options) {
  PassageTables tables;
  tables.liner = ReadTable(options.liner_table, {"phi_rad", "M_Nm"}, "--liner-table");
  tables.liner_name = options.liner_table.string();
  CheckLinerTable(*tables.liner, tables.liner_name);
  if (options.hold_down_ring_on) {
    tables.hold_down = ReadTable(options.hold_down_table, {"phi_rad", "M_Nm"}, "--hold-down-table");
    tables.hold_down_name = options.hold_down_table.string();
    CheckHoldDownTable(*tables.hold_down, tables.hold_down_name);
  }
  if (options.guide_ring_on) {
    // The effective table over (offset, depth) (combine's guide_ring_effective_offsets.csv, a grid) or
    // over depth alone (guide_ring_effective.csv: the same at every offset).
    tables.guide_ring = ReadTable(options.guide_ring_table, {"depth_m", "F_h_N", "F_v_N"}, "--guide-ring-table",
                                  TableLayout::kFree);
    tables.guide_ring_name = options.guide_ring_table.string();
    CheckGuideRingTable(*tables.guide_ring, tables.guide_ring_name);
    CushionForceTable(*tables.guide_ring, tables.guide_ring_name);  // InputError unless a curve or a full grid
  }
  return tables;
}

void CheckTablesFitInstallation(const Installation& installation, const SimulateOptions& options,
                                const PassageTables& tables) {
  if (options.accept_table_mismatch) return;
  auto check = [&](const std::optional<SpringTable>& table, const std::string& name, const TableProvenance& expected) {
    if (!table) return;
    const std::vector<std::string> mismatches = ProvenanceMismatches(table->metadata, expected);
    if (mismatches.empty()) return;
    std::string message = name + ": made for other installation values than " + installation.source.string() + ":";
    for (const std::string& m : mismatches) message += "\n  " + m;
    message += "\nrerun `simchair fit-liner` / `simchair combine` (or `simchair run`) for this installation, or pass "
               "--accept-table-mismatch "
               "to use the table on purpose";
    throw InputError(message);
  };
  check(tables.liner, tables.liner_name, LinerTableProvenance(installation));
  check(tables.hold_down, tables.hold_down_name, HoldDownTableProvenance(installation));
  check(tables.guide_ring, tables.guide_ring_name, GuideRingTableProvenance(installation));
}

CarrierModel BuildCarrierModel(const Installation& installation, const LoadCase& load_case,
                               const SimulateOptions& options, const PassageTables& tables) {
  const MassProperties grip = GripMassProperties(installation);
  const MassProperties body2 = CarrierBody2MassProperties(installation, load_case);
  CarrierModel model;
  model.mass.grip_mass_kg = grip.mass_kg;
  model.mass.I_G1_1 = grip.I_G;
  model.mass.body2_mass_kg = body2.mass_kg;
  model.mass.I_G2_2 = body2.I_G;
  model.geometry = CarrierGeometryFrom(installation, body2.p_OG);
  model.geometry.p_AG1_1 = grip.p_OG;

  CarrierForceModel& f = model.forces;
  f.grip_mass_kg = grip.mass_kg;
  f.body2_mass_kg = body2.mass_kg;
  const LinerParameters& liner = installation.liner;
  f.restraints.torsion_stiffness_Nm_per_rad = liner.torsion_stiffness_Nm_per_rad;
  f.restraints.torsion_damping_Nms_per_rad = liner.torsion_damping_Nms_per_rad;
  f.restraints.rope_torsion_stiffness_Nm_per_rad = liner.rope_torsion_stiffness_Nm_per_rad;
  f.restraints.rope_torsion_damping_Nms_per_rad = liner.rope_torsion_damping_Nms_per_rad;
  f.restraints.swing_damping_Nms_per_rad = liner.swing_damping_Nms_per_rad;
  if (tables.liner) f.liner.emplace(*tables.liner, "phi_rad", "M_Nm", tables.liner_name);
  f.hold_down_insert = HoldDownInsertFrom(installation);
  if (options.hold_down_ring_on && tables.hold_down) {
    f.hold_down = HoldDownInsertCurve(*tables.hold_down, tables.hold_down_name, installation.hold_down_ring.lever_m);
  }
  f.guide_ring_cushion =
      GuideRingCushionFrom(installation, TubeOuterRadius_m(installation.guide_ring.steel.ring_section));
  if (options.guide_ring_on && tables.guide_ring) f.guide_ring.emplace(*tables.guide_ring, tables.guide_ring_name);
  return model;
}

namespace {

// The instant and kind of the initial state.
double InitialStateInstant_s(const Installation& installation, const BullWheelPath& path) {
  if (installation.simulation.initial_state == SimulationControls::InitialState::kStart) return 0.0;
  const double t = path.t_arrival_s();
  if (t < 0.0) {
    std::ostringstream message;
    message << installation.source.string() << ": bull_wheel.straight_before = "
            << installation.bull_wheel.straight_before_m
            << " m: expected at least half the entry transition (bull_wheel.entry.transition_length / 2 = "
            << 0.5 * installation.bull_wheel.entry_transition_length_m
            << " m) for [simulation] initial_state = \"entry\", which holds phi0 where the transition begins";
    throw InputError(message.str());
  }
  return t;
}

void KeepLarger(PeakValue* envelope, const PeakValue& peak, int k) {
  if (std::abs(peak.value) > std::abs(envelope->value)) {
    const std::string name = envelope->name;
    *envelope = peak;
    envelope->name = name;
    envelope->entry_swing_phase = k;
  }
}

// The furthest and the longest excursion per table over several passages.
void MergeExcursions(std::vector<TableExcursion>* into, const std::vector<TableExcursion>& more) {
  for (const TableExcursion& e : more) {
    TableExcursion* same = nullptr;
    for (TableExcursion& i : *into)
      if (i.table == e.table) same = &i;
    if (same == nullptr) {
      into->push_back(e);
      continue;
    }
    const double duration = std::max(same->duration_s, e.duration_s);
    const double first = std::min(same->t_first_s, e.t_first_s);
    if (e.beyond_by > same->beyond_by) *same = e;
    same->duration_s = duration;
    same->t_first_s = first;
  }
}

// Adds passage k's peaks to the envelope (k = 0 initialises it).
void AddToEnvelope(EntrySwingEnvelope* envelope, const PassageSummary& summary, int k) {
  MergeExcursions(&envelope->table_excursions, summary.table_excursions);
  if (k == 0) {
    envelope->peaks = summary.peaks;
    envelope->phi_min = summary.phi_min;
    envelope->phi_max = summary.phi_max;
    envelope->hold_down_moment_peak = summary.hold_down_moment_peak;
    envelope->guide_ring_force_peak = summary.guide_ring_force_peak;
    return;
  }
  for (std::size_t i = 0; i < summary.peaks.size(); ++i) KeepLarger(&envelope->peaks[i], summary.peaks[i], k);
  KeepLarger(&envelope->hold_down_moment_peak, summary.hold_down_moment_peak, k);
  KeepLarger(&envelope->guide_ring_force_peak, summary.guide_ring_force_peak, k);
  if (summary.phi_min.value < envelope->phi_min.value) {
    envelope->phi_min = summary.phi_min;
    envelope->phi_min.entry_swing_phase = k;
  }
  if (summary.phi_max.value > envelope->phi_max.value) {
    envelope->phi_max = summary.phi_max;
    envelope->phi_max.entry_swing_phase = k;
  }
}

}  // namespace

PassageSimulation SimulatePassage(const Installation& installation, const SimulateOptions& options,
                                  const PassageTables& tables) {
  const auto start = std::chrono::steady_clock::now();
  CheckSpeed(options.speed_m_per_s);
  const LoadCase& load_case = installation.FindLoadCase(options.load_case_id);
  const CarrierModel model = BuildCarrierModel(installation, load_case, options, tables);
  const BullWheelPath path(PathParametersFrom(installation, options.speed_m_per_s, options.lift_m));
  const double phi0 = options.phi0_rad.value_or(load_case.phi0_rad);
  const double beta0 = options.beta0_rad.value_or(0.0);
  const double chi0 = options.chi0_rad.value_or(StaticChi_rad(model.geometry, phi0, beta0));
  IntegratorSettings settings = SettingsFor(installation, options);
  settings.sudden_switch = installation.bull_wheel.entry_switch == BullWheelParameters::Switch::kPaper
                               ? SuddenSwitch::kPaper
                               : SuddenSwitch::kMomentum;
  const double t_initial = InitialStateInstant_s(installation, path);
  const int phases = options.entry_swing_phases.value_or(installation.simulation.entry_swing_phases);
  if (phases < 0 || phases > SimulationControls::kMaxEntrySwingPhases) {
    throw InputError("entry swing phases = " + std::to_string(phases) + ": expected 0 (off) .. " +
                     std::to_string(SimulationControls::kMaxEntrySwingPhases));
  }
  const Eigen::Vector3d q0(phi0, beta0, chi0);
  CheckTimeseriesRows(path.duration_s(), settings.output_interval_s, load_case.id, options.speed_m_per_s);

  PassageSimulation simulation;
  simulation.result = IntegratePassage(model, path, PassageStart{t_initial, q0, Eigen::Vector3d::Zero()}, settings);
  simulation.summary = Summarize(simulation.result);
  PassageSummary& summary = simulation.summary;
  summary.table_excursions = TableExcursions(model, simulation.result, settings.output_interval_s);
  summary.load_case_id = load_case.id;
  summary.speed_m_per_s = options.speed_m_per_s;
  summary.q0 = q0;
  summary.t_initial_s = t_initial;
  summary.initial_state =
      installation.simulation.initial_state == SimulationControls::InitialState::kStart ? "start" : "entry";
  summary.transition_length_m = path.parameters().transition_length_m;
  summary.entry_switch = summary.transition_length_m > 0.0                 ? "transition"
                         : settings.sudden_switch == SuddenSwitch::kPaper ? "paper"
                                                                           : "momentum";
  summary.rate_jumps = simulation.result.rate_jumps;
  summary.t_entry_s = path.t_entry_s();
  summary.t_exit_s = path.t_exit_s();
  summary.duration_s = path.duration_s();
  summary.relative_tolerance = settings.relative_tolerance;
  summary.absolute_tolerance = settings.absolute_tolerance;
  if (phases > 0) {
    // Phase 0 is the passage above; phases 1 .. N-1 start from the free swing.
    // A chair entering at (numerically) its rest angle does not swing: every
    // phase is then the entry state itself.
    const double phi_rest = StaticPoseOnStraightRope(installation, load_case).phi_rad;
    constexpr double kNoSwing_rad = 1e-6;
    FreeSwing swing;
    if (std::abs(phi0 - phi_rest) > kNoSwing_rad) {
      swing = FreeSwingOnTheStraight(model, path, q0, phases, settings);
    } else {
      swing.q.assign(static_cast<std::size_t>(phases), q0);
      swing.q_dot.assign(static_cast<std::size_t>(phases), Eigen::Vector3d::Zero());
    }
    EntrySwingEnvelope envelope;
    envelope.phases = phases;
    envelope.phi_rest_rad = phi_rest;
    envelope.amplitude_rad = std::abs(phi0 - phi_rest);
    envelope.period_s = swing.period_s;
    envelope.q_entry = swing.q;
    envelope.q_dot_entry = swing.q_dot;
    AddToEnvelope(&envelope, summary, 0);
    // The further phases' peaks on a grid of at least kEnvelopeSampleInterval_s
    // (docs/dynamics.md "Entry-swing envelope": within 1e-3 of the 1 ms peaks,
    // far inside the envelope's own resolution of 360/N degrees of phase).
    IntegratorSettings envelope_settings = settings;
    envelope_settings.output_interval_s = std::max(settings.output_interval_s, kEnvelopeSampleInterval_s);
    for (int k = 1; k < phases; ++k) {
      // From the arrival on: the approach of phase k is the same free swing
      // whose loads phase 0's phase 1 already holds (no ring, no liner).
      const PassageResult result =
          IntegratePassage(model, path, PassageStart{t_initial, swing.q[k], swing.q_dot[k], /*integrate_before=*/false},
                           envelope_settings);
      PassageSummary phase_summary = Summarize(result);
      phase_summary.table_excursions = TableExcursions(model, result, envelope_settings.output_interval_s);
      AddToEnvelope(&envelope, phase_summary, k);
      summary.statistics.accepted_steps += result.statistics.accepted_steps;
      summary.statistics.rhs_evaluations += result.statistics.rhs_evaluations;
      summary.statistics.sample_evaluations += result.statistics.sample_evaluations;
    }
    summary.envelope = std::move(envelope);
  }
  summary.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return simulation;
}

std::string SimulateStageInputHash(const Installation& installation, const SimulateOptions& options) {
  ContentHash hash;
  hash.Add("simchair simulate").Add(kVersion);
  const BullWheelParameters& w = installation.bull_wheel;
  for (double v : {w.rope_radius_m, w.wrap_angle_rad, w.straight_before_m, w.straight_after_m, w.entry_lift_m,
                   w.entry_ramp_length_m, w.entry_transition_length_m})
    hash.Add(v);
  hash.Add(w.entry_switch == BullWheelParameters::Switch::kPaper ? "switch paper" : "switch momentum");
  const LinerParameters& l = installation.liner;
  for (double v : {l.torsion_stiffness_Nm_per_rad, l.torsion_damping_Nms_per_rad, l.rope_torsion_stiffness_Nm_per_rad,
                   l.rope_torsion_damping_Nms_per_rad, l.swing_damping_Nms_per_rad})
    hash.Add(v);
  const GripParameters& g = installation.grip;
  hash.Add(g.mass_kg).Add(SectionAaHashText(g.section_aa));
  for (int i = 0; i < 3; ++i) hash.Add(g.p_AG1_1(i)).Add(g.p_AC_1(i)).Add(g.p_AS_1(i));
  for (int i = 0; i < 9; ++i) hash.Add(g.I_G1_1(i));
  const HangerChairParameters& h = installation.hanger_chair;
  hash.Add(h.mass_kg);
  for (int i = 0; i < 3; ++i) hash.Add(h.p_CG2_2(i));
  for (int i = 0; i < 9; ++i) hash.Add(h.I_G2_2(i));
  const SeatParameters& s = installation.seats;
  for (double v : s.lateral_m) hash.Add(v);
  hash.Add(s.height_m).Add(s.forward_m);
  for (int i = 0; i < 9; ++i) hash.Add(s.passenger_inertia_kgm2(i));
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  hash.Add(hd.lever_m).Add(hd.insert_radius_m).Add(hd.insert_height_m).Add(hd.insert_normal_rad);
  hash.Add(hd.lead_in_angle_rad).Add(hd.insert_thickness_m);
  const GuideRingParameters& gr = installation.guide_ring;
  hash.Add(gr.contact_height_m).Add(gr.steel.radius_m).Add(gr.steel.height_m).Add(gr.arm_radius_m);
  hash.Add(gr.cushion_thickness_m).Add(gr.steel.ring_section);
  const LoadCase& lc = installation.FindLoadCase(options.load_case_id);
  hash.Add(static_cast<double>(lc.id)).Add(lc.total_mass_kg).Add(lc.phi0_rad);
  for (const PayloadItem& p : lc.payload) {
    hash.Add(p.mass_kg).Add(p.seat ? static_cast<double>(*p.seat) : -1.0);
    for (int i = 0; i < 3; ++i) hash.Add(p.p_AP(i));
  }
  const SimulationControls& sim = installation.simulation;
  hash.Add(sim.relative_tolerance).Add(sim.absolute_tolerance).Add(sim.output_interval_s);
  hash.Add(sim.initial_state == SimulationControls::InitialState::kStart ? "initial state start" : "initial state entry");
  hash.Add(static_cast<double>(options.entry_swing_phases.value_or(sim.entry_swing_phases)));
  // Options.
  hash.Add(options.speed_m_per_s).Add(options.hold_down_ring_on ? "hold-down on" : "hold-down off");
  hash.Add(options.guide_ring_on ? "guide ring on" : "guide ring off");
  for (const std::optional<double>& v : {options.lift_m, options.phi0_rad, options.beta0_rad, options.chi0_rad,
                                         options.relative_tolerance, options.absolute_tolerance}) {
    if (v) hash.Add(*v); else hash.Add("default");
  }
  hash.Add(options.output_interval_s);
  hash.Add(options.full_timeseries ? "timeseries: every sample" : "timeseries: every 10 ms");
  hash.Add(options.accept_table_mismatch ? "tables accepted as they are" : "tables checked");
  // Table contents.
  hash.AddFile(options.liner_table);
  if (options.hold_down_ring_on) hash.AddFile(options.hold_down_table);
  if (options.guide_ring_on) hash.AddFile(options.guide_ring_table);
  return hash.Hex();
}

std::string SimulateStageKey(const std::string& input_hash, TimeseriesFormat format) {
  if (format == TimeseriesFormat::kCsv) return input_hash;
  return ContentHash().Add(input_hash).Add("timeseries file: " + TimeseriesFileName(format)).Hex();
}

SpringTable TimeseriesTable(const PassageResult& result, const TableMetadata& metadata, std::size_t stride) {
  const std::vector<Column>& columns = TimeseriesColumns();
  SpringTable table;
  for (const Column& c : columns) table.columns.push_back(c.name);
  table.values.resize(static_cast<Eigen::Index>(result.samples.size()), static_cast<Eigen::Index>(columns.size()));
  for (size_t i = 0; i < result.samples.size(); ++i)
    for (size_t j = 0; j < columns.size(); ++j)
      table.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = columns[j].get(result.samples[i]);
  table.metadata = metadata;
  return EveryNthRowAndEachColumnsPeak(table, stride);
}

SpringTable EveryNthRowAndEachColumnsPeak(const SpringTable& table, std::size_t stride) {
  stride = std::max<std::size_t>(stride, 1);
  if (stride == 1) return table;
  const Eigen::Index n = table.values.rows();
  // Every stride-th row, the last, and each column's largest magnitude (so
  // that the written series still holds every peak of the samples).
  std::vector<char> keep(static_cast<std::size_t>(n), 0);
  for (Eigen::Index i = 0; i < n; i += static_cast<Eigen::Index>(stride)) keep[static_cast<std::size_t>(i)] = 1;
  if (n > 0) {
    keep[static_cast<std::size_t>(n - 1)] = 1;
    for (Eigen::Index c = 0; c < table.values.cols(); ++c) {
      Eigen::Index best = 0;
      table.values.col(c).cwiseAbs().maxCoeff(&best);
      keep[static_cast<std::size_t>(best)] = 1;
    }
  }
  SpringTable kept;
  kept.columns = table.columns;
  kept.metadata = table.metadata;
  kept.values.resize(static_cast<Eigen::Index>(std::count(keep.begin(), keep.end(), 1)), table.values.cols());
  Eigen::Index row = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (keep[static_cast<std::size_t>(i)]) kept.values.row(row++) = table.values.row(i);
  return kept;
}

void ZeroRoundOffComponents(SpringTable* table) {
  for (std::size_t x = 0; x < table->columns.size(); ++x) {
    const std::string& name = table->columns[x];
    const std::size_t at = name.find("_x_");
    if (at == std::string::npos) continue;
    const auto sibling = [&](char axis) {
      std::string n = name;
      n[at + 1] = axis;
      const auto it = std::find(table->columns.begin(), table->columns.end(), n);
      return it == table->columns.end() ? Eigen::Index{-1} : static_cast<Eigen::Index>(it - table->columns.begin());
    };
    const Eigen::Index c[3] = {static_cast<Eigen::Index>(x), sibling('y'), sibling('z')};
    if (c[1] < 0 || c[2] < 0) continue;
    for (Eigen::Index r = 0; r < table->values.rows(); ++r) {
      const Eigen::Vector3d v(table->values(r, c[0]), table->values(r, c[1]), table->values(r, c[2]));
      for (int k = 0; k < 3; ++k)
        if (std::abs(v(k)) < 1e-9 * v.norm()) table->values(r, c[k]) = 0.0;
    }
  }
}

std::string SummaryJson(const PassageSummary& summary) {
  using nlohmann::json;
  auto peak_json = [](const PeakValue& p) {
    return json{{"value", p.value}, {"t_s", p.t_s}, {"phase", static_cast<int>(p.phase)},
                {"phase_name", PhaseName(p.phase)}};
  };
  auto vector_json = [](const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); };
  auto excursions_json = [](const std::vector<TableExcursion>& excursions) {
    json list = json::array();
    for (const TableExcursion& e : excursions) {
      json item = {{"table", e.table},
                   {"argument", e.argument},
                   {"computed_range", json::array({e.x_min, e.x_max})},
                   {"reached", e.reached},
                   {"beyond_by", e.beyond_by},
                   {"first_t_s", e.t_first_s},
                   {"duration_s", e.duration_s}};
      if (e.table == "hold_down_ring") {
        item["insert_depth_reached_m"] = e.depth_reached_m;
        item["insert_depth_computed_m"] = e.depth_computed_m;
      }
      list.push_back(item);
    }
    return list;
  };
  json j;
  j["producer"] = "simchair simulate";
  j["version"] = kVersion;
  j["input_hash"] = summary.input_hash;
  j["load_case"] = summary.load_case_id;
  j["speed_m_per_s"] = summary.speed_m_per_s;
  j["initial_state"] = {{"kind", summary.initial_state},
                        {"t_s", summary.t_initial_s},
                        {"phi_rad", summary.q0(0)},
                        {"beta_rad", summary.q0(1)},
                        {"chi_rad", summary.q0(2)},
                        {"rates", "zero (relative to K0)"}};
  j["entry_exit"] = {{"switch", summary.entry_switch}, {"transition_length_m", summary.transition_length_m}};
  json jumps = json::array();
  for (const RateJump& r : summary.rate_jumps) {
    jumps.push_back({{"t_s", r.t_s}, {"q_dot_before_rad_s", vector_json(r.q_dot_before)},
                     {"q_dot_after_rad_s", vector_json(r.q_dot_after)}});
  }
  j["entry_exit"]["rate_jumps"] = jumps;
  j["t_entry_s"] = summary.t_entry_s;
  j["t_exit_s"] = summary.t_exit_s;
  j["duration_s"] = summary.duration_s;
  json peaks = json::object();
  for (const PeakValue& p : summary.peaks) peaks[p.name] = peak_json(p);
  j["peaks"] = peaks;
  j["phi_min_rad"] = peak_json(summary.phi_min);
  j["phi_max_rad"] = peak_json(summary.phi_max);
  json contacts = json::array();
  for (const ContactInterval& c : summary.contacts) {
    contacts.push_back({{"ring", c.ring == Ring::kHoldDown ? "hold_down" : "guide_ring"},
                        {"t_on_s", c.t_on_s},
                        {"t_off_s", c.t_off_s}});
  }
  j["ring_contacts"] = contacts;
  // Where the tables' linear extension, not a computed curve, gave the force.
  j["tables_beyond_range"] = excursions_json(summary.table_excursions);
  j["peak_hold_down_moment_Nm"] = peak_json(summary.hold_down_moment_peak);
  j["peak_guide_ring_force_N"] = peak_json(summary.guide_ring_force_peak);
  j["checks"] = {{"max_abs_MC_x_over_max_abs_MC", summary.mc_pin_axis_ratio},
                 {"max_abs_MA_free_axes_over_max_abs_MA", summary.ma_free_axes_ratio}};
  if (summary.envelope) {
    const EntrySwingEnvelope& e = *summary.envelope;
    auto envelope_peak_json = [&](const PeakValue& p) {
      json value = peak_json(p);
      value["entry_swing_phase"] = p.entry_swing_phase;
      value["entry_swing_phase_deg"] = 360.0 * p.entry_swing_phase / e.phases;
      return value;
    };
    json env;
    env["phases"] = e.phases;
    env["period_s"] = e.period_s;
    env["phi_rest_rad"] = e.phi_rest_rad;
    env["amplitude_rad"] = e.amplitude_rad;
    json states = json::array();
    for (std::size_t k = 0; k < e.q_entry.size(); ++k) {
      states.push_back({{"phase_deg", 360.0 * static_cast<double>(k) / e.phases}, {"q_rad", vector_json(e.q_entry[k])},
                        {"q_dot_rad_s", vector_json(e.q_dot_entry[k])}});
    }
    env["entry_states"] = states;
    json peaks_env = json::object();
    for (const PeakValue& p : e.peaks) peaks_env[p.name] = envelope_peak_json(p);
    env["peaks"] = peaks_env;
    env["phi_min_rad"] = envelope_peak_json(e.phi_min);
    env["phi_max_rad"] = envelope_peak_json(e.phi_max);
    env["peak_hold_down_moment_Nm"] = envelope_peak_json(e.hold_down_moment_peak);
    env["peak_guide_ring_force_N"] = envelope_peak_json(e.guide_ring_force_peak);
    env["tables_beyond_range"] = excursions_json(e.table_excursions);
    j["entry_swing_envelope"] = env;
  }
  const IntegratorStatistics& st = summary.statistics;
  j["integrator"] = {{"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
                     {"relative_tolerance", summary.relative_tolerance},
                     {"absolute_tolerance", summary.absolute_tolerance},
                     {"accepted_steps", st.accepted_steps},
                     {"rhs_evaluations", st.rhs_evaluations},
                     {"sample_evaluations", st.sample_evaluations},
                     {"events", st.events},
                     {"restarts", st.restarts},
                     {"compute_time_s", summary.compute_time_s}};
  return j.dump(2) + "\n";
}

namespace {

// Inline gnuplot data for an 800-pixel-wide plot: the envelope rows of the
// 1 ms series (core/plot_decimation.h), every peak kept.
std::string DataBlock(const PassageResult& result, const std::vector<std::function<double(const PassageSample&)>>& f) {
  constexpr std::size_t kPlotBuckets = 400;
  const Eigen::Index n = static_cast<Eigen::Index>(result.samples.size()), m = static_cast<Eigen::Index>(f.size());
  Eigen::MatrixXd values(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PassageSample& sample = result.samples[static_cast<std::size_t>(i)];
    for (Eigen::Index c = 0; c < m; ++c) values(i, c) = f[static_cast<std::size_t>(c)](sample);
  }
  std::ostringstream out;
  out.precision(8);
  out << "$d << EOD\n";
  for (const Eigen::Index i : EnvelopeRows(values, kPlotBuckets)) {
    out << result.samples[static_cast<std::size_t>(i)].t_s;
    for (Eigen::Index c = 0; c < m; ++c) out << ' ' << values(i, c);
    out << '\n';
  }
  out << "EOD\n";
  return out.str();
}

std::string PhaseMarks(const PassageSummary& summary) {
  std::ostringstream out;
  out << "set arrow from " << summary.t_entry_s << ", graph 0 to " << summary.t_entry_s
      << ", graph 1 nohead dt 2 lc rgb 'gray'\n";
  out << "set arrow from " << summary.t_exit_s << ", graph 0 to " << summary.t_exit_s
      << ", graph 1 nohead dt 2 lc rgb 'gray'\n";
  out << "set grid\nset key outside right\nset xlabel 't [s]  (dashed: entry, exit)'\n";
  return out.str();
}

void WritePlots(const PassageResult& result, const PassageSummary& summary, const std::filesystem::path& out_dir,
                GnuplotSession& plotter) {
  constexpr double kDeg = 180.0 / M_PI;
  std::ostringstream title;
  title << "LC" << summary.load_case_id << ", v = " << summary.speed_m_per_s << " m/s";
  plotter.Render(
      {{out_dir / "displacements.svg", DataBlock(result, {[](const PassageSample& s) { return s.q(0) * kDeg; },
                                                          [](const PassageSample& s) { return s.q(1) * kDeg; },
                                                          [](const PassageSample& s) { return s.q(2) * kDeg; }}) +
                                           PhaseMarks(summary) + "set title 'Displacements, " + title.str() +
                                           " (paper Fig. 20)'\nset ylabel 'angle [deg]'\n"
                                           "plot $d u 1:2 w l t 'phi (side swing)', $d u 1:3 w l t 'beta (torsion)', "
                                           "$d u 1:4 w l t 'chi (longitudinal)'\n"},
       {out_dir / "joint_moment_y.svg",
        DataBlock(result, {[](const PassageSample& s) { return s.joint.MC_1.y(); }}) + PhaseMarks(summary) +
            "set title 'Moment in joint C about y1, " + title.str() +
            " (paper Fig. 21)'\nset ylabel 'M_{Cy} [N m]'\nplot $d u 1:2 w l t 'M_Cy'\n"},
       {out_dir / "joint_moments.svg",
        DataBlock(result, {[](const PassageSample& s) { return s.joint.MC_1.x(); },
                           [](const PassageSample& s) { return s.joint.MC_1.y(); },
                           [](const PassageSample& s) { return s.joint.MC_1.z(); }}) +
            PhaseMarks(summary) + "set title 'Moments in joint C (body-1 axes), " + title.str() +
            " (paper Fig. 22)'\nset ylabel 'moment [N m]'\n"
            "plot $d u 1:2 w l t 'M_Cx (pin, = 0)', $d u 1:3 w l t 'M_Cy', $d u 1:4 w l t 'M_Cz'\n"}});
}

}  // namespace

PassageSummary RunSimulateStage(const Installation& installation, const SimulateOptions& options,
                                const std::filesystem::path& out_dir, const Log& log) {
  CheckSpeed(options.speed_m_per_s);
  installation.FindLoadCase(options.load_case_id);
  const PassageTables tables = ReadPassageTables(options);
  CheckTablesFitInstallation(installation, options, tables);
  SectionAaCriticalPoints(installation);  // a bad section is an InputError before the passage
  // A gnuplot of our own starts now, so that its start-up overlaps the passage.
  std::optional<GnuplotSession> own_plotter;
  if (options.write_plots && options.plotter == nullptr) own_plotter.emplace(log);
  const std::string input_hash = SimulateStageInputHash(installation, options);
  PassageSimulation simulation = SimulatePassage(installation, options, tables);
  simulation.summary.input_hash = input_hash;
  const PassageSummary& summary = simulation.summary;

  // Everything is computed: now write (each file atomically).
  TableMetadata metadata = NewTableMetadata("simchair simulate", input_hash);
  metadata.entries.push_back({"load_case", std::to_string(summary.load_case_id)});
  std::ostringstream speed;
  speed << summary.speed_m_per_s;
  metadata.entries.push_back({"speed_m_per_s", speed.str()});
  metadata.entries.push_back({"axes", "C, MC: body 1 on body 2 at C, body-1 axes; C2, MC2: body-2 axes; "
                                      "A, MA: rope on grip at A, body-1 axes; AA: section A-A, normal z1"});
  metadata.entries.push_back({"significant_digits", std::to_string(kTimeseriesSignificantDigits)});
  // Every sample on request; by default one per kWrittenTimeseriesInterval_s
  // (the peaks in summary.json are of every sample and event either way).
  const double sample_interval_s = SettingsFor(installation, options).output_interval_s;
  const std::size_t stride =
      options.full_timeseries
          ? 1
          : static_cast<std::size_t>(std::max(1.0, std::round(kWrittenTimeseriesInterval_s / sample_interval_s)));
  std::ostringstream rows_note;
  rows_note << (stride == 1 ? "every sample" : "every " + std::to_string(stride) + "th sample")
            << " (sampled every " << sample_interval_s << " s), each column's largest magnitude and the last instant"
            << (stride == 1 ? "" : "; --full-timeseries writes every sample");
  metadata.entries.push_back({"rows_written", rows_note.str()});
  // Every sample first: the section stresses are per sample, and the rows
  // kept must hold each stress column's peak as well.
  SpringTable timeseries = TimeseriesTable(simulation.result, metadata);
  std::optional<SectionStressHistory> stresses;  // with a described section: stresses and their cycles
  if (installation.grip.section_aa.described) {
    stresses = SectionStressesOver(installation, simulation.result);
    AppendSectionStressColumns(*stresses, &timeseries);
  }
  SpringTable written = EveryNthRowAndEachColumnsPeak(timeseries, stride);
  ZeroRoundOffComponents(&written);
  WriteTimeseriesFile(out_dir, written, options.timeseries_format, kTimeseriesSignificantDigits);
  if (stresses) WriteSpringTable(out_dir / kSectionCyclesFile, SectionCycleTable(*stresses, NewTableMetadata("simchair simulate", input_hash)));
  WriteFileAtomically(out_dir / "summary.json", SummaryJson(summary));
  if (options.write_plots)
    WritePlots(simulation.result, summary, out_dir, options.plotter ? *options.plotter : *own_plotter);
  std::ostringstream message;
  message << "simulate LC" << summary.load_case_id << " at " << summary.speed_m_per_s << " m/s: "
          << summary.statistics.accepted_steps << " steps, " << summary.statistics.rhs_evaluations
          << " RHS evaluations, " << summary.statistics.events << " contact events; peak |M_C| = "
          << summary.Peak("MC_abs_Nm").value << " N m at t = " << summary.Peak("MC_abs_Nm").t_s
          << " s; max|M_Cx|/max|M_C| = " << summary.mc_pin_axis_ratio;
  log.Info(message.str());
  const std::vector<TableExcursion>& excursions =
      summary.envelope ? summary.envelope->table_excursions : summary.table_excursions;
  for (const TableExcursion& e : excursions) {
    std::ostringstream warning;
    warning.precision(4);
    warning << "LC" << summary.load_case_id << " at " << summary.speed_m_per_s << " m/s: the " << e.table
            << " table's linear extension, not a computed curve, acted for " << e.duration_s << " s from t = "
            << e.t_first_s << " s: " << e.argument << " reached " << e.reached << ", the table covers [" << e.x_min
            << ", " << e.x_max << "]";
    if (e.table == "hold_down_ring") {
      warning << " (insert depth " << 1e3 * e.depth_reached_m << " mm, computed to " << 1e3 * e.depth_computed_m
              << " mm)";
    }
    log.Warning(warning.str());
  }
  return summary;
}

}  // namespace simchair
