#include "dynamics/passage_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/mass_properties.h"
#include "dynamics/ring_contact_damping.h"
#include "dynamics/timeseries_table.h"
#include "meshes/beam_section.h"

namespace simchair {
namespace {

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

// An input error of one passage (a carrier that enters inside a ring) named
// by its load case, speed and, in an envelope, entry-swing phase.
template <typename Run>
PassageResult NamedPassage(const std::string& name, const Run& run) {
  try {
    return run();
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

std::string PassageName(int load_case_id, double speed_m_per_s) {
  std::ostringstream name;
  name << "LC" << load_case_id << " at " << speed_m_per_s << " m/s";
  return name.str();
}

}  // namespace

IntegratorSettings PassageIntegratorSettings(const PassageParameters& parameters, const PassageOptions& options) {
  IntegratorSettings settings;
  const SimulationControls& sim = parameters.simulation;
  settings.relative_tolerance = options.relative_tolerance.value_or(
      sim.relative_tolerance > 0.0 ? sim.relative_tolerance : kDefaultRelativeTolerance);
  settings.absolute_tolerance = options.absolute_tolerance.value_or(
      sim.absolute_tolerance > 0.0 ? sim.absolute_tolerance : kDefaultAbsoluteTolerance);
  settings.output_interval_s = options.output_interval_s > 0.0   ? options.output_interval_s
                               : sim.output_interval_s > 0.0 ? sim.output_interval_s
                                                             : 1e-3;
  settings.cancel = options.cancel;
  return settings;
}

CarrierModel BuildCarrierModel(const PassageParameters& p, const PassageOptions& options,
                               const PassageTables& tables) {
  const MassProperties grip = GripMassProperties(p.grip);
  const MassProperties body2 = CarrierBody2MassProperties(p.grip, p.hanger_chair, p.seats, p.load_case.payload);
  CarrierModel model;
  model.mass.grip_mass_kg = grip.mass_kg;
  model.mass.I_G1_1 = grip.I_G;
  model.mass.body2_mass_kg = body2.mass_kg;
  model.mass.I_G2_2 = body2.I_G;
  model.geometry = CarrierGeometryFrom(p.grip, p.hold_down_ring.lever_m, p.guide_ring.contact_height_m, body2.p_OG);
  model.geometry.p_AG1_1 = grip.p_OG;

  CarrierForceModel& f = model.forces;
  f.grip_mass_kg = grip.mass_kg;
  f.body2_mass_kg = body2.mass_kg;
  const PassageParameters::Liner& liner = p.liner;
  f.restraints.torsion_stiffness_Nm_per_rad = liner.torsion_stiffness_Nm_per_rad;
  f.restraints.torsion_damping_Nms_per_rad = liner.torsion_damping_Nms_per_rad;
  f.restraints.rope_torsion_stiffness_Nm_per_rad = liner.rope_torsion_stiffness_Nm_per_rad;
  f.restraints.rope_torsion_damping_Nms_per_rad = liner.rope_torsion_damping_Nms_per_rad;
  f.restraints.swing_damping_Nms_per_rad = liner.swing_damping_Nms_per_rad;
  if (tables.liner) f.liner.emplace(*tables.liner, "phi_rad", "M_Nm", tables.liner_name);
  f.hold_down_insert = HoldDownInsertFrom(p.hold_down_ring, p.bull_wheel);
  f.hold_down_insert.speed_m_per_s = options.speed_m_per_s;
  f.hold_down_damping_s_per_m = HuntCrossleyDamping_s_per_m(p.hold_down_ring.rubber.loss_factor);
  f.guide_ring_damping_s_per_m = HuntCrossleyDamping_s_per_m(p.guide_ring.rubber.loss_factor);
  if (options.hold_down_ring_on && tables.hold_down) {
    f.hold_down = HoldDownInsertCurve(*tables.hold_down, tables.hold_down_name, p.hold_down_ring.lever_m);
    f.hold_down_steel_from_depth_m = HoldDownSteelFromDepth_m(*tables.hold_down, tables.hold_down_name);
  }
  f.guide_ring_cushion =
      GuideRingCushionFrom(p.guide_ring, CircularTubeDimensionsOf(p.guide_ring.steel_ring_section,
                                                                  "guide_ring.steel.ring_section (the rubber cushion model)")
                                             .outer_radius_m,
                           p.bull_wheel, options.speed_m_per_s);
  if (options.guide_ring_on && tables.guide_ring) f.guide_ring.emplace(*tables.guide_ring, tables.guide_ring_name);
  return model;
}

namespace {

// The instant and kind of the initial state.
double InitialStateInstant_s(const PassageParameters& parameters, const BullWheelPath& path) {
  if (parameters.simulation.initial_state == SimulationControls::InitialState::kStart) return 0.0;
  const double t = path.t_arrival_s();
  if (t < 0.0) {
    std::ostringstream message;
    message << parameters.source.string() << ": bull_wheel.straight_before = "
            << parameters.bull_wheel.straight_before_m
            << " m: expected at least half the entry transition (bull_wheel.entry.transition_length / 2 = "
            << 0.5 * parameters.bull_wheel.entry_transition_length_m
            << " m) for [simulation] initial_state = \"entry\", which holds phi0 where the transition begins";
    throw InputError(message.str());
  }
  return t;
}


// The entry-swing envelope (docs/dynamics.md "Entry-swing envelope"): the
// passage's peaks over `phases` phases of the free swing on the straight
// before entry. Phase 0 is the passage already summarised in *summary (its
// integrator statistics get the further phases' too).
EntrySwingEnvelope EntrySwingEnvelopeOf(const PassageParameters& parameters, const CarrierModel& model, const BullWheelPath& path,
                                        const Eigen::Vector3d& q0, double t_initial, int phases,
                                        const IntegratorSettings& settings, PassageSummary* summary) {
  const double phi0 = q0(0);
  // Phase 0 is the passage in *summary; phases 1 .. N-1 start from the free swing.
  // A chair entering at (numerically) its rest angle does not swing: every
  // phase is then the entry state itself.
  const double phi_rest =
      StaticPoseOnStraightRope(parameters.grip, parameters.hanger_chair, parameters.seats, parameters.load_case.payload)
          .phi_rad;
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
  AddToEnvelope(&envelope, *summary, 0);
  // The further phases' peaks on a grid of at least kEnvelopeSampleInterval_s
  // (docs/dynamics.md "Entry-swing envelope": within 1e-3 of the 1 ms peaks,
  // far inside the envelope's own resolution of 360/N degrees of phase).
  IntegratorSettings envelope_settings = settings;
  envelope_settings.output_interval_s = std::max(settings.output_interval_s, kEnvelopeSampleInterval_s);
  for (int k = 1; k < phases; ++k) {
    // From the arrival on: the approach of phase k is the same free swing
    // whose loads phase 0's phase 1 already holds (no ring, no liner).
    std::ostringstream name;
    name << PassageName(parameters.load_case.id, summary->speed_m_per_s) << ", entry-swing phase " << k << " of " << phases
         << " (" << 360.0 * k / phases << " deg, phi = " << swing.q[k](0) * 180.0 / M_PI << " deg at the arrival)";
    const PassageResult result = NamedPassage(name.str(), [&] {
      return IntegratePassage(model, path,
                              PassageStart{t_initial, swing.q[k], swing.q_dot[k], /*integrate_before=*/false},
                              envelope_settings);
    });
    PassageSummary phase_summary = Summarize(result);
    phase_summary.table_excursions = TableExcursions(model, result, envelope_settings.output_interval_s);
    MarkTablesLeft(&phase_summary);
    AddToEnvelope(&envelope, phase_summary, k);
    summary->statistics.accepted_steps += result.statistics.accepted_steps;
    summary->statistics.rhs_evaluations += result.statistics.rhs_evaluations;
    summary->statistics.sample_evaluations += result.statistics.sample_evaluations;
  }
  return envelope;
}

}  // namespace

void CheckPassageInputs(const PassageParameters& parameters, const PassageOptions& options) {
  // The modelled range (core/installation.h); the warning band is the caller's.
  CheckRopeSpeed(options.speed_m_per_s, "passage speed");
  const PassageParameters::Case& load_case = parameters.load_case;
  const BullWheelPath path(PathParametersFrom(parameters.bull_wheel, options.speed_m_per_s, options.lift_m));
  InitialStateInstant_s(parameters, path);
  const int phases = options.entry_swing_phases.value_or(parameters.simulation.entry_swing_phases);
  if (phases < 0 || phases > SimulationControls::kMaxEntrySwingPhases) {
    throw InputError("entry swing phases = " + std::to_string(phases) + ": expected 0 (off) .. " +
                     std::to_string(SimulationControls::kMaxEntrySwingPhases));
  }
  CheckTimeseriesRows(path.duration_s(), PassageIntegratorSettings(parameters, options).output_interval_s,
                      load_case.id, options.speed_m_per_s);
}

PassageSimulation SimulatePassage(const PassageParameters& parameters, const PassageOptions& options,
                                  const PassageTables& tables) {
  const auto start = std::chrono::steady_clock::now();
  CheckPassageInputs(parameters, options);
  const PassageParameters::Case& load_case = parameters.load_case;
  const CarrierModel model = BuildCarrierModel(parameters, options, tables);
  const BullWheelPath path(PathParametersFrom(parameters.bull_wheel, options.speed_m_per_s, options.lift_m));
  const double phi0 = options.phi0_rad.value_or(load_case.phi0_rad);
  const double beta0 = options.beta0_rad.value_or(0.0);
  const double chi0 = options.chi0_rad.value_or(StaticChi_rad(model.geometry, phi0, beta0));
  IntegratorSettings settings = PassageIntegratorSettings(parameters, options);
  settings.refuse_contact_inside_ring_at_entry = options.refuse_contact_inside_ring_at_entry;
  settings.sudden_switch = parameters.bull_wheel.entry_switch;
  const double t_initial = InitialStateInstant_s(parameters, path);
  const int phases = options.entry_swing_phases.value_or(parameters.simulation.entry_swing_phases);
  const Eigen::Vector3d q0(phi0, beta0, chi0);

  PassageSimulation simulation;
  simulation.result = NamedPassage(PassageName(load_case.id, options.speed_m_per_s), [&] {
    return IntegratePassage(model, path, PassageStart{t_initial, q0, Eigen::Vector3d::Zero()}, settings);
  });
  simulation.summary = Summarize(simulation.result);
  PassageSummary& summary = simulation.summary;
  summary.table_excursions = TableExcursions(model, simulation.result, settings.output_interval_s);
  MarkTablesLeft(&summary);
  summary.load_case_id = load_case.id;
  summary.speed_m_per_s = options.speed_m_per_s;
  summary.q0 = q0;
  summary.t_initial_s = t_initial;
  summary.initial_state =
      parameters.simulation.initial_state == SimulationControls::InitialState::kStart ? "start" : "entry";
  summary.transition_length_m = path.parameters().transition_length_m;
  summary.entry_switch = summary.transition_length_m > 0.0                                ? "transition"
                         : settings.sudden_switch == BullWheelParameters::Switch::kPaper ? "paper"
                                                                                          : "momentum";
  summary.rate_jumps = simulation.result.rate_jumps;
  summary.t_entry_s = path.t_entry_s();
  summary.t_exit_s = path.t_exit_s();
  summary.duration_s = path.duration_s();
  summary.relative_tolerance = settings.relative_tolerance;
  summary.absolute_tolerance = settings.absolute_tolerance;
  if (phases > 0) {
    summary.envelope =
        EntrySwingEnvelopeOf(parameters, model, path, q0, t_initial, phases, settings, &summary);
  }
  summary.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return simulation;
}

IntegratorSettings PassageIntegratorSettings(const Installation& installation, const PassageOptions& options) {
  return PassageIntegratorSettings(PassageParameters::From(installation, options.load_case_id), options);
}

CarrierModel BuildCarrierModel(const Installation& installation, const LoadCase& load_case,
                               const PassageOptions& options, const PassageTables& tables) {
  return BuildCarrierModel(PassageParameters::From(installation, load_case), options, tables);
}

void CheckPassageInputs(const Installation& installation, const PassageOptions& options) {
  CheckPassageInputs(PassageParameters::From(installation, options.load_case_id), options);
}

PassageSimulation SimulatePassage(const Installation& installation, const PassageOptions& options,
                                  const PassageTables& tables) {
  return SimulatePassage(PassageParameters::From(installation, options.load_case_id), options, tables);
}

}  // namespace simchair
