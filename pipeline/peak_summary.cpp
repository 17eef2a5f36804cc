#include "pipeline/peak_summary.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace simchair {

const std::vector<std::string>& SummaryPeakNames() {
  static const std::vector<std::string> names = {
      "C_abs_N",   "MC_y_Nm",    "MC_z_Nm",    "MC_abs_Nm",        "N_AA_N",           "Q_AA_x_N",     "Q_AA_y_N",
      "T_AA_Nm",   "Mb_AA_x_Nm", "Mb_AA_y_Nm", "hold_down_M_Nm",   "guide_ring_F_N",   "phi_min_rad",  "phi_max_rad"};
  return names;
}

const std::vector<std::string>& SummaryTableNames() {
  static const std::vector<std::string> names = {"liner", "hold_down_ring", "guide_ring", "guide_ring_offset"};
  return names;
}

namespace {

std::string BeyondColumn(const std::string& table) {
  return table + (table == "liner" ? "_beyond_rad" : "_beyond_m");
}

}  // namespace

bool SummaryRow::AnyTableBeyond() const {
  for (const TableBeyond& b : beyond)
    if (b.beyond_by > 0.0) return true;
  return false;
}

SummaryRow ReadSummaryRow(const std::filesystem::path& summary_json) {
  std::ifstream in(summary_json);
  if (!in) throw InputError(summary_json.string() + ": cannot open (rerun `simchair simulate` or `simchair run`)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json.string() + ": not valid JSON: " + e.what());
  }
  auto entry = [&](const nlohmann::json& p, const std::string& key) {
    try {
      return PeakEntry{p.at("value").get<double>(), p.at("t_s").get<double>(), p.at("phase").get<int>(),
                       p.value("entry_swing_phase_deg", 0.0), p.value("within_curves", true),
                       p.value("on_steel", false)};
    } catch (const nlohmann::json::exception& e) {
      throw InputError(summary_json.string() + ": key " + key + ": " + e.what());
    }
  };
  SummaryRow row;
  try {
    row.load_case_id = j.at("load_case").get<int>();
    row.speed_m_per_s = j.at("speed_m_per_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json.string() + ": " + e.what());
  }
  // With an entry-swing envelope its peaks are the row's (the largest over the phases).
  const bool envelope = j.contains("entry_swing_envelope");
  if (envelope) {
    try {
      row.entry_swing_phases = j.at("entry_swing_envelope").at("phases").get<int>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(summary_json.string() + ": entry_swing_envelope: " + e.what());
    }
    j = j.at("entry_swing_envelope");
  }
  try {
    for (const nlohmann::json& e : j.value("tables_beyond_range", nlohmann::json::array())) {
      const std::string table = e.at("table").get<std::string>();
      const auto& names = SummaryTableNames();
      const auto at = std::find(names.begin(), names.end(), table);
      if (at == names.end()) continue;
      row.beyond[static_cast<std::size_t>(at - names.begin())] = {e.at("beyond_by").get<double>(),
                                                                   e.at("duration_s").get<double>()};
      if (table == "hold_down_ring") {
        row.hold_down_insert_depth_reached_m = e.at("insert_depth_reached_m").get<double>();
        row.hold_down_insert_depth_computed_m = e.at("insert_depth_computed_m").get<double>();
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json.string() + ": tables_beyond_range: " + e.what());
  }
  try {
    for (const nlohmann::json& e : j.value("on_the_steel", nlohmann::json::array())) {
      const std::string ring = e.at("ring").get<std::string>();
      double& past = ring == "hold_down_ring" ? row.hold_down_ring_on_steel_m : row.guide_ring_on_steel_m;
      past = e.at("past_the_rubber_m").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summary_json.string() + ": on_the_steel: " + e.what());
  }
  for (const std::string& name : SummaryPeakNames()) {
    if (name == "phi_min_rad" || name == "phi_max_rad") {
      row.peaks.push_back(entry(j.value(name, nlohmann::json::object()), name));
    } else if (name == "hold_down_M_Nm" || name == "guide_ring_F_N") {
      const std::string key = name == "hold_down_M_Nm" ? "peak_hold_down_moment_Nm" : "peak_guide_ring_force_N";
      PeakEntry peak = entry(j.value(key, nlohmann::json::object()), key);
      // A ring never touched has no peak: phase 0, "no contact" (was 0 at 0 s "before").
      if (peak.value == 0.0) peak = {0.0, 0.0, kNoContactPhase, 0.0, true, false};
      row.peaks.push_back(peak);
    } else {
      const nlohmann::json peaks = j.value("peaks", nlohmann::json::object());
      if (!peaks.contains(name)) throw InputError(summary_json.string() + ": peaks." + name + " missing");
      row.peaks.push_back(entry(peaks.at(name), "peaks." + name));
    }
  }
  return row;
}

SpringTable SummaryTable(const std::vector<SummaryRow>& rows, const TableMetadata& metadata) {
  SpringTable table;
  table.metadata = metadata;
  table.metadata.entries.push_back(
      {"phase", "1 = straight rope before the wheel, 2 = on the wheel, 3 = after; 0 = no contact (a ring never "
                "touched: value and time 0)"});
  table.metadata.entries.push_back(
      {"significant_digits", std::to_string(kSummarySignificantDigits) + " (the integrator's relative tolerance is "
                             "1e-7; summary.json has every peak exactly)"});
  table.metadata.entries.push_back({"peaks", "signed value of largest magnitude; C, A in body-1 axes, N, Q, T, Mb at A-A"});
  table.metadata.entries.push_back(
      {"entry_swing_phases", "0 = the single passage from the load case's entry state; N = each peak the largest over "
                             "N passages entering at N phases of the free swing (P_entry_phase_deg: which)"});
  table.metadata.entries.push_back(
      {"within_curves", "1 = every peak of the row from computed curves only; 0 = the passage left a table (its linear "
                        "extension acted: T_beyond_* say which, how far, how long), P_within_curves = 0 for each peak "
                        "reached after it left"});
  table.columns = {"load_case_id", "speed_m_per_s", "entry_swing_phases", "within_curves"};
  for (const std::string& name : SummaryPeakNames()) {
    table.columns.push_back(name);
    table.columns.push_back(name + "_t_s");
    table.columns.push_back(name + "_phase");
    table.columns.push_back(name + "_entry_phase_deg");
    table.columns.push_back(name + "_within_curves");
  }
  table.metadata.entries.push_back(
      {"beyond", "T_beyond_*: how far past table T's computed range the motion went (rad of phi, m of depth or offset), "
                 "T_beyond_time_s: how long its linear extension acted; 0 = never"});
  const Eigen::Index first_beyond = static_cast<Eigen::Index>(table.columns.size());
  for (const std::string& t : SummaryTableNames()) {
    table.columns.push_back(BeyondColumn(t));
    table.columns.push_back(t + "_beyond_time_s");
  }
  table.columns.push_back("hold_down_insert_depth_reached_m");
  table.columns.push_back("hold_down_insert_depth_computed_m");
  table.metadata.entries.push_back(
      {"on_steel", "P_on_steel = 1: the peak's passage had pressed a ring past its rubber's deepest computed depth "
                   "by then, where the force is the ring's steel (a modelled force, not an extension; issue 26); "
                   "*_on_steel_m: how far past the rubber, m, 0 = never"});
  const Eigen::Index first_steel = static_cast<Eigen::Index>(table.columns.size());
  for (const std::string& name : SummaryPeakNames()) table.columns.push_back(name + "_on_steel");
  table.columns.push_back("hold_down_ring_on_steel_m");
  table.columns.push_back("guide_ring_on_steel_m");
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    table.values(r, 0) = rows[r].load_case_id;
    table.values(r, 1) = rows[r].speed_m_per_s;
    table.values(r, 2) = rows[r].entry_swing_phases;
    table.values(r, 3) = rows[r].WithinCurves() ? 1.0 : 0.0;
    for (std::size_t p = 0; p < rows[r].peaks.size(); ++p) {
      const Eigen::Index c = 4 + 5 * static_cast<Eigen::Index>(p);
      table.values(r, c) = rows[r].peaks[p].value;
      table.values(r, c + 1) = rows[r].peaks[p].t_s;
      table.values(r, c + 2) = rows[r].peaks[p].phase;
      table.values(r, c + 3) = rows[r].peaks[p].entry_phase_deg;
      table.values(r, c + 4) = rows[r].peaks[p].within_curves ? 1.0 : 0.0;
    }
    for (std::size_t t = 0; t < rows[r].beyond.size(); ++t) {
      table.values(r, first_beyond + 2 * static_cast<Eigen::Index>(t)) = rows[r].beyond[t].beyond_by;
      table.values(r, first_beyond + 2 * static_cast<Eigen::Index>(t) + 1) = rows[r].beyond[t].duration_s;
    }
    const Eigen::Index after_beyond = first_beyond + 2 * static_cast<Eigen::Index>(rows[r].beyond.size());
    table.values(r, after_beyond) = rows[r].hold_down_insert_depth_reached_m;
    table.values(r, after_beyond + 1) = rows[r].hold_down_insert_depth_computed_m;
    for (std::size_t p = 0; p < rows[r].peaks.size(); ++p)
      table.values(r, first_steel + static_cast<Eigen::Index>(p)) = rows[r].peaks[p].on_steel ? 1.0 : 0.0;
    const Eigen::Index after_steel = first_steel + static_cast<Eigen::Index>(rows[r].peaks.size());
    table.values(r, after_steel) = rows[r].hold_down_ring_on_steel_m;
    table.values(r, after_steel + 1) = rows[r].guide_ring_on_steel_m;
  }
  return table;
}

std::vector<std::string> PassagesBeyondCurves(const std::vector<SummaryRow>& rows) {
  std::vector<std::string> passages;
  for (const SummaryRow& row : rows) {
    if (row.WithinCurves()) continue;
    char name[64];
    std::snprintf(name, sizeof(name), "LC%d at %.2f m/s:", row.load_case_id, row.speed_m_per_s);
    std::string tables;
    for (std::size_t t = 0; t < row.beyond.size(); ++t)
      if (row.beyond[t].beyond_by > 0.0) tables += " " + SummaryTableNames()[t];
    passages.push_back(name + tables);
  }
  return passages;
}

std::vector<SummaryRow> ReadSummaryTable(const std::filesystem::path& summary_csv) {
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 1;
  options.required_columns = {"load_case_id", "speed_m_per_s"};
  for (const std::string& name : SummaryPeakNames()) options.required_columns.push_back(name);
  const SpringTable table = ReadSpringTable(summary_csv, options);
  std::vector<SummaryRow> rows;
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    SummaryRow row;
    row.load_case_id = static_cast<int>(table.values(r, table.ColumnIndex("load_case_id")));
    row.speed_m_per_s = table.values(r, table.ColumnIndex("speed_m_per_s"));
    // Tables written before the entry-swing envelope have neither column.
    const bool has_envelope = std::find(table.columns.begin(), table.columns.end(), "entry_swing_phases") !=
                              table.columns.end();
    if (has_envelope) row.entry_swing_phases = static_cast<int>(table.values(r, table.ColumnIndex("entry_swing_phases")));
    // Tables written before issue 27's validity columns have none (read as within).
    const bool has_validity = table.HasColumn(SummaryPeakNames().front() + "_within_curves");
    for (const std::string& name : SummaryPeakNames()) {
      row.peaks.push_back({table.values(r, table.ColumnIndex(name)), table.values(r, table.ColumnIndex(name + "_t_s")),
                           static_cast<int>(table.values(r, table.ColumnIndex(name + "_phase"))),
                           has_envelope ? table.values(r, table.ColumnIndex(name + "_entry_phase_deg")) : 0.0,
                           !has_validity || table.values(r, table.ColumnIndex(name + "_within_curves")) != 0.0,
                           table.HasColumn(name + "_on_steel") && table.values(r, table.ColumnIndex(name + "_on_steel")) != 0.0});
    }
    if (table.HasColumn("hold_down_ring_on_steel_m")) {
      row.hold_down_ring_on_steel_m = table.values(r, table.ColumnIndex("hold_down_ring_on_steel_m"));
      row.guide_ring_on_steel_m = table.values(r, table.ColumnIndex("guide_ring_on_steel_m"));
    }
    // Tables written before the coverage columns have none.
    const auto& names = SummaryTableNames();
    for (std::size_t t = 0; t < names.size(); ++t) {
      std::string column = BeyondColumn(names[t]);
      // Before issue 14's rings fixed to the wheel the hold-down ring's argument was phi (rad).
      if (!table.columns.empty() && std::find(table.columns.begin(), table.columns.end(), column) == table.columns.end() &&
          names[t] == "hold_down_ring")
        column = names[t] + "_beyond_rad";
      if (std::find(table.columns.begin(), table.columns.end(), column) == table.columns.end()) break;
      row.beyond[t] = {table.values(r, table.ColumnIndex(column)),
                       table.values(r, table.ColumnIndex(names[t] + "_beyond_time_s"))};
    }
    if (std::find(table.columns.begin(), table.columns.end(), "hold_down_insert_depth_reached_m") !=
        table.columns.end()) {
      row.hold_down_insert_depth_reached_m = table.values(r, table.ColumnIndex("hold_down_insert_depth_reached_m"));
      row.hold_down_insert_depth_computed_m = table.values(r, table.ColumnIndex("hold_down_insert_depth_computed_m"));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace simchair
