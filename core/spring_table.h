// The one table format every stage exchanges (spring characteristics, ring
// stiffness, time series): CSV with leading "# key: value" metadata lines, a
// header row whose names carry their unit ("phi_rad,M_Nm"), then numbers.
//
//   # simchair table
//   # producer: simchair ring
//   # version: 0.1.0
//   # input_hash: 9c1e0a3b5d7f2e41
//   # note: steel of the hold-down ring taken as rigid
//   theta_deg,k_rr_N_per_m,k_rz_N_per_m
//   0,1.25e+07,-3.1e+05
//
// The writer adds "# rows: N" (the data rows); a reader that finds the line
// refuses a table with another number of rows, so that a file cut short at a
// line boundary is not read as a shorter table (tables from elsewhere need not
// carry it). The reader validates everything and names file, line and column
// on failure.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace simchair {

struct TableMetadata {
  std::string producer;                     // command that wrote it
  std::string version;                      // program version
  std::string input_hash;                   // ContentHash of everything it was computed from
  std::vector<std::pair<std::string, std::string>> entries;  // further "# key: value" lines

  const std::string* Find(const std::string& key) const;     // nullptr when absent
};

struct SpringTable {
  std::vector<std::string> columns;         // names with units
  Eigen::MatrixXd values;                   // rows x columns
  TableMetadata metadata;

  bool HasColumn(const std::string& name) const;
  Eigen::Index ColumnIndex(const std::string& name) const;   // throws InputError
  Eigen::VectorXd Column(const std::string& name) const;
};

// How the rows must be ordered for the reader to accept them.
enum class TableLayout {
  kCurve,  // first column strictly increasing
  kGrid,   // first two columns a full tensor grid: first non-decreasing, second
           // strictly increasing within each block and the same in every block
  kFree,   // any order (time series, sweeps)
};

struct TableReadOptions {
  std::vector<std::string> required_columns;
  TableLayout layout = TableLayout::kCurve;
  Eigen::Index minimum_rows = 2;
};

SpringTable ReadSpringTable(const std::filesystem::path& file, const TableReadOptions& options);
SpringTable ParseSpringTable(std::string_view text, const std::string& file_name,
                             const TableReadOptions& options);

// Numbers are written as the shortest text that reads back to the same double
// (bit-exact round trip, at most 17 significant digits) unless
// `significant_digits` (1..17) asks for fewer: a time series written for
// plotting and post-processing needs ~9, and is half the size. Rounding is to
// the nearest d-digit decimal, to within one unit in the last place of a double.
inline constexpr int kRoundTripDigits = 0;
std::string FormatSpringTable(const SpringTable& table, int significant_digits = kRoundTripDigits);
void WriteSpringTable(const std::filesystem::path& file, const SpringTable& table,
                      int significant_digits = kRoundTripDigits);  // atomic

}  // namespace simchair

namespace simchair {
// Metadata for a table a simchair command writes now (version filled in).
TableMetadata NewTableMetadata(std::string producer, std::string input_hash);
}  // namespace simchair
