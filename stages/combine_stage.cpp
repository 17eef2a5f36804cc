#include "core/units.h"
#include "stages/combine_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "characteristics/hold_down_ring_moment.h"
#include "characteristics/series_spring.h"
#include "characteristics/steel_takeover.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/spring_table.h"
#include "core/table_provenance.h"
#include "stages/combine_parts.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/stage_inputs.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using namespace combine;
constexpr int kMinimumDepthRows = 41;

std::string RerunCommand(const char* command, const fs::path& source, const fs::path& table) {
  const fs::path dir = table.parent_path().empty() ? fs::path(".") : table.parent_path();
  return std::string("`simchair ") + command + " " + source.string() + " --out " + dir.string() + "`";
}

// An upstream table, refused when missing or stale.
SpringTable ReadUpstreamTable(const fs::path& file, const TableContract& contract, const std::string& expected_hash,
                              const fs::path& source) {
  const char* command = contract.stage().c_str();
  if (!fs::exists(file)) {
    throw InputError(file.string() + ": not found; run " + RerunCommand(command, source, file) + " first");
  }
  SpringTable table = ReadSpringTable(file, contract.ReadOptions());
  if (table.metadata.input_hash != expected_hash) {
    throw InputError(file.string() + ": stale (its input_hash is '" + table.metadata.input_hash +
                     "', the current installation gives '" + expected_hash + "'); rerun " +
                     RerunCommand(command, source, file));
  }
  return table;
}

// The guide ring's three effective tables (stages/table_contract.h), its
// picture and the deepest point of the curve at the load position.
struct GuideRingTables {
  SpringTable effective, grid, offsets;
  std::string script;
  SeriesSpring::Solution last;
  double position_deg = 0.0;
};

GuideRingTables GuideRingEffectiveTables(const CombineStageInputs& inputs, const CombineUpstream& upstream,
                                         const CombineInputs& tables,
                                         const SpringTable& k1_table, const SpringTable& cushion_table,
                                         const std::string& hash, const Log& log) {
  // Guide ring.
  const int feet = inputs.guide_ring_feet;  // at least 1: core/parameter_checks.cpp
  const K1Table k1(k1_table, tables.ring_k1.string());
  GuideRingTables t;
  const double position_deg = t.position_deg = HalfSegmentPosition_deg(inputs.guide_ring_position_rad, feet);
  const Eigen::Matrix2d k1_here = k1.At(position_deg);
  const CushionCurve cushion_curve = CushionAtOffsetZero(cushion_table, tables.guide_ring_cushion.string(), log);
  const CushionCharacteristic cushion(cushion_curve.depth_m, cushion_curve.F_res_N, cushion_curve.alpha_rad,
                                      tables.guide_ring_cushion.string() + " at offset 0");
  // Past the cushion's deepest computed depth, on the steel (k1 alone; series_spring.h).
  const SeriesSpring spring = SeriesSpring(k1_here, cushion).WithSteelPastRubber();
  std::vector<SeriesSpring> grid_springs;
  double arm_depth_max = spring.max_arm_depth_m(), deepest = arm_depth_max;
  for (Eigen::Index i = 0; i < k1.theta_deg().size(); ++i) {
    grid_springs.push_back(SeriesSpring(k1.At(k1.theta_deg()(i)), cushion).WithSteelPastRubber());
    arm_depth_max = std::min(arm_depth_max, grid_springs.back().max_arm_depth_m());
    deepest = std::max(deepest, grid_springs.back().max_arm_depth_m());
  }
  const Eigen::Index rubber_rows = std::max<Eigen::Index>(kMinimumDepthRows, cushion_curve.depth_m.size());
  const Eigen::VectorXd arm_depth =
      ArmDepthsWithSteel(rubber_rows, arm_depth_max, deepest, cushion_curve.depth_m.maxCoeff());

  SpringTable& effective = t.effective;
  const EffectiveCurve here = Combine(spring, arm_depth);
  effective = GuideRingEffectiveContract().TableOf(EffectiveColumnsByName("", {}, {here}));
  effective.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(effective.metadata);
  effective.metadata.entries.emplace_back("position_deg", std::to_string(position_deg));
  effective.metadata.entries.emplace_back("steel_from_depth_m", SteelFromDepths({spring.max_arm_depth_m()}));
  effective.metadata.entries.emplace_back("out_of_range", "linear_extension");
  effective.metadata.entries.emplace_back("out_of_range_note", "depth < 0 is no contact (zero force); past "
                                                               "steel_from_depth_m the rubber is locked and the force "
                                                               "rises with the steel ring k1 alone, a line that also "
                                                               "continues beyond the last depth");
  AddProvenance(upstream.guide_ring_made_for, &effective.metadata);

  SpringTable& grid = t.grid;
  std::vector<double> positions_deg;
  std::vector<EffectiveCurve> curves;
  for (Eigen::Index p = 0; p < k1.theta_deg().size(); ++p) {
    positions_deg.push_back(k1.theta_deg()(p));
    curves.push_back(Combine(grid_springs[static_cast<std::size_t>(p)], arm_depth));
  }
  grid = GuideRingEffectiveGridContract().TableOf(EffectiveColumnsByName("position_deg", positions_deg, curves));
  grid.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(grid.metadata);
  grid.metadata.entries.emplace_back("position", "load position from a foot, 0 .. 180/feet deg (mid-segment)");
  AddProvenance(upstream.guide_ring_made_for, &grid.metadata);

  // The same at the load position over every approach offset of the cushion
  // FE: the table simulate uses (docs/dynamics.md "Rings").
  t.offsets = EffectiveOverOffsets(k1_here, cushion_table, tables.guide_ring_cushion.string(), rubber_rows,
                                   position_deg, hash, upstream.guide_ring_made_for);

  t.script = GuideRingScript(cushion_curve, effective, position_deg, k1_here);
  t.last = here.points.back();
  return t;
}

// hold_down_ring.csv: the insert's force-depth curve and, at the nominal
// contact angle, the moment about +y0 (hold_down_ring_moment.h).
struct HoldDownRingTables {
  SpringTable table;
  HoldDownRingMoment moment;
};

HoldDownRingTables HoldDownRingTable(const CombineStageInputs& hd, const CombineUpstream& upstream,
                                     const CombineInputs& tables, const SpringTable& insert_table,
                                     const std::string& hash) {
  Eigen::VectorXd insert_force = insert_table.Column("force_N");
  const double force_scale = insert_force.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < insert_force.size(); ++i) {
    // FE round-off at first contact (a few parts per million of the peak) is no push.
    if (insert_force(i) < 0.0 && insert_force(i) > -1e-6 * force_scale) insert_force(i) = 0.0;
  }
  Eigen::VectorXd insert_depth = insert_table.Column("depth_m");
  if (insert_depth(0) == 0.0 && std::abs(insert_force(0)) <= 1e-6 * force_scale) insert_force(0) = 0.0;
  // Past the insert's deepest computed depth the rubber is locked and the
  // force rises with the ring's steel (characteristics/steel_takeover.h), out
  // to as far again as the rubber went (the same line continues beyond).
  const RubberCurveOnSteel on_steel =
      ContinueOnSteel(insert_depth, insert_force, hd.steel_stiffness_N_per_m, insert_depth.maxCoeff(), 8,
                      tables.hold_down_insert.string() + " with hold_down_ring.steel_stiffness");
  const HoldDownRingMoment moment = HoldDownRingMomentFromInsert(
      on_steel.depth_m, on_steel.force_N, hd.lever_m, hd.contact_angle_rad, tables.hold_down_insert.string());
  SpringTable hold_down = HoldDownRingContract().TableOf(
      {{"phi_rad", moment.phi_rad}, {"M_Nm", moment.M_Nm}, {"depth_m", moment.depth_m}, {"force_N", moment.force_N}});
  hold_down.metadata = NewTableMetadata("simchair combine", hash);
  auto& m = hold_down.metadata.entries;
  m.emplace_back("quantity", "moment about +y0 of the hold-down ring on the carrier (paper Figs. 7-9); positive, "
                             "it pushes phi back up");
  m.emplace_back("note", "steel of the hold-down ring taken as rigid under the rubber (paper: only the rubber's "
                         "stiffness); past steel_from_depth_m the rubber is locked and the force rises with "
                         "hold_down_ring.steel_stiffness (on the steel)");
  char steel[160];
  std::snprintf(steel, sizeof steel, "%.10g", on_steel.steel_from_depth_m);
  m.emplace_back("steel_from_depth_m", steel);
  std::snprintf(steel, sizeof steel, "%.10g", on_steel.stiffness_past_N_per_m);
  m.emplace_back("steel_stiffness_N_per_m", steel);
  m.emplace_back("conversion", "depth = lever (contact_angle - phi), M = lever force; lever " +
                                   std::to_string(hd.lever_m) + " m, contact angle " +
                                   std::to_string(hd.contact_angle_rad) + " rad");
  m.emplace_back("out_of_range", "linear_extension");
  m.emplace_back("out_of_range_note", "phi above the contact angle is no contact (M = 0); below the deepest "
                                      "penetration the steel's line continues");
  AddProvenance(upstream.hold_down_made_for, &hold_down.metadata);

  return {hold_down, moment};
}

}  // namespace

CombineInputs CombineInputs::InDirectory(const fs::path& dir) {
  return {dir / GuideRingK1Contract().file, dir / HoldDownInsertContract().file, dir / GuideRingCushionContract().file};
}

const StageDescriptor& CombineStage() {
  // The load position between two feet; the hold-down table's phi column is
  // the insert's depth at the nominal contact angle, which the insert's place,
  // the head's lever and the path of A give (core/ring_placement.h).
  static const StageDescriptor stage = WithTasks(WithInputs<CombineStageInputs>({
      "combine",
      "series-spring-2",  // 2: issue 26, the curves continued on the steel
      {"guide_ring.position_deg", "guide_ring.steel.feet", "hold_down_ring.lever", "hold_down_ring.insert_radius",
       "hold_down_ring.insert_height", "hold_down_ring.insert_normal_deg", "hold_down_ring.steel_stiffness",
       "grip.joint_c", "bull_wheel.rope_radius", "bull_wheel.entry.lift"},
      {},
      {&RingStage(), &RubberStage()},
      {&GuideRingEffectiveContract(), &GuideRingEffectiveGridContract(), &GuideRingEffectiveOffsetsContract(),
       &HoldDownRingContract()}}), &CombineStageTasks);
  return stage;
}

CombineUpstream CombineUpstream::From(const Installation& installation) {
  return {RingStageInputHash(installation), RubberStageInputHash(installation),
          HoldDownTableProvenance(installation), GuideRingTableProvenance(installation)};
}

std::string CombineStageInputHash(const CombineStageInputs& inputs, const CombineUpstream& upstream,
                                  const CombineInputs& tables) {
  StageInputs run;
  run.tables = {tables.ring_k1, tables.hold_down_insert, tables.guide_ring_cushion};
  return InputHashOf(CombineStage(), {upstream.ring_hash, upstream.rubber_hash}, CanonicalText(inputs), run);
}

std::string CombineStageInputHash(const Installation& installation, const CombineInputs& tables) {
  return CombineStageInputHash(CombineStageInputs::From(installation), CombineUpstream::From(installation), tables);
}

void RunCombineStage(const Installation& installation, const CombineInputs& tables, const fs::path& out_dir,
                     const Log& log) {
  RunCombineStage(CombineStageInputs::From(installation), CombineUpstream::From(installation), tables, out_dir, log);
}

void RunCombineStage(const CombineStageInputs& inputs, const CombineUpstream& upstream, const CombineInputs& tables,
                     const fs::path& out_dir, const Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const std::string hash = CombineStageInputHash(inputs, upstream, tables);
  const std::string& ring_hash = upstream.ring_hash;
  const std::string& rubber_hash = upstream.rubber_hash;

  const SpringTable k1_table = ReadUpstreamTable(tables.ring_k1, GuideRingK1Contract(), ring_hash, inputs.source);
  const SpringTable insert_table =
      ReadUpstreamTable(tables.hold_down_insert, HoldDownInsertContract(), rubber_hash, inputs.source);
  const SpringTable cushion_table =
      ReadUpstreamTable(tables.guide_ring_cushion, GuideRingCushionContract(), rubber_hash, inputs.source);

  const GuideRingTables guide = GuideRingEffectiveTables(inputs, upstream, tables, k1_table, cushion_table, hash, log);
  const SpringTable& effective = guide.effective;
  const SpringTable& grid = guide.grid;
  const SpringTable& offsets = guide.offsets;
  const double position_deg = guide.position_deg;
  const HoldDownRingTables hold_down_ring = HoldDownRingTable(inputs, upstream, tables, insert_table, hash);
  const SpringTable& hold_down = hold_down_ring.table;
  const HoldDownRingMoment& moment = hold_down_ring.moment;
  const CombineStageInputs& hd = inputs;
  for (const SpringTable* t : std::initializer_list<const SpringTable*>{&effective, &grid, &offsets, &hold_down}) {
    if (!t->values.allFinite()) throw SolverError("combine: a result is not finite");
  }
  const std::string hold_down_script = HoldDownScript(moment, hd.lever_m, hd.contact_angle_rad);

  const std::pair<const TableContract*, const SpringTable*> written[] = {
      {&GuideRingEffectiveContract(), &effective},
      {&GuideRingEffectiveGridContract(), &grid},
      {&GuideRingEffectiveOffsetsContract(), &offsets},
      {&HoldDownRingContract(), &hold_down}};
  for (const auto& [contract, table] : written) contract->CheckWritten(*table);
  for (const auto& [contract, table] : written) WriteSpringTable(out_dir / contract->file, *table);
  RenderSvgPlots({{out_dir / "guide_ring_effective.svg", guide.script},
                  {out_dir / "hold_down_ring.svg", hold_down_script, "1000,450"}},
                 log);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SeriesSpring::Solution& last = guide.last;
  char line[500];
  std::snprintf(line, sizeof line,
                "combine: guide ring at %.3g deg from a foot: arm depth %.4g mm -> rubber %.4g mm, ring %.4g mm, "
                "F_res %.4g kN; hold-down ring down to phi %.4g deg, M %.4g kN m (%.3f s)",
                position_deg, last.arm_depth_m * 1e3, last.rubber_depth_m * 1e3, -last.u_ring_m(0) * 1e3,
                last.F_res_N() / 1e3, moment.phi_rad(0) / kDegree, moment.M_Nm(0) / 1e3, seconds);
  log.Info(line);
}

}  // namespace simchair
