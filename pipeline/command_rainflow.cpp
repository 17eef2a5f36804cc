// `simchair rainflow FILE --column NAME [--out F]`: rainflow cycles (ASTM
// E1049-85 5.4.4, residue as half cycles) of one column of any simchair table
// (timeseries.csv, .csv.gz or .mat, a sweep's or a user's table in the same
// format). Writes a table range_<NAME>, mean_<NAME>, count_cycles (the
// column's unit carried in its name), equal cycles merged, ranges descending;
// to stdout without --out.
#include <cstdlib>
#include <iostream>

#include "characteristics/rainflow_count.h"
#include "core/error.h"
#include "core/spring_table.h"
#include "pipeline/command.h"
#include "stages/timeseries_file.h"
#include "simchair/version.h"

namespace simchair {

Command RegisterRainflowCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "rainflow", "rainflow-count one column of a simchair table (ASTM E1049-85): rows range, mean, count");
  struct Args {
    std::string file, column, out;
  };
  auto args = std::make_shared<Args>();
  app->add_option("FILE", args->file,
                  "a simchair table (CSV, '# key: value' metadata, unit-carrying header), or a time series "
                  "as --timeseries-format csv.gz or mat writes it")
      ->required();
  app->add_option("--column", args->column, "the column to count, e.g. sigma_AA_xp_MPa (its unit is kept)")
      ->required();
  app->add_option("--out", args->out, "output table (written atomically); default: standard output");
  return {app, [args](const Log& log) {
            TableReadOptions read;
            read.layout = TableLayout::kFree;
            read.minimum_rows = 1;
            read.required_columns = {args->column};
            const SpringTable table = ReadTableFile(args->file, read);  // CSV, CSV.gz or MAT
            const Eigen::VectorXd column = table.Column(args->column);
            const std::vector<RainflowCycle> cycles = MergeEqualCycles(RainflowCount(
                std::span<const double>(column.data(), static_cast<std::size_t>(column.size())),
                args->file + ": column " + args->column));
            SpringTable out;
            out.metadata = NewTableMetadata("simchair rainflow", table.metadata.input_hash);
            out.metadata.entries.push_back({"source", args->file + ", column " + args->column});
            out.metadata.entries.push_back(
                {"counting", "ASTM E1049-85 5.4.4 rainflow, residue as half cycles; equal cycles merged"});
            out.columns = {"range_" + args->column, "mean_" + args->column, "count_cycles"};
            out.values.resize(static_cast<Eigen::Index>(cycles.size()), 3);
            double total = 0.0;
            for (std::size_t i = 0; i < cycles.size(); ++i) {
              out.values.row(static_cast<Eigen::Index>(i)) << cycles[i].range, cycles[i].mean, cycles[i].count;
              total += cycles[i].count;
            }
            // A table written at d significant digits (timeseries.csv: 9) gives
            // ranges and means good to about d digits: write them so, not as
            // the round-trip text of their last bits.
            int digits = kRoundTripDigits;
            if (const std::string* d = table.metadata.Find("significant_digits")) {
              digits = std::atoi(d->c_str());
              if (digits < 1 || digits > 17) digits = kRoundTripDigits;
              else out.metadata.entries.push_back({"significant_digits", *d});
            }
            if (args->out.empty()) {
              std::cout << FormatSpringTable(out, digits);
            } else {
              WriteSpringTable(args->out, out, digits);
              log.Info("rainflow: " + std::to_string(cycles.size()) + " distinct cycles (" + std::to_string(total) +
                       " counted) of " + args->column + " in " + args->out);
            }
            return 0;
          }};
}

}  // namespace simchair
