// `simchair simulate FILE --load-case N --speed V --out DIR`: one passage of a
// carrier around the bull wheel (paper Eqs. 3-7, Figs. 20-22). Without table
// options the spring tables are taken from the layout `simchair run` writes:
// DIR/../fit-liner/liner_moment.csv, DIR/../combine/hold_down_ring.csv and
// DIR/../combine/guide_ring_effective_offsets.csv, or from --tables DIR when given.
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/installation.h"
#include "stages/simulate_stage.h"
#include "stages/table_contract.h"
#include "pipeline/command.h"

namespace simchair {

namespace {

struct SimulateCommandOptions {
  std::string installation_file;
  int load_case = 0;
  double speed_m_per_s = 0.0;
  std::string out_dir;
  std::string tables_dir;
  std::string liner_table, hold_down_table, guide_ring_table;
  std::string hold_down_ring = "on", guide_ring = "on";
  std::optional<double> lift_m, phi0_deg, beta0_deg, chi0_deg;
  std::optional<double> dt_out_s;
  std::optional<int> entry_swing_phases;
  bool no_plot = false;
  bool full_timeseries = false;
  std::string timeseries_format = "csv";
  bool accept_table_mismatch = false;
};

std::filesystem::path TableFile(const std::string& given, const std::string& tables_dir,
                                const std::filesystem::path& out_dir, const TableContract& table) {
  if (!given.empty()) return given;
  if (!tables_dir.empty()) return std::filesystem::path(tables_dir) / table.file;
  return table.InRun(out_dir.parent_path());
}

std::string Number(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

std::optional<double> DegreesToRadians(const std::optional<double>& degrees) {
  if (!degrees) return std::nullopt;
  return *degrees * M_PI / 180.0;
}

}  // namespace

Command RegisterSimulateCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "simulate",
      "simulate one passage around the bull wheel (3 DOF, paper Eqs. 3-7): timeseries.csv, summary.json, plots.\n"
      "Tables default to DIR/../fit-liner/liner_moment.csv, DIR/../combine/hold_down_ring.csv,\n"
      "DIR/../combine/guide_ring_effective_offsets.csv (the layout of `simchair run`), or to --tables DIR.");
  auto o = std::make_shared<SimulateCommandOptions>();
  app->add_option("file", o->installation_file, kInstallationFileHelp)->required();
  app->add_option("--load-case", o->load_case, "load case id (the file's [[load_cases]] id)")->required();
  app->add_option("--speed", o->speed_m_per_s, "rope speed in m/s (> 0)")->required();
  app->add_option("--out", o->out_dir, "output directory")->required();
  app->add_option("--tables", o->tables_dir, "directory holding all three spring tables");
  app->add_option("--liner-table", o->liner_table, "liner moment table (phi_rad, M_Nm)");
  app->add_option("--hold-down-table", o->hold_down_table, "hold-down ring moment table (phi_rad, M_Nm)");
  app->add_option("--guide-ring-table", o->guide_ring_table,
                  "guide ring effective table (offset_m, depth_m, F_h_N, F_v_N, ...; or depth_m alone: the same at every offset)");
  app->add_option("--hold-down-ring", o->hold_down_ring, "hold-down ring on|off")->check(CLI::IsMember({"on", "off"}));
  app->add_option("--guide-ring", o->guide_ring, "guide ring on|off")->check(CLI::IsMember({"on", "off"}));
  app->add_option("--lift", o->lift_m, "intended outward movement of A on the wheel in m (default bull_wheel.entry.lift)");
  app->add_option("--phi0-deg", o->phi0_deg, "initial side swing in degrees (default: the load case's phi0)");
  app->add_option("--beta0-deg", o->beta0_deg, "initial torsion in degrees (default 0)");
  app->add_option("--chi0-deg", o->chi0_deg, "initial longitudinal swing in degrees (default: static equilibrium)");
  app->add_option("--dt-out", o->dt_out_s, "output interval in s (default [simulation] output_interval, else 0.001)");
  app->add_option("--entry-swing-phases", o->entry_swing_phases,
                  "worst case over the entry swing: N passages entering at N phases of the free swing about the "
                  "rest angle, 0 = off (default [simulation] entry_swing_phases)")
      ->check(CLI::Range(0, SimulationControls::kMaxEntrySwingPhases));
  app->add_flag("--accept-table-mismatch", o->accept_table_mismatch,
               "use liner or ring tables whose made_for metadata names other installation values (rope tension, "
               "pull test, insert, ring) on purpose");
  app->add_flag("--no-plot", o->no_plot, "do not draw the SVG plots (Figs. 20-22)");
  app->add_flag("--full-timeseries", o->full_timeseries,
                "write every sample to timeseries.csv (default: one row per 10 ms plus each column's peak)");
  app->add_option("--timeseries-format", o->timeseries_format,
                  "file format of the time series: csv (timeseries.csv, default), csv.gz (timeseries.csv.gz) or mat "
                  "(timeseries.mat, MAT v7.3: one variable per column, units struct)");
  return {app, [o](const Log& log) {
            const TimeseriesFormat timeseries_format = ParseTimeseriesFormat(o->timeseries_format);
            const Installation installation = LoadInstallation(o->installation_file);
            for (const std::string& warning : installation.warnings) log.Warning(warning);
            if (const std::string warning = CheckRopeSpeed(o->speed_m_per_s, "--speed"); !warning.empty())
              log.Warning(warning + "; the results are outside what the model was checked for");
            SimulateOptions options;
            options.load_case_id = o->load_case;
            options.speed_m_per_s = o->speed_m_per_s;
            const std::filesystem::path out_dir = std::filesystem::absolute(o->out_dir);
            options.liner_table = TableFile(o->liner_table, o->tables_dir, out_dir, LinerMomentContract());
            options.hold_down_table = TableFile(o->hold_down_table, o->tables_dir, out_dir, HoldDownRingContract());
            options.guide_ring_table =
                TableFile(o->guide_ring_table, o->tables_dir, out_dir, GuideRingEffectiveOffsetsContract());
            options.hold_down_ring_on = o->hold_down_ring == "on";
            options.guide_ring_on = o->guide_ring == "on";
            options.lift_m = o->lift_m;
            if (o->phi0_deg && !(std::abs(*o->phi0_deg) <= kMaximumPhi0_deg)) {
              throw InputError("--phi0-deg = " + Number(*o->phi0_deg) + " deg: expected an initial side swing in [-" +
                               Number(kMaximumPhi0_deg) + ", " + Number(kMaximumPhi0_deg) +
                               "] deg (the limit of the installation file's phi0_deg)");
            }
            options.phi0_rad = DegreesToRadians(o->phi0_deg);
            options.beta0_rad = DegreesToRadians(o->beta0_deg);
            options.chi0_rad = DegreesToRadians(o->chi0_deg);
            if (o->dt_out_s && !(*o->dt_out_s > 0.0 && std::isfinite(*o->dt_out_s))) {
              throw InputError("--dt-out = " + Number(*o->dt_out_s) +
                               " s: expected a positive output interval in s (default [simulation] output_interval, "
                               "else 0.001)");
            }
            options.output_interval_s = o->dt_out_s.value_or(0.0);
            options.entry_swing_phases = o->entry_swing_phases;
            options.accept_table_mismatch = o->accept_table_mismatch;
            options.write_plots = !o->no_plot;
            options.full_timeseries = o->full_timeseries;
            options.timeseries_format = timeseries_format;
            RunSimulateStage(installation, options, out_dir, log);
            return 0;
          }};
}

}  // namespace simchair
