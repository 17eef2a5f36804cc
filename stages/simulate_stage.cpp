#include "stages/simulate_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/plot_decimation.h"
#include "stages/passage_table_checks.h"
#include "core/table_provenance.h"
#include "dynamics/section_stress_history.h"
#include "stages/stage_inputs.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"

namespace simchair {

namespace {

SpringTable ReadTable(const std::filesystem::path& file, const TableReadOptions& read, const char* option) {
  if (file.empty()) throw InputError(std::string("no table given for ") + option);
  if (!std::filesystem::exists(file)) {
    throw InputError(file.string() + ": not found (" + option +
                     "; write it with the stage that produces it, or name another file)");
  }
  return ReadSpringTable(file, read);
}

}  // namespace

PassageTables ReadPassageTables(const SimulateOptions& options) {
  PassageTables tables;
  tables.liner = ReadTable(options.liner_table, LinerMomentContract().ReadOptions(), "--liner-table");
  tables.liner_name = options.liner_table.string();
  CheckLinerTable(*tables.liner, tables.liner_name);
  if (options.hold_down_ring_on) {
    tables.hold_down = ReadTable(options.hold_down_table, HoldDownRingContract().ReadOptions(), "--hold-down-table");
    tables.hold_down_name = options.hold_down_table.string();
    CheckHoldDownTable(*tables.hold_down, tables.hold_down_name);
  }
  if (options.guide_ring_on) {
    // The effective table over (offset, depth) (combine's guide_ring_effective_offsets.csv, a grid) or
    // over depth alone (guide_ring_effective.csv: the same at every offset).
    TableReadOptions either = GuideRingEffectiveContract().ReadOptions();
    either.layout = TableLayout::kFree;
    tables.guide_ring = ReadTable(options.guide_ring_table, either, "--guide-ring-table");
    tables.guide_ring_name = options.guide_ring_table.string();
    CheckGuideRingTable(*tables.guide_ring, tables.guide_ring_name);
    CushionForceTable(*tables.guide_ring, tables.guide_ring_name);  // InputError unless a curve or a full grid
  }
  return tables;
}

SimulateUpstream SimulateUpstream::From(const Installation& installation) {
  return {LinerTableProvenance(installation), HoldDownTableProvenance(installation),
          GuideRingTableProvenance(installation), installation.source};
}

void CheckTablesFitInstallation(const Installation& installation, const SimulateOptions& options,
                                const PassageTables& tables) {
  CheckTablesFitInstallation(SimulateUpstream::From(installation), options, tables);
}

void CheckTablesFitInstallation(const SimulateUpstream& upstream, const SimulateOptions& options,
                                const PassageTables& tables) {
  if (options.accept_table_mismatch) return;
  auto check = [&](const std::optional<SpringTable>& table, const std::string& name, const TableProvenance& expected) {
    if (!table) return;
    const std::vector<std::string> mismatches = ProvenanceMismatches(table->metadata, expected);
    if (mismatches.empty()) return;
    std::string message = name + ": made for other installation values than " + upstream.source.string() + ":";
    for (const std::string& m : mismatches) message += "\n  " + m;
    message += "\nrerun `simchair fit-liner` / `simchair combine` (or `simchair run`) for this installation, or pass "
               "--accept-table-mismatch "
               "to use the table on purpose";
    throw InputError(message);
  };
  check(tables.liner, tables.liner_name, upstream.liner_made_for);
  check(tables.hold_down, tables.hold_down_name, upstream.hold_down_made_for);
  check(tables.guide_ring, tables.guide_ring_name, upstream.guide_ring_made_for);
}

const StageDescriptor& SimulateStage() {
  // The carrier (bodies, seats, the load case run), the path, the liner's
  // restraints, where the rings sit and how deep their rubber is (the curves
  // come in the tables), the section A-A and the integrator's controls.
  static const StageDescriptor stage = WithTasks(WithInputs<SimulateStageInputs>({
      "simulate",
      "carrier-3dof-1",
      {"bull_wheel", "liner.torsion_stiffness", "liner.torsion_damping", "liner.rope_torsion_stiffness",
       "liner.rope_torsion_damping", "liner.swing_damping", "grip", "hanger_chair", "seats", "hold_down_ring.lever",
       "hold_down_ring.insert_radius", "hold_down_ring.insert_height", "hold_down_ring.insert_normal_deg",
       "hold_down_ring.lead_in_angle_deg", "hold_down_ring.insert_thickness", "guide_ring.contact_height",
       "guide_ring.lead_in_angle_deg?", "hold_down_ring.rubber", "rubbers.{hold_down_ring.rubber}.loss_factor?",
       "guide_ring.rubber", "rubbers.{guide_ring.rubber}.loss_factor?",
       "guide_ring.arm_radius", "guide_ring.cushion.thickness", "guide_ring.steel.radius", "guide_ring.steel.height",
       "guide_ring.steel.ring_section", "load_cases[id].id", "load_cases[id].total_mass", "load_cases[id].phi0_deg",
       "load_cases[id].payload", "simulation"},
      {},
      {},
      {&SectionCyclesContract()}}), &SimulateStageTasks);
  return stage;
}

std::string SimulateStageInputHash(const SimulateStageInputs& inputs, const SimulateOptions& options) {
  if (inputs.load_case.id != options.load_case_id)
    throw std::logic_error("simulate: the inputs are of load case " + std::to_string(inputs.load_case.id) +
                           ", the options run " + std::to_string(options.load_case_id));
  StageInputs run;
  run.load_case_id = options.load_case_id;
  run.options = CanonicalText(options, "options");
  return InputHashOf(SimulateStage(), {}, CanonicalText(inputs), run);
}

std::string SimulateStageInputHash(const Installation& installation, const SimulateOptions& options) {
  return SimulateStageInputHash(SimulateStageInputs::From(installation, options.load_case_id), options);
}

std::string SimulateStageKey(const std::string& input_hash, TimeseriesFormat format) {
  if (format == TimeseriesFormat::kCsv) return input_hash;
  return ContentHash().Add(input_hash).Add("timeseries file: " + TimeseriesFileName(format)).Hex();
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
  std::vector<std::vector<double>> rows;
  for (const Eigen::Index i : EnvelopeRows(values, kPlotBuckets)) {
    rows.push_back({result.samples[static_cast<std::size_t>(i)].t_s});
    for (Eigen::Index c = 0; c < m; ++c) rows.back().push_back(values(i, c));
  }
  return GnuplotDataBlock("d", rows, 8);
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

namespace {
// What the passage's tables did not compute: each table it left (a warning:
// its linear extension acted) and each ring's steel it reached (issue 26: a
// modelled force, information).
void LogTableExcursions(const PassageSummary& summary, const Log& log) {
  const std::vector<TableExcursion>& excursions =
      summary.envelope ? summary.envelope->table_excursions : summary.table_excursions;
  for (const TableExcursion& e : excursions) {
    std::ostringstream warning;
    warning.precision(4);
    if (e.on_steel) {  // a modelled force, said once as information (issue 26)
      warning << "LC" << summary.load_case_id << " at " << summary.speed_m_per_s << " m/s: on the steel of the "
              << e.table << " for " << e.duration_s << " s from t = " << e.t_first_s << " s: depth "
              << 1e3 * e.reached << " mm, past the rubber's deepest computed " << 1e3 * e.x_max << " mm";
      log.Info(warning.str());
      continue;
    }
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
}

}  // namespace

std::string SimulateRunName(int load_case_id, double speed_m_per_s) {
  // Two decimals where they give the speed back exactly (every speed of the
  // reference: "lc6_v2.60"), else as many as it takes, so that two distinct
  // speeds never share a folder (2.601 and 2.604 were both "lc6_v2.60").
  char name[64];
  for (int decimals = 2; decimals <= 17; ++decimals) {
    char speed[40];
    std::snprintf(speed, sizeof(speed), "%.*f", decimals, speed_m_per_s);
    std::snprintf(name, sizeof(name), "lc%d_v%s", load_case_id, speed);
    if (std::strtod(speed, nullptr) == speed_m_per_s) break;
  }
  return name;
}

PassageSummary RunSimulateStage(const Installation& installation, const SimulateOptions& options,
                                const std::filesystem::path& out_dir, const Log& log) {
  return RunSimulateStage(SimulateStageInputs::From(installation, options.load_case_id),
                          SimulateUpstream::From(installation), options, out_dir, log);
}

PassageSummary RunSimulateStage(const SimulateStageInputs& inputs, const SimulateUpstream& upstream,
                                const SimulateOptions& options, const std::filesystem::path& out_dir, const Log& log) {
  CheckRopeSpeed(options.speed_m_per_s, "--speed");
  const PassageTables tables = ReadPassageTables(options);
  CheckTablesFitInstallation(upstream, options, tables);
  SectionAaCriticalPoints(inputs.grip.section_aa);  // a bad section is an InputError before the passage
  // A gnuplot of our own starts now, so that its start-up overlaps the passage.
  std::optional<GnuplotSession> own_plotter;
  if (options.write_plots && options.plotter == nullptr) own_plotter.emplace(log);
  const std::string input_hash = SimulateStageInputHash(inputs, options);
  PassageSimulation simulation = SimulatePassage(inputs, options, tables);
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
  const double sample_interval_s = PassageIntegratorSettings(inputs, options).output_interval_s;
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
  if (inputs.grip.section_aa.described) {
    stresses = SectionStressesOver(inputs.grip.section_aa, simulation.result);
    AppendSectionStressColumns(*stresses, &timeseries);
  }
  SpringTable written = EveryNthRowAndEachColumnsPeak(timeseries, stride);
  ZeroRoundOffComponents(&written);
  WriteTimeseriesFile(out_dir, written, options.timeseries_format, kTimeseriesSignificantDigits);
  if (stresses) {
    const SectionCycles c = SectionCyclesOf(*stresses);
    SpringTable cycles = SectionCyclesContract().TableOf({{"point_index", c.point_index},
                                                          {"range_MPa", c.range_MPa},
                                                          {"mean_MPa", c.mean_MPa},
                                                          {"count_cycles", c.count_cycles}});
    cycles.metadata = NewTableMetadata("simchair simulate", input_hash);
    cycles.metadata.entries.insert(cycles.metadata.entries.end(), c.metadata.begin(), c.metadata.end());
    SectionCyclesContract().CheckWritten(cycles);
    WriteSpringTable(out_dir / SectionCyclesContract().file, cycles);
  }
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
  LogTableExcursions(summary, log);
  return summary;
}

}  // namespace simchair
