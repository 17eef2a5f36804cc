// DIR/comparison.csv of `simchair compare --out DIR` (pipeline/compare_report.h).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/content_hash.h"
#include "core/spring_table.h"
#include "pipeline/compare_report.h"

namespace simchair {

namespace {

struct ComparedColumn {
  std::string name;  // SI unit in the name; A_ and B_ prefix the two designs
  std::function<double(const PassageFacts&)> get;
};

std::vector<ComparedColumn> ComparedColumns() {
  std::vector<ComparedColumn> columns = {
      {"C_abs_N", [](const PassageFacts& p) { return Value(p, Governing::kC); }},
      {"MC_abs_Nm", [](const PassageFacts& p) { return Value(p, Governing::kMC); }},
      {"vm_AA_max_MPa", [](const PassageFacts& p) { return p.stress_AA_MPa; }},
      {"damage_per_passage", [](const PassageFacts& p) { return p.damage_per_passage; }},
      {"hold_down_contact_time_s", [](const PassageFacts& p) { return p.hold_down.time_s; }},
      {"hold_down_M_Nm", [](const PassageFacts& p) { return p.hold_down.peak; }},
      {"guide_ring_contact_time_s", [](const PassageFacts& p) { return p.guide_ring.time_s; }},
      {"guide_ring_depth_m", [](const PassageFacts& p) { return p.guide_ring.depth_m; }},
      {"guide_ring_F_N", [](const PassageFacts& p) { return p.guide_ring.peak; }},
  };
  return columns;
}

}  // namespace

std::filesystem::path WriteComparisonTable(const RunComparison& c, const std::filesystem::path& out_dir) {
  // A column either design did not record (no section, no fatigue stage, a
  // time series not in CSV) is left out rather than written as NaN.
  std::vector<ComparedColumn> columns;
  for (const ComparedColumn& column : ComparedColumns()) {
    bool recorded = true;
    for (const CaseChange& change : c.cases)
      recorded = recorded && std::isfinite(column.get(c.a.passages[change.a])) &&
                 std::isfinite(column.get(c.b.passages[change.b]));
    if (recorded) columns.push_back(column);
  }
  SpringTable table;
  table.columns = {"order", "load_case_id", "speed_m_per_s", "change_weight", "A_within_curves", "B_within_curves"};
  for (const ComparedColumn& column : columns) {
    table.columns.push_back("A_" + column.name);
    table.columns.push_back("B_" + column.name);
  }
  table.values.resize(static_cast<Eigen::Index>(c.cases.size()), static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t r = 0; r < c.cases.size(); ++r) {
    const PassageFacts &a = c.a.passages[c.cases[r].a], &b = c.b.passages[c.cases[r].b];
    const Eigen::Index row = static_cast<Eigen::Index>(r);
    table.values(row, 0) = static_cast<double>(r + 1);
    table.values(row, 1) = a.row.load_case_id;
    table.values(row, 2) = a.row.speed_m_per_s;
    table.values(row, 3) = c.cases[r].weight;
    table.values(row, 4) = a.row.WithinCurves() ? 1.0 : 0.0;
    table.values(row, 5) = b.row.WithinCurves() ? 1.0 : 0.0;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      table.values(row, static_cast<Eigen::Index>(6 + 2 * k)) = columns[k].get(a);
      table.values(row, static_cast<Eigen::Index>(7 + 2 * k)) = columns[k].get(b);
    }
  }
  table.metadata = NewTableMetadata(
      "simchair compare", ContentHash().AddFile(c.a.dir / "summary.csv").AddFile(c.b.dir / "summary.csv").Hex());
  table.metadata.entries.push_back({"A", c.a.dir.string()});
  table.metadata.entries.push_back({"B", c.b.dir.string()});
  table.metadata.entries.push_back({"verdict", Verdict(c)});
  table.metadata.entries.push_back({"A_years_to_damage_1", YearsText(c.a.years_to_damage_1)});
  table.metadata.entries.push_back({"B_years_to_damage_1", YearsText(c.b.years_to_damage_1)});
  table.metadata.entries.push_back(
      {"change_weight", "max over |C|, |M_C|, vm_AA of |B - A| / A's governing value; rows ordered by it, those "
                        "with A_within_curves or B_within_curves 0 (the passage left a table) after the others"});
  const std::filesystem::path file = out_dir / "comparison.csv";
  WriteSpringTable(file, table);
  return file;
}

}  // namespace simchair
