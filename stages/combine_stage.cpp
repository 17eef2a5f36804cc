#include "core/units.h"
#include "stages/combine_stage.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>
#include <numbers>
#include <sstream>

#include "characteristics/hold_down_ring_moment.h"
#include "characteristics/series_spring.h"
#include "core/content_hash.h"
#include "core/table_provenance.h"
#include "core/error.h"
#include "core/gnuplot.h"
#include "core/interpolation.h"
#include "core/spring_table.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/table_contract.h"
#include "simchair/version.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
constexpr int kMinimumDepthRows = 41;

std::string RerunCommand(const char* command, const Installation& installation, const fs::path& table) {
  const fs::path dir = table.parent_path().empty() ? fs::path(".") : table.parent_path();
  return std::string("`simchair ") + command + " " + installation.source.string() + " --out " + dir.string() + "`";
}

// An upstream table, refused when missing or stale.
SpringTable ReadUpstreamTable(const fs::path& file, const TableContract& contract, const std::string& expected_hash,
                              const Installation& installation) {
  const char* command = contract.stage.c_str();
  if (!fs::exists(file)) {
    throw InputError(file.string() + ": not found; run " + RerunCommand(command, installation, file) + " first");
  }
  SpringTable table = ReadSpringTable(file, contract.ReadOptions());
  if (table.metadata.input_hash != expected_hash) {
    throw InputError(file.string() + ": stale (its input_hash is '" + table.metadata.input_hash +
                     "', the current installation gives '" + expected_hash + "'); rerun " +
                     RerunCommand(command, installation, file));
  }
  return table;
}

// Load position reduced to a half segment, by the ring's symmetry between feet.
double HalfSegmentPosition_deg(double position_rad, int feet) {
  const double segment = 360.0 / feet;
  double theta = std::fmod(position_rad / kDegree, segment);
  if (theta < 0.0) theta += segment;
  return theta > 0.5 * segment ? segment - theta : theta;
}

class K1Table {
 public:
  K1Table(const SpringTable& table, const std::string& name) : theta_deg_(table.Column("theta_deg")) {
    const char* columns[4] = {"k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m"};
    for (int c = 0; c < 4; ++c) {
      curves_.emplace_back(theta_deg_, table.Column(columns[c]), Interpolation::kMonotoneCubic, OutOfRange::kError,
                           name + ": " + columns[c] + "(theta_deg)");
    }
  }
  // A position within rounding of the table's ends (180/feet deg written from
  // radians, e.g. 11.249999999999998 for 16 feet) is the end itself; anything
  // further out is still a range error.
  Eigen::Matrix2d At(double theta_deg) const {
    const double first = theta_deg_(0), last = theta_deg_(theta_deg_.size() - 1);
    const double rounding = 1e-9 * std::max(1.0, last - first);
    if (theta_deg < first && theta_deg > first - rounding) theta_deg = first;
    if (theta_deg > last && theta_deg < last + rounding) theta_deg = last;
    Eigen::Matrix2d k;
    k << curves_[0].Value(theta_deg), curves_[1].Value(theta_deg), curves_[2].Value(theta_deg),
        curves_[3].Value(theta_deg);
    return k;
  }
  const Eigen::VectorXd& theta_deg() const { return theta_deg_; }

 private:
  Eigen::VectorXd theta_deg_;
  std::vector<TabulatedCurve> curves_;
};

struct CushionCurve {
  Eigen::VectorXd depth_m, F_h_N, F_v_N, F_res_N, alpha_rad;
};

// The cushion at approach offset 0: the block of offset 0, or linear in the
// offset between the two blocks around it.
CushionCurve CushionAtOffsetZero(const SpringTable& table, const std::string& name, const Log& log) {
  const Eigen::VectorXd offset = table.Column("offset_m"), depth = table.Column("depth_m");
  const Eigen::VectorXd F_h = table.Column("F_h_N"), F_v = table.Column("F_v_N");
  const Eigen::VectorXd F_res = table.Column("F_res_N"), alpha = table.Column("alpha_deg");
  Eigen::Index rows_per_block = 1;
  while (rows_per_block < offset.size() && offset(rows_per_block) == offset(0)) ++rows_per_block;
  const Eigen::Index blocks = offset.size() / rows_per_block;
  Eigen::Index lo = -1, hi = -1;
  for (Eigen::Index b = 0; b < blocks; ++b) {
    const double o = offset(b * rows_per_block);
    if (o <= 0.0) lo = b;
    if (o >= 0.0 && hi < 0) hi = b;
  }
  if (lo < 0 || hi < 0) {
    throw InputError(name + ": approach offsets " + std::to_string(offset(0)) + " .. " +
                     std::to_string(offset(offset.size() - 1)) +
                     " m do not include 0 (the arm meeting the tube centre); add 0 to "
                     "guide_ring.cushion.approach_offsets and rerun `simchair rubber`");
  }
  const double o_lo = offset(lo * rows_per_block), o_hi = offset(hi * rows_per_block);
  const double w = hi == lo ? 0.0 : (0.0 - o_lo) / (o_hi - o_lo);
  CushionCurve c;
  c.depth_m = depth.segment(lo * rows_per_block, rows_per_block);
  c.F_h_N = (1.0 - w) * F_h.segment(lo * rows_per_block, rows_per_block) + w * F_h.segment(hi * rows_per_block, rows_per_block);
  c.F_v_N = (1.0 - w) * F_v.segment(lo * rows_per_block, rows_per_block) + w * F_v.segment(hi * rows_per_block, rows_per_block);
  c.F_res_N.resize(rows_per_block);
  c.alpha_rad.resize(rows_per_block);
  double scale = 0.0;
  for (Eigen::Index i = 0; i < rows_per_block; ++i) scale = std::max(scale, F_res(lo * rows_per_block + i));
  for (Eigen::Index i = 0; i < rows_per_block; ++i) {
    if (hi == lo) {
      // The direction from the table's alpha; F_h, F_v must agree with it.
      const Eigen::Index r = lo * rows_per_block + i;
      c.F_res_N(i) = F_res(r);
      c.alpha_rad(i) = alpha(r) * kDegree;
      const double dh = F_res(r) * std::sin(c.alpha_rad(i)) - F_h(r), dv = F_res(r) * std::cos(c.alpha_rad(i)) - F_v(r);
      if (std::hypot(dh, dv) > 1e-6 * scale + 1e-9) {
        log.Warning(name + ": row " + std::to_string(r + 1) + ": F_res and alpha_deg disagree with F_h, F_v by " +
                    std::to_string(std::hypot(dh, dv)) + " N; the direction of alpha is used");
      }
    } else {
      c.F_res_N(i) = std::hypot(c.F_h_N(i), c.F_v_N(i));
      c.alpha_rad(i) = c.F_res_N(i) > 0.0 ? std::atan2(c.F_h_N(i), c.F_v_N(i)) : 0.5 * std::numbers::pi;
    }
  }
  return c;
}

// Every approach offset's block of the cushion table, as it is (direction from
// the table's alpha).
std::vector<std::pair<double, CushionCurve>> CushionBlocks(const SpringTable& table) {
  const Eigen::VectorXd offset = table.Column("offset_m"), depth = table.Column("depth_m");
  const Eigen::VectorXd F_h = table.Column("F_h_N"), F_v = table.Column("F_v_N");
  const Eigen::VectorXd F_res = table.Column("F_res_N"), alpha = table.Column("alpha_deg");
  Eigen::Index rows_per_block = 1;
  while (rows_per_block < offset.size() && offset(rows_per_block) == offset(0)) ++rows_per_block;
  std::vector<std::pair<double, CushionCurve>> blocks;
  for (Eigen::Index r0 = 0; r0 + rows_per_block <= offset.size(); r0 += rows_per_block) {
    CushionCurve c;
    c.depth_m = depth.segment(r0, rows_per_block);
    c.F_h_N = F_h.segment(r0, rows_per_block);
    c.F_v_N = F_v.segment(r0, rows_per_block);
    c.F_res_N = F_res.segment(r0, rows_per_block);
    c.alpha_rad = alpha.segment(r0, rows_per_block) * kDegree;
    blocks.emplace_back(offset(r0), c);
  }
  return blocks;
}

struct EffectiveCurve {
  std::vector<SeriesSpring::Solution> points;
};

EffectiveCurve Combine(const SeriesSpring& spring, const Eigen::VectorXd& arm_depth_m) {
  EffectiveCurve curve;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < arm_depth_m.size(); ++i) {
    curve.points.push_back(spring.Solve(arm_depth_m(i), u));  // continuation: start from the previous depth
    u = curve.points.back().u_ring_m;
  }
  return curve;
}

Eigen::RowVectorXd EffectiveRow(const SeriesSpring::Solution& s) {
  const double alpha_deg = s.F_res_N() > 0.0 ? s.alpha_rad() / kDegree : 90.0;
  Eigen::RowVectorXd row(8);
  row << s.arm_depth_m, s.F_res_N(), alpha_deg, s.F_arm_N(0), s.F_arm_N(1), s.rubber_depth_m, s.u_ring_m(0),
      s.u_ring_m(1);
  return row;
}

void AddGuideRingMetadata(TableMetadata& metadata) {
  auto& m = metadata.entries;
  m.emplace_back("quantity", "guide ring: steel ring k1 in series with the rubber cushion (paper Figs. 10, 13)");
  m.emplace_back("depth", "displacement of the hanger arm into the unloaded cushion surface, horizontal towards "
                          "the wheel axis, approach offset 0");
  m.emplace_back("forces", "of the cushion on the hanger arm: F_h positive outward, F_v positive up; alpha = "
                           "atan2(F_h, F_v) from the vertical");
  m.emplace_back("ring_u", "displacement of the steel ring at the load point (r outward, z up); the vertical "
                           "relative movement of arm and ring is taken as sliding");
}

std::string GuideRingScript(const SeriesSpring& spring, const CushionCurve& cushion, const SpringTable& effective,
                            double position_deg, const Eigen::Matrix2d& k1) {
  std::vector<std::vector<double>> eff, rubber, ring;
  for (Eigen::Index i = 0; i < effective.values.rows(); ++i) {
    eff.push_back({effective.values(i, 0) * 1e3, effective.values(i, 1) / 1e3, effective.values(i, 3) / 1e3,
                   effective.values(i, 4) / 1e3, effective.values(i, 2)});
  }
  for (Eigen::Index i = 0; i < cushion.depth_m.size(); ++i) {
    rubber.push_back({cushion.depth_m(i) * 1e3, cushion.F_res_N(i) / 1e3, cushion.alpha_rad(i) / kDegree});
  }
  // The steel ring alone along the approach, its vertical free: F = D / (k1^-1)_rr.
  // Drawn up to the largest force of the plot, so that it does not set the scale.
  const double radial_compliance = k1.inverse()(0, 0);
  const double F_max = std::max(cushion.F_res_N.maxCoeff(), effective.values.col(1).maxCoeff());
  ring.push_back({0.0, 0.0});
  ring.push_back({F_max * radial_compliance * 1e3, F_max / 1e3});
  (void)spring;
  std::ostringstream s;
  s << GnuplotDataBlock("eff", eff, 10) << GnuplotDataBlock("rubber", rubber, 10) << GnuplotDataBlock("ring", ring, 10);
  s << "set title 'Guide ring: steel ring k1 in series with the rubber cushion at " << position_deg
    << " deg from a foot (paper Figs. 10, 13)'\n"
    << "set xlabel 'depth [mm] (arm into the unloaded cushion; rubber: its own compression)'\n"
    << "set ylabel 'force on the hanger arm [kN]'\nset y2label 'alpha from the vertical [deg]'\n"
    << "set termoption noenhanced\nset ytics nomirror\nset y2tics 30\nset y2range [0:180]\nset grid\n"
    << "set key top left\n"
    << "plot $eff using 1:2 with lines lw 3 lc rgb '#a00000' title 'F_res, series (effective)', "
    << "$eff using 1:3 with lines dt 2 lc rgb '#a00000' title 'F_h, series', "
    << "$eff using 1:4 with lines dt 3 lc rgb '#a00000' title 'F_v, series', "
    << "$rubber using 1:2 with lines lw 2 lc rgb '#0060a0' title 'F_res, rubber cushion alone', "
    << "$ring using 1:2 with lines lw 2 lc rgb '#606060' title 'steel ring alone (k1, vertical free)', "
    << "$eff using 1:5 axes x1y2 with lines dt 4 lc rgb '#a00000' title 'alpha, series', "
    << "$rubber using 1:3 axes x1y2 with lines dt 4 lc rgb '#0060a0' title 'alpha, rubber'\n";
  return s.str();
}

std::string HoldDownScript(const HoldDownRingMoment& m, double lever_m, double contact_angle_rad) {
  std::vector<std::vector<double>> rows;
  for (Eigen::Index i = 0; i < m.phi_rad.size(); ++i) {
    rows.push_back({m.depth_m(i) * 1e3, m.force_N(i) / 1e3, m.phi_rad(i) / kDegree, m.M_Nm(i) / 1e3});
  }
  std::ostringstream s;
  s << GnuplotDataBlock("hd", rows, 10) << "set termoption noenhanced\nset multiplot layout 1,2 title 'Hold-down ring (paper Fig. 9): rubber insert "
    << "and its moment on the carrier; steel taken as rigid'\n"
    << "set grid\nset key top left\n"
    << "set xlabel 'insert depth [mm]'\nset ylabel 'insert force [kN]'\n"
    << "plot $hd using 1:2 with linespoints pt 7 ps 0.5 lw 2 title 'rubber insert (FE)'\n"
    << "set xlabel 'side swing phi [deg] (contact at " << contact_angle_rad / kDegree << " deg)'\n"
    << "set ylabel 'moment about y0 on the carrier [kN m]'\n"
    << "plot $hd using 3:4 with linespoints pt 7 ps 0.5 lw 2 lc rgb '#a00000' title 'M = lever F, lever "
    << lever_m << " m'\nunset multiplot\n";
  return s.str();
}

// The effective characteristic at the load position for every approach offset
// of the cushion table: offset_m, then the columns of guide_ring_effective.csv,
// the same arm depths in every block (up to the shallowest block's limit).
SpringTable EffectiveOverOffsets(const Eigen::Matrix2d& k1, const SpringTable& cushion_table, const std::string& name,
                                 Eigen::Index rows, double position_deg, const std::string& hash,
                                 const Installation& installation) {
  std::vector<double> offsets;
  std::vector<SeriesSpring> springs;
  double depth_max = std::numeric_limits<double>::infinity();
  for (const auto& [offset, curve] : CushionBlocks(cushion_table)) {
    offsets.push_back(offset);
    springs.emplace_back(k1, CushionCharacteristic(curve.depth_m, curve.F_res_N, curve.alpha_rad,
                                                   name + " at offset " + std::to_string(offset) + " m"));
    depth_max = std::min(depth_max, springs.back().max_arm_depth_m());
  }
  const Eigen::VectorXd arm_depth = Eigen::VectorXd::LinSpaced(rows, 0.0, depth_max);
  SpringTable table;
  table.columns = GuideRingEffectiveOffsetsContract().columns;
  const Eigen::Index blocks = static_cast<Eigen::Index>(offsets.size());
  table.values.resize(rows * blocks, static_cast<Eigen::Index>(table.columns.size()));
  for (Eigen::Index b = 0; b < blocks; ++b) {
    const EffectiveCurve curve = Combine(springs[static_cast<std::size_t>(b)], arm_depth);
    for (Eigen::Index i = 0; i < rows; ++i) {
      table.values(b * rows + i, 0) = offsets[static_cast<std::size_t>(b)];
      table.values.block(b * rows + i, 1, 1, 8) = EffectiveRow(curve.points[static_cast<std::size_t>(i)]);
    }
  }
  table.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(table.metadata);
  table.metadata.entries.emplace_back("offset", "approach height of the arm's contact point over the tube centre "
                                                "(the cushion FE's approach_offsets); depth at each offset from the "
                                                "unloaded cushion surface at that height");
  table.metadata.entries.emplace_back("position_deg", std::to_string(position_deg));
  table.metadata.entries.emplace_back("out_of_range", "linear_extension");
  table.metadata.entries.emplace_back("out_of_range_note", "depth < 0 is no contact (zero force); beyond the last "
                                                           "depth or the end offsets the end slopes continue");
  AddProvenance(GuideRingTableProvenance(installation), &table.metadata);
  return table;
}

}  // namespace

CombineInputs CombineInputs::InDirectory(const fs::path& dir) {
  return {dir / GuideRingK1Contract().file, dir / HoldDownInsertContract().file, dir / GuideRingCushionContract().file};
}

std::string CombineStageInputHash(const Installation& installation, const CombineInputs& inputs) {
  ContentHash h;
  h.Add("simchair combine").Add(kVersion);
  h.Add(RingStageInputHash(installation)).Add(RubberStageInputHash(installation));
  h.Add(installation.hold_down_ring.lever_m).Add(installation.hold_down_ring.contact_angle_rad);
  h.Add(installation.guide_ring.position_rad).Add(static_cast<double>(installation.guide_ring.steel.feet));
  for (const fs::path& file : {inputs.ring_k1, inputs.hold_down_insert, inputs.guide_ring_cushion}) {
    if (fs::exists(file)) {
      h.AddFile(file);
    } else {
      h.Add("absent:" + file.filename().string());
    }
  }
  return h.Hex();
}

void RunCombineStage(const Installation& installation, const CombineInputs& inputs, const fs::path& out_dir,
                     const Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const std::string hash = CombineStageInputHash(installation, inputs);
  const std::string ring_hash = RingStageInputHash(installation);
  const std::string rubber_hash = RubberStageInputHash(installation);

  const SpringTable k1_table = ReadUpstreamTable(inputs.ring_k1, GuideRingK1Contract(), ring_hash, installation);
  const SpringTable insert_table =
      ReadUpstreamTable(inputs.hold_down_insert, HoldDownInsertContract(), rubber_hash, installation);
  const SpringTable cushion_table =
      ReadUpstreamTable(inputs.guide_ring_cushion, GuideRingCushionContract(), rubber_hash, installation);

  // Guide ring.
  const int feet = installation.guide_ring.steel.feet;
  if (feet < 1) throw InputError("guide_ring.steel.feet = " + std::to_string(feet) + "; expected at least 1");
  const K1Table k1(k1_table, inputs.ring_k1.string());
  const double position_deg = HalfSegmentPosition_deg(installation.guide_ring.position_rad, feet);
  const Eigen::Matrix2d k1_here = k1.At(position_deg);
  const CushionCurve cushion_curve = CushionAtOffsetZero(cushion_table, inputs.guide_ring_cushion.string(), log);
  const CushionCharacteristic cushion(cushion_curve.depth_m, cushion_curve.F_res_N, cushion_curve.alpha_rad,
                                      inputs.guide_ring_cushion.string() + " at offset 0");
  const SeriesSpring spring(k1_here, cushion);
  std::vector<SeriesSpring> grid_springs;
  double arm_depth_max = spring.max_arm_depth_m();
  for (Eigen::Index i = 0; i < k1.theta_deg().size(); ++i) {
    grid_springs.emplace_back(k1.At(k1.theta_deg()(i)), cushion);
    arm_depth_max = std::min(arm_depth_max, grid_springs.back().max_arm_depth_m());
  }
  const Eigen::Index rows = std::max<Eigen::Index>(kMinimumDepthRows, cushion_curve.depth_m.size());
  const Eigen::VectorXd arm_depth = Eigen::VectorXd::LinSpaced(rows, 0.0, arm_depth_max);

  SpringTable effective;
  effective.columns = GuideRingEffectiveContract().columns;
  effective.values.resize(rows, static_cast<Eigen::Index>(effective.columns.size()));
  const EffectiveCurve here = Combine(spring, arm_depth);
  for (Eigen::Index i = 0; i < rows; ++i) effective.values.row(i) = EffectiveRow(here.points[i]);
  effective.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(effective.metadata);
  effective.metadata.entries.emplace_back("position_deg", std::to_string(position_deg));
  effective.metadata.entries.emplace_back("out_of_range", "linear_extension");
  effective.metadata.entries.emplace_back("out_of_range_note", "depth < 0 is no contact (zero force); beyond the "
                                                               "last depth the curve continues with its end slope");
  AddProvenance(GuideRingTableProvenance(installation), &effective.metadata);

  SpringTable grid;
  grid.columns = GuideRingEffectiveGridContract().columns;
  grid.values.resize(rows * k1.theta_deg().size(), static_cast<Eigen::Index>(grid.columns.size()));
  for (Eigen::Index p = 0; p < k1.theta_deg().size(); ++p) {
    const EffectiveCurve curve = Combine(grid_springs[static_cast<std::size_t>(p)], arm_depth);
    for (Eigen::Index i = 0; i < rows; ++i) {
      grid.values(p * rows + i, 0) = k1.theta_deg()(p);
      grid.values.block(p * rows + i, 1, 1, 8) = EffectiveRow(curve.points[i]);
    }
  }
  grid.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(grid.metadata);
  grid.metadata.entries.emplace_back("position", "load position from a foot, 0 .. 180/feet deg (mid-segment)");
  AddProvenance(GuideRingTableProvenance(installation), &grid.metadata);

  // The same at the load position over every approach offset of the cushion
  // FE: the table simulate uses (docs/dynamics.md "Rings").
  const SpringTable offsets = EffectiveOverOffsets(k1_here, cushion_table, inputs.guide_ring_cushion.string(), rows,
                                                   position_deg, hash, installation);

  // Hold-down ring.
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  Eigen::VectorXd insert_force = insert_table.Column("force_N");
  const double force_scale = insert_force.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < insert_force.size(); ++i) {
    // FE round-off at first contact (a few parts per million of the peak) is no push.
    if (insert_force(i) < 0.0 && insert_force(i) > -1e-6 * force_scale) insert_force(i) = 0.0;
  }
  Eigen::VectorXd insert_depth = insert_table.Column("depth_m");
  if (insert_depth(0) == 0.0 && std::abs(insert_force(0)) <= 1e-6 * force_scale) insert_force(0) = 0.0;
  const HoldDownRingMoment moment = HoldDownRingMomentFromInsert(
      insert_depth, insert_force, hd.lever_m, hd.contact_angle_rad, inputs.hold_down_insert.string());
  SpringTable hold_down;
  hold_down.columns = HoldDownRingContract().columns;
  hold_down.values.resize(moment.phi_rad.size(), 4);
  hold_down.values << moment.phi_rad, moment.M_Nm, moment.depth_m, moment.force_N;
  hold_down.metadata = NewTableMetadata("simchair combine", hash);
  auto& m = hold_down.metadata.entries;
  m.emplace_back("quantity", "moment about +y0 of the hold-down ring on the carrier (paper Figs. 7-9); positive, "
                             "it pushes phi back up");
  m.emplace_back("note", "steel of the hold-down ring taken as rigid (paper: only the rubber's stiffness)");
  m.emplace_back("conversion", "depth = lever (contact_angle - phi), M = lever force; lever " +
                                   std::to_string(hd.lever_m) + " m, contact angle " +
                                   std::to_string(hd.contact_angle_rad) + " rad");
  m.emplace_back("out_of_range", "linear_extension");
  m.emplace_back("out_of_range_note", "phi above the contact angle is no contact (M = 0); below the deepest "
                                      "penetration the curve continues with its end slope");
  AddProvenance(HoldDownTableProvenance(installation), &hold_down.metadata);

  for (const SpringTable* t : std::initializer_list<const SpringTable*>{&effective, &grid, &offsets, &hold_down}) {
    if (!t->values.allFinite()) throw SolverError("combine: a result is not finite");
  }
  const std::string guide_script = GuideRingScript(spring, cushion_curve, effective, position_deg, k1_here);
  const std::string hold_down_script = HoldDownScript(moment, hd.lever_m, hd.contact_angle_rad);

  const std::pair<const TableContract*, const SpringTable*> written[] = {
      {&GuideRingEffectiveContract(), &effective},
      {&GuideRingEffectiveGridContract(), &grid},
      {&GuideRingEffectiveOffsetsContract(), &offsets},
      {&HoldDownRingContract(), &hold_down}};
  for (const auto& [contract, table] : written) contract->CheckWritten(*table);
  for (const auto& [contract, table] : written) WriteSpringTable(out_dir / contract->file, *table);
  RenderSvgPlots({{out_dir / "guide_ring_effective.svg", guide_script},
                  {out_dir / "hold_down_ring.svg", hold_down_script, "1000,450"}},
                 log);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SeriesSpring::Solution& last = here.points.back();
  char line[500];
  std::snprintf(line, sizeof line,
                "combine: guide ring at %.3g deg from a foot: arm depth %.4g mm -> rubber %.4g mm, ring %.4g mm, "
                "F_res %.4g kN; hold-down ring down to phi %.4g deg, M %.4g kN m (%.3f s)",
                position_deg, last.arm_depth_m * 1e3, last.rubber_depth_m * 1e3, -last.u_ring_m(0) * 1e3,
                last.F_res_N() / 1e3, moment.phi_rad(0) / kDegree, moment.M_Nm(0) / 1e3, seconds);
  log.Info(line);
}

}  // namespace simchair
