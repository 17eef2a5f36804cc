#include "core/spring_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/user_files.h"
#include "simchair/version.h"

namespace simchair {
namespace {

std::string Trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return std::string(s.substr(begin, end - begin + 1));
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string Where(const std::string& file, int line, int column) {
  std::ostringstream os;  // not operator+: GCC 12 warns falsely (-Wrestrict) on that chain
  os << file << ':' << line;
  if (column > 0) os << ':' << column;
  return os.str();
}


// A "# key: value" line before the header; a line without a colon is a free
// comment such as "# simchair table".
void ReadMetadataLine(const std::string& line, const std::string& file, int line_number, TableMetadata* metadata,
                      long* declared_rows) {
  const std::string body = Trim(std::string_view(line).substr(1));
  const auto colon = body.find(':');
  if (colon == std::string::npos) return;
  const std::string key = Trim(std::string_view(body).substr(0, colon));
  const std::string value = Trim(std::string_view(body).substr(colon + 1));
  if (key == "producer") metadata->producer = value;
  else if (key == "version") metadata->version = value;
  else if (key == "input_hash") metadata->input_hash = value;
  else if (key == "rows") {
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), *declared_rows);
    if (error != std::errc() || end != value.data() + value.size() || *declared_rows < 0)
      throw InputError(Where(file, line_number, 1) + ": '# rows: " + value + "', expected a row count");
  } else metadata->entries.emplace_back(key, value);
}

std::vector<std::string> HeaderColumns(const std::vector<std::string>& cells, const std::string& file,
                                       int line_number, TableLayout layout) {
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].empty())
      throw InputError(Where(file, line_number, static_cast<int>(c) + 1) + ": empty column name in the header");
    // Dimensionless columns (a phase index) are allowed in free tables only.
    if (layout != TableLayout::kFree && cells[c].find('_') == std::string::npos)
      throw InputError(Where(file, line_number, static_cast<int>(c) + 1) + ": column name '" + cells[c] +
                       "' carries no unit (expected name_unit, e.g. phi_rad, M_Nm)");
  }
  if (layout == TableLayout::kGrid && cells.size() < 3)
    throw InputError(Where(file, line_number, 0) + ": a grid table needs two argument columns and at least one "
                     "value column, got " + std::to_string(cells.size()) + " columns");
  return cells;
}

std::vector<double> DataRow(const std::vector<std::string>& cells, const std::vector<std::string>& columns,
                            const std::string& file, int line_number) {
  if (cells.size() != columns.size())
    throw InputError(Where(file, line_number, 0) + ": " + std::to_string(cells.size()) + " cells, expected " +
                     std::to_string(columns.size()) + " (one per header column)");
  std::vector<double> row(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string& cell = cells[c];
    double value = 0.0;
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (cell.empty() || error != std::errc() || end != cell.data() + cell.size())
      throw InputError(Where(file, line_number, static_cast<int>(c) + 1) + ": column " + columns[c] + ": got '" +
                       cell + "', expected a number");
    if (!std::isfinite(value))
      throw InputError(Where(file, line_number, static_cast<int>(c) + 1) + ": column " + columns[c] + ": got '" +
                       cell + "', expected a finite number");
    row[c] = value;
  }
  return row;
}

// The ordering of the last row against the one before, checked as the rows
// are read so that the error names the offending line.
void CheckRowOrder(const std::vector<std::vector<double>>& rows, const std::vector<std::string>& cells,
                   const std::vector<std::string>& columns, TableLayout layout, const std::string& file,
                   int line_number) {
  const std::size_t n = rows.size();
  if (n < 2) return;
  const auto& prev = rows[n - 2];
  const auto& cur = rows[n - 1];
  if (layout == TableLayout::kCurve && !(cur[0] > prev[0]))
    throw InputError(Where(file, line_number, 1) + ": column " + columns[0] + ": got " + cells[0] + " after " +
                     std::to_string(prev[0]) + ", expected strictly increasing values");
  if (layout == TableLayout::kGrid) {
    if (cur[0] < prev[0])
      throw InputError(Where(file, line_number, 1) + ": column " + columns[0] + ": got " + cells[0] + " after " +
                       std::to_string(prev[0]) + ", expected non-decreasing values (grid blocks)");
    if (cur[0] == prev[0] && !(cur[1] > prev[1]))
      throw InputError(Where(file, line_number, 2) + ": column " + columns[1] + ": got " + cells[1] + " after " +
                       std::to_string(prev[1]) + ", expected strictly increasing values within "
                       "each block of equal " + columns[0]);
  }
}

void CheckRequiredColumns(const std::vector<std::string>& columns, const std::vector<std::string>& required_columns,
                          const std::string& file) {
  for (const std::string& required : required_columns) {
    bool found = false;
    for (const auto& c : columns) found = found || c == required;
    if (!found) {
      std::string known;
      for (const auto& c : columns) known += (known.empty() ? "" : ",") + c;
      throw InputError(file + ": header (line of column names) lacks the column '" + required + "'; it has " + known);
    }
  }
}

// declared_rows: the "# rows:" line's count, -1 without one.
void CheckRowCount(std::size_t rows, long declared_rows, Eigen::Index minimum_rows, const std::string& file) {
  // A table cut short at a line boundary parses as a shorter table: the row
  // count written with it says so.
  if (declared_rows >= 0 && static_cast<long>(rows) != declared_rows)
    throw InputError(file + ": " + std::to_string(rows) + " data rows, but its '# rows:' line says " +
                     std::to_string(declared_rows) +
                     (static_cast<long>(rows) < declared_rows ? "; the file was cut short (rewrite it with the "
                                                                "command that produced it)"
                                                              : "; rows were added by hand"));
  if (static_cast<Eigen::Index>(rows) < minimum_rows)
    throw InputError(file + ": " + std::to_string(rows) + " data rows, expected at least " +
                     std::to_string(minimum_rows));
}

// Every block of equal first-column value must have the same second column.
void CheckFullGrid(const SpringTable& table, const std::string& file) {
  Eigen::Index block = 0;
  while (block < table.values.rows() && table.values(block, 0) == table.values(0, 0)) ++block;
  if (block < 2 || table.values.rows() % block != 0)
    throw InputError(file + ": not a full grid: the first block of " + table.columns[0] + " has " +
                     std::to_string(block) + " rows, the table " + std::to_string(table.values.rows()));
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    if (table.values(r, 1) != table.values(r % block, 1) || table.values(r, 0) != table.values(r - r % block, 0))
      throw InputError(file + ": not a full grid at data row " + std::to_string(r + 1) + ": every block of equal " +
                       table.columns[0] + " needs the same " + table.columns[1] + " values");
  }
}

}  // namespace

const std::string* TableMetadata::Find(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

TableMetadata NewTableMetadata(std::string producer, std::string input_hash) {
  TableMetadata metadata;
  metadata.producer = std::move(producer);
  metadata.version = kVersion;
  metadata.input_hash = std::move(input_hash);
  return metadata;
}

bool SpringTable::HasColumn(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

Eigen::Index SpringTable::ColumnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<Eigen::Index>(i);
  std::string known;
  for (const auto& c : columns) known += (known.empty() ? "" : ",") + c;
  throw InputError("table has no column '" + name + "' (columns: " + known + ")");
}

Eigen::VectorXd SpringTable::Column(const std::string& name) const { return values.col(ColumnIndex(name)); }

SpringTable ParseSpringTable(std::string_view text, const std::string& file, const TableReadOptions& options) {
  SpringTable table;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_number = 0;
  bool have_header = false;
  long declared_rows = -1;  // "# rows: N", written by simchair: -1 when absent (a table from elsewhere)
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) continue;
    if (line[0] == '#') {
      if (have_header) throw InputError(Where(file, line_number, 1) + ": metadata line after the header row");
      ReadMetadataLine(line, file, line_number, &table.metadata, &declared_rows);
      continue;
    }
    const std::vector<std::string> cells = SplitCells(line);
    if (!have_header) {
      table.columns = HeaderColumns(cells, file, line_number, options.layout);
      have_header = true;
      continue;
    }
    rows.push_back(DataRow(cells, table.columns, file, line_number));
    CheckRowOrder(rows, cells, table.columns, options.layout, file, line_number);
  }
  if (!have_header) throw InputError(file + ": no header row (expected comma-separated column names with units)");
  CheckRequiredColumns(table.columns, options.required_columns, file);
  CheckRowCount(rows.size(), declared_rows, options.minimum_rows, file);
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) table.values(r, c) = rows[r][c];
  if (options.layout == TableLayout::kGrid) CheckFullGrid(table, file);
  return table;
}

SpringTable ReadSpringTable(const std::filesystem::path& file, const TableReadOptions& options) {
  return ParseSpringTable(ReadUserFile(file, "a simchair table (CSV)", kMaxTableFileBytes), file.string(), options);
}

}  // namespace simchair
