#include "stages/table_contract.h"

#include <algorithm>
#include <stdexcept>

#include "dynamics/section_stress_history.h"
#include "stages/all_stages.h"

namespace simchair {
namespace {

// The effective guide-ring characteristic (stages/combine_stage.h), after
// its grid column.
std::vector<std::string> EffectiveColumns(const std::string& grid_column) {
  std::vector<std::string> c = {"depth_m", "F_res_N", "alpha_deg", "F_h_N", "F_v_N",
                                "rubber_depth_m", "ring_u_r_m", "ring_u_z_m"};
  if (!grid_column.empty()) c.insert(c.begin(), grid_column);
  return c;
}

std::vector<std::string> K1Columns() {
  std::vector<std::string> c = {"theta_deg", "k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m"};
  const char* rzt = "rzt";  // radial outward, vertical up, tangential (increasing theta)
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c.push_back(std::string("k3_") + rzt[a] + rzt[b] + "_N_per_m");
  return c;
}

}  // namespace

const std::string& TableContract::stage() const { return writer().name; }

std::string TableContract::Described() const {
  std::string text = file + " (";
  for (std::size_t i = 0; i < columns.size(); ++i) text += (i ? ", " : "") + columns[i];
  return text + ")";
}

std::filesystem::path TableContract::InRun(const std::filesystem::path& out_dir) const {
  return out_dir / stage() / file;
}

TableReadOptions TableContract::ReadOptions() const {
  TableReadOptions options;
  options.required_columns = required;
  options.layout = layout;
  options.minimum_rows = minimum_rows;
  return options;
}

void TableContract::CheckWritten(const SpringTable& table) const {
  const bool leading = table.columns.size() >= columns.size() &&
                       std::equal(columns.begin(), columns.end(), table.columns.begin());
  if (!leading || (!more_columns && table.columns.size() != columns.size()))
    throw std::logic_error(file + ": written with other columns than its contract (stages/table_contract.h)");
}

SpringTable TableContract::TableOf(const NamedColumns& named_columns, const NamedColumns& more) const {
  if (!more.empty() && !more_columns) throw std::logic_error(file + ": more columns than its contract has");
  if (named_columns.size() != columns.size())
    throw std::logic_error(file + ": " + std::to_string(named_columns.size()) + " columns given, the contract has " +
                           std::to_string(columns.size()));
  SpringTable table;
  table.columns = columns;
  for (const auto& [name, values] : more) table.columns.push_back(name);
  const Eigen::Index rows = named_columns.empty() ? 0 : named_columns.front().second.size();
  table.values.resize(rows, static_cast<Eigen::Index>(table.columns.size()));
  std::vector<bool> given(columns.size(), false);
  for (const auto& [name, values] : named_columns) {
    const auto at = std::find(columns.begin(), columns.end(), name);
    if (at == columns.end()) throw std::logic_error(file + ": no column " + name + " in its contract");
    const std::size_t j = static_cast<std::size_t>(at - columns.begin());
    if (given[j]) throw std::logic_error(file + ": column " + name + " given twice");
    if (values.size() != rows) throw std::logic_error(file + ": column " + name + " of another length");
    given[j] = true;
    table.values.col(static_cast<Eigen::Index>(j)) = values;
  }
  for (std::size_t k = 0; k < more.size(); ++k) {
    const auto& [name, values] = more[k];
    if (std::count(table.columns.begin(), table.columns.end(), name) != 1)
      throw std::logic_error(file + ": column " + name + " given twice");
    if (values.size() != rows) throw std::logic_error(file + ": column " + name + " of another length");
    table.values.col(static_cast<Eigen::Index>(columns.size() + k)) = values;
  }
  return table;
}

const TableContract& GuideRingK1Contract() {
  static const TableContract c{"guide_ring_k1.csv", &RingStage, K1Columns(),
                               {"theta_deg", "k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m"},
                               TableLayout::kCurve};
  return c;
}

const TableContract& HoldDownInsertContract() {
  static const TableContract c{"hold_down_insert.csv", &RubberStage, {"depth_m", "force_N", "contact_width_m"},
                               {"depth_m", "force_N"}, TableLayout::kCurve};
  return c;
}

const TableContract& GuideRingCushionContract() {
  static const TableContract c{"guide_ring_cushion.csv", &RubberStage,
                               {"offset_m", "depth_m", "F_h_N", "F_v_N", "F_res_N", "alpha_deg", "contact_width_m"},
                               {"offset_m", "depth_m", "F_h_N", "F_v_N", "F_res_N", "alpha_deg"},
                               TableLayout::kGrid};
  return c;
}

const TableContract& LinerMomentContract() {
  static const TableContract c{"liner_moment.csv", &FitLinerStage, {"phi_rad", "M_Nm", "M_lo_Nm", "M_hi_Nm"},
                               {"phi_rad", "M_Nm"}, TableLayout::kCurve};
  return c;
}

const TableContract& GuideRingEffectiveContract() {
  static const TableContract c{"guide_ring_effective.csv", &CombineStage, EffectiveColumns(""),
                               {"depth_m", "F_h_N", "F_v_N"}, TableLayout::kCurve};
  return c;
}

const TableContract& GuideRingEffectiveGridContract() {
  static const TableContract c{"guide_ring_effective_grid.csv", &CombineStage, EffectiveColumns("position_deg"),
                               {"position_deg", "depth_m", "F_h_N", "F_v_N"}, TableLayout::kGrid};
  return c;
}

const TableContract& GuideRingEffectiveOffsetsContract() {
  static const TableContract c{"guide_ring_effective_offsets.csv", &CombineStage, EffectiveColumns("offset_m"),
                               {"offset_m", "depth_m", "F_h_N", "F_v_N"}, TableLayout::kGrid};
  return c;
}

const TableContract& HoldDownRingContract() {
  static const TableContract c{"hold_down_ring.csv", &CombineStage, {"phi_rad", "M_Nm", "depth_m", "force_N"},
                               {"phi_rad", "M_Nm"}, TableLayout::kCurve};
  return c;
}

const TableContract& SectionCyclesContract() {
  static const TableContract c{kSectionCyclesFile, &SimulateStage, {"point_index", "range_MPa", "mean_MPa", "count_cycles"},
                               {"point_index", "range_MPa", "mean_MPa", "count_cycles"}, TableLayout::kFree,
                               /*more_columns=*/false, /*minimum_rows=*/0};
  return c;
}

const TableContract& SpectrumDamageContract() {
  static const TableContract c{"damage.csv", &FatigueStage,
                               {"load_case_id", "speed_m_per_s", "share", "passages_per_year", "damage_per_passage",
                                "damage_per_year", "damage_fraction", "max_range_MPa"},
                               {"load_case_id", "speed_m_per_s", "damage_fraction"}, TableLayout::kFree,
                               /*more_columns=*/false, /*minimum_rows=*/1};
  return c;
}

const TableContract& PassageDamageContract() {
  static const TableContract c{"passage_damage.csv", &FatigueStage, {"load_case_id", "speed_m_per_s", "damage_per_passage"},
                               {"load_case_id", "speed_m_per_s", "damage_per_passage"}, TableLayout::kFree,
                               /*more_columns=*/true, /*minimum_rows=*/0};
  return c;
}

}  // namespace simchair
