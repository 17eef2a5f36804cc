#include "stages/combine_parts.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/gnuplot.h"
#include "core/table_provenance.h"
#include "core/units.h"
#include "stages/table_contract.h"

namespace simchair::combine {

// Load position reduced to a half segment, by the ring's symmetry between feet.
double HalfSegmentPosition_deg(double position_rad, int feet) {
  const double segment = 360.0 / feet;
  double theta = std::fmod(position_rad / kDegree, segment);
  if (theta < 0.0) theta += segment;
  return theta > 0.5 * segment ? segment - theta : theta;
}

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

Eigen::VectorXd ArmDepthsWithSteel(Eigen::Index rubber_rows, double shallowest_end_m, double deepest_end_m,
                                   double extra_m) {
  constexpr int kSteelRows = 8;
  std::vector<double> d;
  const double spacing = shallowest_end_m / static_cast<double>(rubber_rows - 1);
  for (Eigen::Index i = 0; i < rubber_rows; ++i) d.push_back(shallowest_end_m * static_cast<double>(i) / (rubber_rows - 1));
  const int between = static_cast<int>(std::ceil((deepest_end_m - shallowest_end_m) / spacing - 1e-9));
  for (int i = 1; i <= between; ++i) d.push_back(shallowest_end_m + (deepest_end_m - shallowest_end_m) * i / between);
  for (int i = 1; i <= kSteelRows; ++i) {
    const double u = static_cast<double>(i) / kSteelRows;
    d.push_back(deepest_end_m + extra_m * u * u);
  }
  return Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
}

std::string SteelFromDepths(const std::vector<double>& depths_m) {
  std::ostringstream s;
  s.precision(17);  // round trip: the passages compare depths with it
  for (std::size_t i = 0; i < depths_m.size(); ++i) s << (i ? "," : "") << depths_m[i];
  return s.str();
}

EffectiveCurve Combine(const SeriesSpring& spring, const Eigen::VectorXd& arm_depth_m) {
  EffectiveCurve curve;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < arm_depth_m.size(); ++i) {
    curve.points.push_back(spring.Solve(arm_depth_m(i), u));  // continuation: start from the previous depth
    u = curve.points.back().u_ring_m;
  }
  return curve;
}

NamedColumns EffectiveColumnsByName(const std::string& grid_column, const std::vector<double>& grid_values,
                                    const std::vector<EffectiveCurve>& curves) {
  Eigen::Index rows = 0;
  for (const EffectiveCurve& c : curves) rows += static_cast<Eigen::Index>(c.points.size());
  Eigen::VectorXd grid(rows), depth(rows), F_res(rows), alpha(rows), F_h(rows), F_v(rows), rubber(rows), u_r(rows),
      u_z(rows);
  Eigen::Index r = 0;
  for (std::size_t b = 0; b < curves.size(); ++b)
    for (const SeriesSpring::Solution& s : curves[b].points) {
      if (!grid_column.empty()) grid(r) = grid_values[b];
      depth(r) = s.arm_depth_m, F_res(r) = s.F_res_N(), alpha(r) = s.F_res_N() > 0.0 ? s.alpha_rad() / kDegree : 90.0;
      F_h(r) = s.F_arm_N(0), F_v(r) = s.F_arm_N(1), rubber(r) = s.rubber_depth_m;
      u_r(r) = s.u_ring_m(0), u_z(r) = s.u_ring_m(1);
      ++r;
    }
  NamedColumns named = {{"depth_m", depth},        {"F_res_N", F_res},         {"alpha_deg", alpha},
                        {"F_h_N", F_h},            {"F_v_N", F_v},             {"rubber_depth_m", rubber},
                        {"ring_u_r_m", u_r},       {"ring_u_z_m", u_z}};
  if (!grid_column.empty()) named.emplace_back(grid_column, grid);
  return named;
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

std::string GuideRingScript(const CushionCurve& cushion, const SpringTable& effective, double position_deg,
                            const Eigen::Matrix2d& k1) {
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
                                 const TableProvenance& made_for) {
  std::vector<double> offsets, steel_from;
  std::vector<SeriesSpring> springs;
  double depth_max = std::numeric_limits<double>::infinity(), deepest = 0.0, rubber_depth = 0.0;
  for (const auto& [offset, curve] : CushionBlocks(cushion_table)) {
    offsets.push_back(offset);
    springs.push_back(SeriesSpring(k1, CushionCharacteristic(curve.depth_m, curve.F_res_N, curve.alpha_rad,
                                                             name + " at offset " + std::to_string(offset) + " m"))
                          .WithSteelPastRubber());
    steel_from.push_back(springs.back().max_arm_depth_m());
    depth_max = std::min(depth_max, steel_from.back());
    deepest = std::max(deepest, steel_from.back());
    rubber_depth = std::max(rubber_depth, curve.depth_m.maxCoeff());
  }
  const Eigen::VectorXd arm_depth = ArmDepthsWithSteel(rows, depth_max, deepest, rubber_depth);
  std::vector<EffectiveCurve> curves;
  for (const SeriesSpring& spring : springs) curves.push_back(Combine(spring, arm_depth));
  SpringTable table = GuideRingEffectiveOffsetsContract().TableOf(EffectiveColumnsByName("offset_m", offsets, curves));
  table.metadata = NewTableMetadata("simchair combine", hash);
  AddGuideRingMetadata(table.metadata);
  table.metadata.entries.emplace_back("offset", "approach height of the arm's contact point over the tube centre "
                                                "(the cushion FE's approach_offsets); depth at each offset from the "
                                                "unloaded cushion surface at that height");
  table.metadata.entries.emplace_back("position_deg", std::to_string(position_deg));
  table.metadata.entries.emplace_back("steel_from_depth_m", SteelFromDepths(steel_from));
  table.metadata.entries.emplace_back("steel_note", "per offset block, the arm depth of the cushion's deepest "
                                                    "computed depth: past it the rubber is locked and the force rises "
                                                    "with the steel ring k1 alone (on the steel)");
  table.metadata.entries.emplace_back("out_of_range", "linear_extension");
  table.metadata.entries.emplace_back("out_of_range_note", "depth < 0 is no contact (zero force); beyond the last "
                                                           "depth the steel's line continues; beyond the end offsets "
                                                           "the end blocks' line");
  AddProvenance(made_for, &table.metadata);
  return table;
}

}  // namespace simchair::combine
