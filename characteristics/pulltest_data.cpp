#include "core/units.h"
#include "characteristics/pulltest_data.h"

#include <toml++/toml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/user_files.h"

namespace simchair {
namespace {


std::string ReadWholeFile(const std::filesystem::path& file, const char* what) {
  return ReadUserFile(file, std::string("the ") + what, kMaxCsvFileBytes);
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

struct Cell {
  std::string_view text;
  int column = 0;  // 1-based character column of the cell's first character
};

std::vector<Cell> SplitCsvLine(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                                     : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    cells.push_back({Trim(raw), static_cast<int>(start + lead + 1)});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string Where(const std::string& file_name, int line, int column) {
  return file_name + ":" + std::to_string(line) + ":" + std::to_string(column);
}

double ParseNumber(const Cell& cell, const std::string& column_name, const std::string& file_name,
                   int line) {
  if (cell.text.empty()) {
    throw InputError(Where(file_name, line, cell.column) + ": column '" + column_name +
                     "' is empty; expected a number");
  }
  double value = 0.0;
  const char* first = cell.text.data();
  const char* last = first + cell.text.size();
  if (*first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || !std::isfinite(value)) {
    throw InputError(Where(file_name, line, cell.column) + ": column '" + column_name + "' has '" +
                     std::string(cell.text) + "'; expected a finite number");
  }
  return value;
}

constexpr std::array<const char*, 6> kColumns = {"series",    "rope_tension_N", "F_pull_N",
                                                 "gamma_deg", "phi_deg",        "beta_deg"};


// The position of each of kColumns in the header's cells.
using ColumnIndices = std::array<int, kColumns.size()>;

// A header without column kColumns[k]; a header in one cell that holds the
// names with another separator is a file saved with the wrong delimiter
// (Excel in a locale with a decimal comma writes ';').
[[noreturn]] void ThrowMissingColumn(const std::vector<Cell>& cells, std::string_view trimmed, std::size_t k,
                                     const std::string& file_name, int line_number) {
  for (const char separator : {';', '\t', '|'}) {
    if (cells.size() == 1 && trimmed.find(separator) != std::string_view::npos &&
        trimmed.find("series") != std::string_view::npos) {
      const std::string name = separator == ';' ? "semicolons (;)" : separator == '\t' ? "tabs" : "'|'";
      throw InputError(file_name + ":" + std::to_string(line_number) + ": the header is separated by " + name +
                       "; expected commas: series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg "
                       "(numbers with a decimal point; save as \"CSV (comma delimited)\")");
    }
  }
  throw InputError(file_name + ":" + std::to_string(line_number) + ": header lacks column '" + kColumns[k] +
                   "'; expected series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg");
}

ColumnIndices HeaderColumnIndices(const std::vector<Cell>& cells, std::string_view trimmed,
                                  const std::string& file_name, int line_number) {
  ColumnIndices index;
  index.fill(-1);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      if (cells[c].text != kColumns[k]) continue;
      if (index[k] >= 0) {
        throw InputError(Where(file_name, line_number, cells[c].column) + ": column '" + kColumns[k] +
                         "' appears twice in the header");
      }
      index[k] = static_cast<int>(c);
    }
  }
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    if (index[k] < 0) ThrowMissingColumn(cells, trimmed, k, file_name, line_number);
  }
  return index;
}

PullTestPoint ParsePullTestPoint(const std::vector<Cell>& cells, const ColumnIndices& index, std::size_t header_cells,
                                 const std::string& file_name, int line_number) {
  if (cells.size() != header_cells) {
    throw InputError(file_name + ":" + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                     " cells, the header has " + std::to_string(header_cells));
  }
  std::array<double, kColumns.size()> v;
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    v[k] = ParseNumber(cells[index[k]], kColumns[k], file_name, line_number);
  }
  const Cell& series_cell = cells[index[0]];
  if (v[0] != std::floor(v[0]) || std::abs(v[0]) > 1e9) {
    throw InputError(Where(file_name, line_number, series_cell.column) + ": series '" +
                     std::string(series_cell.text) + "' is not an integer id");
  }
  if (v[1] <= 0.0) {
    const Cell& cell = cells[index[1]];
    throw InputError(Where(file_name, line_number, cell.column) + ": rope_tension_N '" + std::string(cell.text) +
                     "' must be positive");
  }
  for (int k : {3, 4, 5}) {
    if (std::abs(v[k]) >= 90.0) {
      const Cell& cell = cells[index[k]];
      throw InputError(Where(file_name, line_number, cell.column) + ": " + kColumns[k] + " '" +
                       std::string(cell.text) + "' is outside (-90, 90) degrees");
    }
  }
  PullTestPoint p;
  p.series = static_cast<int>(v[0]);
  p.rope_tension_N = v[1];
  p.F_pull_N = v[2];
  p.gamma_rad = v[3] * kDegree;
  p.phi_rad = v[4] * kDegree;
  p.beta_rad = v[5] * kDegree;
  p.line = line_number;
  return p;
}

// A row measured twice is most often a row pasted twice: fitted as it is (it
// weighs double), but said.
void WarnRepeatedRows(const std::string& file_name, PullTest* test) {
  std::map<std::array<double, 6>, int> seen;
  for (const PullTestPoint& p : test->points) {
    const std::array<double, 6> key = {static_cast<double>(p.series), p.rope_tension_N, p.F_pull_N,
                                       p.gamma_rad, p.phi_rad, p.beta_rad};
    const auto [it, inserted] = seen.emplace(key, p.line);
    if (!inserted)
      test->warnings.push_back(file_name + ":" + std::to_string(p.line) + ": the same measurement as line " +
                               std::to_string(it->second) +
                               " (pasted twice?); both rows are fitted, so it weighs double");
  }
}

// The smallest and largest phi of each series. One tension per series: a row
// with a different value means a series lost its tension (or two series share
// an id).
std::map<int, std::pair<double, double>> PhiRangesOfSeries(const PullTest& test, const std::string& file_name) {
  std::map<int, const PullTestPoint*> first_of_series;
  std::map<int, std::pair<double, double>> phi_range;
  for (const PullTestPoint& p : test.points) {
    auto [it, inserted] = first_of_series.emplace(p.series, &p);
    if (!inserted && it->second->rope_tension_N != p.rope_tension_N) {
      throw InputError(file_name + ":" + std::to_string(p.line) + ": series " + std::to_string(p.series) +
                       " has rope_tension_N " + std::to_string(p.rope_tension_N) + " but " +
                       std::to_string(it->second->rope_tension_N) + " on line " +
                       std::to_string(it->second->line) + "; expected one tension per series");
    }
    auto [r, fresh] = phi_range.emplace(p.series, std::make_pair(p.phi_rad, p.phi_rad));
    if (!fresh) {
      r->second.first = std::min(r->second.first, p.phi_rad);
      r->second.second = std::max(r->second.second, p.phi_rad);
    }
  }
  return phi_range;
}

void CheckPhiSpread(const std::map<int, std::pair<double, double>>& phi_range, const std::string& file_name) {
  for (const auto& [series, range] : phi_range) {
    if (range.second - range.first <= 1e-9) {
      throw InputError(file_name + ": series " + std::to_string(series) + ": every phi_deg equals " +
                       std::to_string(range.first / kDegree) +
                       "; the moment curve needs measurements at different side swings");
    }
  }
}

}  // namespace

std::vector<std::pair<int, double>> PullTest::Series() const {
  std::vector<std::pair<int, double>> series;
  for (const PullTestPoint& p : points) {
    bool known = false;
    for (const auto& s : series) known = known || s.first == p.series;
    if (!known) series.emplace_back(p.series, p.rope_tension_N);
  }
  return series;
}

PullTest ReadPullTest(const std::filesystem::path& file, int minimum_points) {
  return ParsePullTest(ReadWholeFile(file, "pull-test CSV"), file.string(), minimum_points);
}

PullTest ParsePullTest(std::string_view text, const std::string& file_name, int minimum_points) {
  PullTest test;
  test.file_name = file_name;
  // A UTF-8 byte-order mark (Excel's "CSV UTF-8") is no part of the header.
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) text.remove_prefix(kByteOrderMark.size());
  ColumnIndices index{};
  std::size_t header_cells = 0;
  bool have_header = false;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
    pos = eol == std::string_view::npos ? text.size() + 1 : eol + 1;
    ++line_number;
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    const std::vector<Cell> cells = SplitCsvLine(line);
    if (!have_header) {
      header_cells = cells.size();
      index = HeaderColumnIndices(cells, trimmed, file_name, line_number);
      have_header = true;
      continue;
    }
    test.points.push_back(ParsePullTestPoint(cells, index, header_cells, file_name, line_number));
  }
  if (!have_header) throw InputError(file_name + ": no header line; expected " +
                                     "series,rope_tension_N,F_pull_N,gamma_deg,phi_deg,beta_deg");
  WarnRepeatedRows(file_name, &test);
  const std::map<int, std::pair<double, double>> phi_range = PhiRangesOfSeries(test, file_name);
  if (static_cast<int>(test.points.size()) < minimum_points) {
    throw InputError(file_name + ": too few points: " + std::to_string(test.points.size()) +
                     " measurements, at least " + std::to_string(minimum_points) + " are needed for the fit");
  }
  CheckPhiSpread(phi_range, file_name);
  return test;
}

PullTestGeometry ReadPullTestGeometry(const std::filesystem::path& file) {
  return ParsePullTestGeometry(ReadWholeFile(file, "pull-test geometry TOML"), file.string());
}

PullTestGeometry ParsePullTestGeometry(std::string_view toml_text, const std::string& file_name) {
  toml::table table;
  try {
    table = toml::parse(toml_text, file_name);
  } catch (const toml::parse_error& e) {
    throw InputError(Where(file_name, static_cast<int>(e.source().begin.line),
                           static_cast<int>(e.source().begin.column)) +
                     ": " + std::string(e.description()));
  }
  PullTestGeometry g;
  struct Key {
    const char* name;
    double* target;
    double scale;
    bool positive;  // weights must be > 0; lengths and angles any finite value
  };
  const std::array<Key, 12> keys = {{{"G1", &g.G1_N, 1.0, true},
                                     {"r1", &g.r1_m, 1.0, false},
                                     {"phi1_deg", &g.phi1_rad, kDegree, false},
                                     {"G2", &g.G2_N, 1.0, true},
                                     {"r2", &g.r2_m, 1.0, false},
                                     {"phi2_deg", &g.phi2_rad, kDegree, false},
                                     {"G3", &g.G3_N, 1.0, true},
                                     {"r2p", &g.r2p_m, 1.0, false},
                                     {"phi2s_deg", &g.phi2s_rad, kDegree, false},
                                     {"r3", &g.r3_m, 1.0, false},
                                     {"r3p", &g.r3p_m, 1.0, false},
                                     {"l", &g.l_m, 1.0, false}}};
  std::set<std::string> known;
  for (const Key& key : keys) {
    known.insert(key.name);
    const toml::node* node = table.get(key.name);
    if (node == nullptr) {
      throw InputError(file_name + ": key '" + key.name +
                       "' is missing; Eq. (2) needs G1, r1, phi1_deg, G2, r2, phi2_deg, G3, r2p, "
                       "phi2s_deg, r3, r3p, l");
    }
    const auto where = Where(file_name, static_cast<int>(node->source().begin.line),
                             static_cast<int>(node->source().begin.column));
    const std::optional<double> value = node->value<double>();
    if (!node->is_number() || !value || !std::isfinite(*value)) {
      std::ostringstream shown;
      node->visit([&shown](auto&& v) { shown << v; });
      throw InputError(where + ": key '" + key.name + "' has " + shown.str() + "; expected a finite number");
    }
    if (key.positive && *value <= 0.0) {
      throw InputError(where + ": key '" + key.name + "' = " + std::to_string(*value) +
                       "; expected a positive weight in N");
    }
    *key.target = *value * key.scale;
  }
  for (const auto& [name, node] : table) {
    if (known.count(std::string(name.str())) == 0) {
      throw InputError(Where(file_name, static_cast<int>(node.source().begin.line),
                             static_cast<int>(node.source().begin.column)) +
                       ": unknown key '" + std::string(name.str()) + "'");
    }
  }
  return g;
}

}  // namespace simchair
