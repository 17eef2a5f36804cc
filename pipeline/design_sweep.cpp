#include "pipeline/design_sweep.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <tuple>
#include <toml++/toml.h>

#include "stages/all_stages.h"
#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "core/user_files.h"
#include "core/installation.h"
#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/peak_summary.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

toml::table ParseToml(const fs::path& file) {
  try {
    return toml::parse(ReadUserFile(file, "a sweep grid (TOML)", kMaxTomlFileBytes), file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": TOML syntax error: " << e.description();
    throw InputError(os.str());
  }
}

std::vector<std::string> Split(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream in(dotted);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

}  // namespace

std::size_t SweepGrid::PointCount() const {
  std::size_t n = 1;
  for (const auto& v : values) n *= v.size();
  return keys.empty() ? 0 : n;
}

std::vector<double> SweepGrid::Point(std::size_t index) const {
  std::vector<double> point(keys.size());
  for (std::size_t k = keys.size(); k-- > 0;) {
    point[k] = values[k][index % values[k].size()];
    index /= values[k].size();
  }
  return point;
}

SweepGrid LoadSweepGrid(const fs::path& grid_file) {
  const toml::table root = ParseToml(grid_file);
  SweepGrid grid;
  grid.file = grid_file;
  for (const auto& [key, node] : root) {
    if (key != "grid" && key != "run")
      throw InputError(grid_file.string() + ": " + std::string(key.str()) + ": unknown table, expected [grid] or [run]");
  }
  const toml::table* table = root["grid"].as_table();
  if (table == nullptr || table->empty())
    throw InputError(grid_file.string() + ": grid: missing or empty; expected [grid] with \"dotted.key\" = [values]");
  for (const auto& [key, node] : *table) {
    const std::string name(key.str());
    const toml::array* array = node.as_array();
    if (array == nullptr || array->empty())
      throw InputError(grid_file.string() + ": grid.\"" + name + "\": expected a non-empty list of numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const auto v = (*array)[i].value<double>();
      if (!v) throw InputError(grid_file.string() + ": grid.\"" + name + "\"[" + std::to_string(i) + "]: expected a number");
      values.push_back(*v);
    }
    grid.keys.push_back(name);
    grid.values.push_back(values);
  }
  if (const toml::table* run = root["run"].as_table()) {
    for (const auto& [key, node] : *run) {
      if (key != "load_cases")
        throw InputError(grid_file.string() + ": run." + std::string(key.str()) + ": unknown key, expected load_cases");
      const toml::array* ids = node.as_array();
      if (ids == nullptr) throw InputError(grid_file.string() + ": run.load_cases: expected a list of load case ids");
      for (const auto& id : *ids) {
        const auto v = id.value<int64_t>();
        if (!v) throw InputError(grid_file.string() + ": run.load_cases: expected integers");
        grid.load_case_ids.push_back(static_cast<int>(*v));
      }
    }
  }
  return grid;
}

ShardSpec ParseShard(const std::string& text) {
  static const std::regex pattern(R"((\d+)/(\d+))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw InputError("--shard: got '" + text + "', expected K/N with 1 <= K <= N, e.g. 2/8");
  ShardSpec shard{std::stoi(m[1]), std::stoi(m[2])};
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw InputError("--shard: got '" + text + "', expected K/N with 1 <= K <= N");
  return shard;
}

std::string SweepPointInstallation(const fs::path& base_file, const SweepGrid& grid, std::size_t point_index) {
  toml::table root = ParseToml(base_file);
  const std::vector<double> point = grid.Point(point_index);
  for (std::size_t k = 0; k < grid.keys.size(); ++k) {
    const std::vector<std::string> parts = Split(grid.keys[k]);
    toml::table* table = &root;
    for (std::size_t p = 0; p + 1 < parts.size(); ++p) {
      table = (*table)[parts[p]].as_table();
      if (table == nullptr)
        throw InputError(base_file.string() + ": sweep key " + grid.keys[k] + ": no table " + parts[p] + " there");
    }
    const std::string& leaf = parts.back();
    const toml::node* existing = table->get(leaf);
    const double v = point[k];
    if (existing && existing->is_array()) {
      table->insert_or_assign(leaf, toml::array{v});
    } else if (existing && existing->is_integer()) {
      if (v != std::floor(v))
        throw InputError("sweep key " + grid.keys[k] + ": got " + std::to_string(v) + ", expected an integer");
      table->insert_or_assign(leaf, static_cast<int64_t>(v));
    } else {
      table->insert_or_assign(leaf, v);
    }
  }
  // Relative paths of the base file, made absolute: the keys the stages
  // declare as naming input files (stages/all_stages.h).
  const fs::path base_dir = fs::absolute(base_file).parent_path();
  for (const std::string& key : InputFileKeys()) {
    const std::size_t dot = key.rfind('.');
    toml::table* section = root.at_path(key.substr(0, dot)).as_table();
    if (section == nullptr) continue;
    const std::string leaf = key.substr(dot + 1);
    if (auto path = (*section)[leaf].value<std::string>())
      section->insert_or_assign(leaf, (base_dir / *path).lexically_normal().string());
  }
  std::ostringstream os;
  os << "# simchair sweep point " << point_index << " of " << base_file.string() << "\n" << root << "\n";
  return os.str();
}

namespace {

// The installation text of each of the shard's points, every one made and
// validated in memory before anything is written or run: an error is the grid
// file's (a key the installation does not have, a value outside its range),
// not a generated file's.
std::map<std::size_t, std::string> ShardPointTexts(const fs::path& base_file, const SweepGrid& grid,
                                                   const ShardSpec& shard) {
  const std::size_t points = grid.PointCount();
  const std::string grid_name = grid.file.empty() ? std::string("the sweep grid") : grid.file.string();
  std::map<std::size_t, std::string> point_texts;
  for (std::size_t i = 0; i < points; ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) != shard.index - 1) continue;
    std::string text;
    try {
      text = SweepPointInstallation(base_file, grid, i);
      ParseInstallation(text, fs::absolute(base_file).lexically_normal());
    } catch (const InputError& e) {
      const std::string message = e.what();
      for (const std::string& key : grid.keys)
        if (message.find(key + ": unknown key") != std::string::npos)
          throw InputError(grid_name + ": grid.\"" + key + "\": not a key of the installation " +
                           base_file.string() + " (" + message + ")");
      const std::vector<double> point = grid.Point(i);
      std::ostringstream where;
      for (std::size_t k = 0; k < grid.keys.size(); ++k) where << (k ? ", " : "") << grid.keys[k] << " = " << point[k];
      throw InputError(grid_name + ": grid point " + std::to_string(i) + " (" + where.str() + "): " + message);
    }
    point_texts.emplace(i, std::move(text));
  }
  return point_texts;
}

}  // namespace

void CheckSweepGrid(const fs::path& base_file, const SweepGrid& grid) { ShardPointTexts(base_file, grid, ShardSpec{}); }

namespace {

// The grid's content: keys, values by their bits, load cases.
std::string GridHash(const SweepGrid& grid) {
  ContentHash hash;
  hash.Add("simchair sweep grid");
  for (std::size_t k = 0; k < grid.keys.size(); ++k) {
    hash.Add(grid.keys[k]);
    for (const double v : grid.values[k]) hash.Add(v);
  }
  hash.Add("load_cases");
  for (const int id : grid.load_case_ids) hash.Add(static_cast<double>(id));
  return hash.Hex();
}

// InputError unless shard `b` is of the same base installation and grid as
// shard `a`, naming both files and both values.
void CheckSameSweep(const SpringTable& a, const fs::path& a_file, const SpringTable& b, const fs::path& b_file) {
  for (const auto& [hash_key, name_key, what] :
       {std::tuple{"base_installation_hash", "base_installation", "base installations"},
        std::tuple{"grid_hash", "grid", "grids"}}) {
    for (const auto& [table, file] : {std::pair{&a, &a_file}, std::pair{&b, &b_file}})
      if (table->metadata.Find(hash_key) == nullptr)
        throw InputError(file->string() + ": no " + hash_key + " (a shard of an older simchair?); rerun it with "
                         "`simchair sweep ... --shard K/N`");
    const std::string& hash_a = *a.metadata.Find(hash_key);
    const std::string& hash_b = *b.metadata.Find(hash_key);
    if (hash_a == hash_b) continue;
    const std::string* name_a = a.metadata.Find(name_key);
    const std::string* name_b = b.metadata.Find(name_key);
    throw InputError(b_file.parent_path().string() + ": shards of two sweeps, of different " + what + ": " +
                     a_file.filename().string() + " is of " + (name_a ? *name_a : "?") + " (" + hash_key + " " +
                     hash_a + "), " + b_file.filename().string() + " of " + (name_b ? *name_b : "?") + " (" + hash_b +
                     "); nothing merged (rerun the shards of one design into a directory of their own)");
  }
}

}  // namespace

namespace {

// sweep.csv's columns: the point, its grid values, the passage, then its
// validity (issue 27): whether the row's peaks came from computed curves
// only, each peak's own flag, and which table the passage left, how far and
// how long (summary.csv's columns of the same names).
std::vector<std::string> SweepColumns(const SweepGrid& grid) {
  std::vector<std::string> columns = {"point_index"};
  for (const std::string& key : grid.keys) columns.push_back(key);
  columns.push_back("load_case_id");
  columns.push_back("speed_m_per_s");
  columns.push_back("within_curves");
  for (const std::string& name : SummaryPeakNames()) columns.push_back(name);
  for (const std::string& name : SummaryPeakNames()) columns.push_back(name + "_within_curves");
  for (const std::string& t : SummaryTableNames()) {
    columns.push_back(t + (t == "liner" ? "_beyond_rad" : "_beyond_m"));
    columns.push_back(t + "_beyond_time_s");
  }
  return columns;
}

}  // namespace

fs::path RunSweep(const fs::path& base_file, const SweepGrid& grid, const ShardSpec& shard, const fs::path& out_dir,
                  int jobs, const Log& log, const std::atomic<bool>* cancel) {
  const std::size_t points = grid.PointCount();
  std::vector<std::vector<double>> rows;
  SpringTable table;
  table.columns = SweepColumns(grid);
  std::size_t rows_beyond = 0;
  ContentHash hash;
  hash.AddFile(base_file);
  const std::map<std::size_t, std::string> point_texts = ShardPointTexts(base_file, grid, shard);
  PrepareOutputDirectory(out_dir, "--out");
  for (const auto& [i, text] : point_texts) {
    const fs::path point_dir = out_dir / "points" / ("point-" + std::to_string(i));
    const fs::path point_file = point_dir / "installation.toml";
    WriteFileAtomically(point_file, text);
    const Installation inst = LoadInstallation(point_file);
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed))
      throw Cancelled("sweep: stopped before point " + std::to_string(i + 1) + " of " + std::to_string(points) +
                      " (interrupted)");
    log.Progress("sweep", "point " + std::to_string(i + 1) + " of " + std::to_string(points));
    RunOptions options;
    options.out_dir = point_dir / "run";
    options.jobs = jobs;
    options.load_case_ids = grid.load_case_ids;
    options.write_report = false;
    options.stage_cache_dir = out_dir / "cache";
    options.cancel = cancel;
    options.speeds_set_by_sweep_grid =
        std::find(grid.keys.begin(), grid.keys.end(), "rope.speeds") != grid.keys.end();
    const RunOutcome outcome = RunEndToEnd(inst, options, log);
    const std::vector<double> point = grid.Point(i);
    for (const SummaryRow& row : ReadSummaryTable(outcome.summary_csv)) {
      std::vector<double> values = {static_cast<double>(i)};
      values.insert(values.end(), point.begin(), point.end());
      values.push_back(row.load_case_id);
      values.push_back(row.speed_m_per_s);
      values.push_back(row.WithinCurves() ? 1.0 : 0.0);
      for (const PeakEntry& p : row.peaks) values.push_back(p.value);
      for (const PeakEntry& p : row.peaks) values.push_back(p.within_curves ? 1.0 : 0.0);
      for (const TableBeyond& b : row.beyond) values.insert(values.end(), {b.beyond_by, b.duration_s});
      if (!row.WithinCurves()) ++rows_beyond;
      rows.push_back(std::move(values));
    }
  }
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) table.values(r, c) = rows[r][c];
  table.metadata = NewTableMetadata("simchair sweep", hash.Hex());
  table.metadata.entries.push_back({"shard", std::to_string(shard.index) + "/" + std::to_string(shard.count)});
  table.metadata.entries.push_back({"points", std::to_string(points)});
  // What sweep-merge holds every shard to (issue 25 item 2: shards of two
  // designs were merged): the base installation and the grid, by content.
  table.metadata.entries.push_back({"base_installation", fs::absolute(base_file).lexically_normal().string()});
  table.metadata.entries.push_back({"base_installation_hash", hash.Hex()});
  table.metadata.entries.push_back({"grid", grid.file.empty() ? "(built in code)" : fs::absolute(grid.file).string()});
  table.metadata.entries.push_back({"grid_hash", GridHash(grid)});
  table.metadata.entries.push_back(
      {"within_curves", "1 = every peak of the row from computed curves only; 0 = the passage left a table (T_beyond_*: "
                        "how far, T_beyond_time_s: how long its linear extension acted); a point's best row is only "
                        "a result when within_curves = 1"});
  const fs::path file = shard.count == 1 ? out_dir / "sweep.csv"
                                         : out_dir / ("shard-" + std::to_string(shard.index) + "-of-" +
                                                      std::to_string(shard.count) + ".csv");
  WriteSpringTable(file, table);
  log.Info("sweep: " + std::to_string(rows.size()) + " rows written to " + file.string());
  if (rows_beyond > 0)
    log.Warning("sweep: " + std::to_string(rows_beyond) + " of " + std::to_string(rows.size()) +
                " rows rest on a table's linear extension (within_curves = 0): not results of the model");
  return file;
}

fs::path MergeSweepShards(const fs::path& out_dir) {
  static const std::regex pattern(R"(shard-(\d+)-of-(\d+)\.csv)");
  std::map<int, fs::path> shards;
  int count = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, pattern)) continue;
    const int n = std::stoi(m[2]);
    if (count != 0 && n != count)
      throw InputError(out_dir.string() + ": shards of different sweeps (of " + std::to_string(count) + " and of " +
                       std::to_string(n) + ")");
    count = n;
    shards[std::stoi(m[1])] = entry.path();
  }
  if (count == 0) throw InputError(out_dir.string() + ": no shard-K-of-N.csv files (run `simchair sweep --shard K/N`)");
  for (int k = 1; k <= count; ++k)
    if (!shards.count(k))
      throw InputError(out_dir.string() + ": shard " + std::to_string(k) + " of " + std::to_string(count) +
                       " is missing (run `simchair sweep ... --shard " + std::to_string(k) + "/" +
                       std::to_string(count) + "`)");
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 0;
  options.required_columns = {"point_index"};
  std::vector<SpringTable> tables;
  ContentHash hash;
  for (const auto& [k, file] : shards) {
    tables.push_back(ReadSpringTable(file, options));
    hash.Add(tables.back().metadata.input_hash);
    CheckSameSweep(tables.front(), shards.begin()->second, tables.back(), file);
    if (tables.back().columns != tables.front().columns)
      throw InputError(file.string() + ": columns differ from " + shards.begin()->second.string());
  }
  std::vector<Eigen::VectorXd> rows;
  for (const SpringTable& t : tables)
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) rows.push_back(t.values.row(r).transpose());
  std::stable_sort(rows.begin(), rows.end(), [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a(0) < b(0); });
  SpringTable merged;
  merged.columns = tables.front().columns;
  merged.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(merged.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) merged.values.row(r) = rows[r].transpose();
  merged.metadata = NewTableMetadata("simchair sweep-merge", hash.Hex());
  merged.metadata.entries.push_back({"shards", std::to_string(count)});
  for (const char* key : {"base_installation", "base_installation_hash", "grid", "grid_hash"})
    merged.metadata.entries.push_back({key, *tables.front().metadata.Find(key)});
  const fs::path file = out_dir / "sweep.csv";
  WriteSpringTable(file, merged);
  return file;
}

}  // namespace simchair
