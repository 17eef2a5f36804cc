// One passage of one load case at one rope speed (paper "Results of the
// Simulation Runs", Figs. 20-22): the carrier model of Eqs. 3-7 assembled
// from the installation and the spring tables, integrated before, on and
// after the bull wheel, and its summary (peaks, phases, table coverage; the
// entry-swing envelope when asked for).
//
// Pure: tables already read in, a result out; no file, no plot, no global
// state, thread-safe (the pipeline runs load cases x speeds on threads, the
// benchmark times it). Reading the tables and writing the outputs is the
// simulate stage's (stages/simulate_stage.h).
#pragma once

#include <optional>
#include <string>

#include "core/installation.h"
#include "dynamics/passage_parameters.h"
#include "core/spring_table.h"
#include "dynamics/passage_integrator.h"
#include "dynamics/passage_summary.h"

namespace simchair {

// What a passage is run with besides the installation: the load case, the
// speed, the rings on or off and the overrides of the initial state and the
// integrator (each defaulting to the installation's).
struct PassageOptions {
  int load_case_id = 0;
  double speed_m_per_s = 0.0;
  bool hold_down_ring_on = true, guide_ring_on = true;
  std::optional<double> lift_m, phi0_rad, beta0_rad, chi0_rad;
  std::optional<int> entry_swing_phases;                // default: [simulation] entry_swing_phases
  double output_interval_s = 0.0;                       // 0: [simulation] output_interval, else 1 ms
  std::optional<double> relative_tolerance, absolute_tolerance;  // default: [simulation], else the study's
  // A carrier that enters the wheel inside a ring without a lead-in is an
  // InputError (issue 27). false only for studies of the paper's model, which
  // lets such a ring push with the step force of the overlap (its "artificial"
  // entry peak, paper "Results", LC5).
  bool refuse_contact_inside_ring_at_entry = true;
  // Another thread's request to stop (IntegratorSettings::cancel): not an
  // input of the passage, so in no field list and no hash.
  const std::atomic<bool>* cancel = nullptr;
};

// The spring tables of one passage, already read (the rings' only when
// switched on), with the names errors give them.
struct PassageTables {
  std::optional<SpringTable> liner;       // phi_rad, M_Nm
  std::optional<SpringTable> hold_down;   // phi_rad, M_Nm
  std::optional<SpringTable> guide_ring;  // depth_m, F_h_N, F_v_N
  std::string liner_name = "liner_moment.csv", hold_down_name = "hold_down_ring.csv",
              guide_ring_name = "guide_ring_effective.csv";
};

struct PassageSimulation {
  PassageResult result;
  PassageSummary summary;
};

// The integrator's tolerances and sample interval: the options' overrides,
// else [simulation]'s, else the defaults (passage_integrator.h; 1 ms).
IntegratorSettings PassageIntegratorSettings(const PassageParameters& parameters, const PassageOptions& options);

// Carrier model of the load case run with the given tables (tests build tables by hand).
CarrierModel BuildCarrierModel(const PassageParameters& parameters, const PassageOptions& options,
                               const PassageTables& tables);

// The checks of a passage that need no table, made by SimulatePassage before
// it integrates and by `simchair check` and `simchair run` before any stage:
// InputError for a speed outside the modelled range, an unknown load case, an
// initial state the path cannot hold, entry-swing phases out of range or a
// time series past kMaximumTimeseriesRows.
void CheckPassageInputs(const PassageParameters& parameters, const PassageOptions& options);

// InputError as CheckPassageInputs, or for a table the model cannot use.
PassageSimulation SimulatePassage(const PassageParameters& parameters, const PassageOptions& options,
                                  const PassageTables& tables);

// The same on the installation: its parameters of options.load_case_id cut
// (PassageParameters::From, an InputError naming the load cases there are).
IntegratorSettings PassageIntegratorSettings(const Installation& installation, const PassageOptions& options);
CarrierModel BuildCarrierModel(const Installation& installation, const LoadCase& load_case,
                               const PassageOptions& options, const PassageTables& tables);
void CheckPassageInputs(const Installation& installation, const PassageOptions& options);
PassageSimulation SimulatePassage(const Installation& installation, const PassageOptions& options,
                                  const PassageTables& tables);

}  // namespace simchair
