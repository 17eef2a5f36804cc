// The rubber stage's calibration table of the 3-D insert (dimension = 3,
// issue 30): the 2-D section's curve beside it and the effective length
//   L_eff(depth) = F_3D(depth) / (F_2D per metre)(depth)
// that the 2-D model's contact_length stands for (paper: the 3-D model of
// the insert, Fig. 8). hold_down_insert_2d.csv, columns depth_m, force_per_m
// (N/m, both halves of the section), force_3d_N, L_eff_m; the 3-D curve read
// linearly at the 2-D rows.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/gnuplot.h"
#include "stages/rubber_stage.h"
#include "stages/table_contract.h"

namespace simchair {

const TableContract& HoldDownInsertCalibrationContract() {
  static const TableContract c{"hold_down_insert_2d.csv", &RubberStage,
                               {"depth_m", "force_per_m_N_per_m", "force_3d_N", "L_eff_m"},
                               {"depth_m", "force_per_m_N_per_m"}, TableLayout::kCurve};
  return c;
}

SvgPlot WriteInsertCalibration(const std::filesystem::path& out_dir, const std::string& hash,
                               const IndentationSetup& planar, const IndentationCurve& curve_2d,
                               const IndentationCurve& curve_3d) {
  const Eigen::Index n = static_cast<Eigen::Index>(curve_2d.depth_m.size());
  Eigen::VectorXd depth(n), per_m(n), f3(n), l_eff(n);
  auto normal_force = [&](const Eigen::Vector3d& f) { return -f.head<2>().dot(planar.approach); };
  for (Eigen::Index i = 0; i < n; ++i) {
    depth(i) = curve_2d.depth_m[i];
    per_m(i) = normal_force(curve_2d.force_N[i]) / planar.effective_length_m + 0.0;   // x contact_length; no -0
    const auto& d3 = curve_3d.depth_m;
    const std::size_t k = std::min<std::size_t>(
        std::max<std::ptrdiff_t>(std::lower_bound(d3.begin(), d3.end(), depth(i)) - d3.begin(), 1), d3.size() - 1);
    const double t = (depth(i) - d3[k - 1]) / (d3[k] - d3[k - 1]);
    f3(i) = (1.0 - t) * normal_force(curve_3d.force_N[k - 1]) + t * normal_force(curve_3d.force_N[k]);
    l_eff(i) = per_m(i) > 0.0 ? f3(i) / per_m(i) : 0.0;   // 0 at zero depth: no contact yet
  }
  SpringTable table = HoldDownInsertCalibrationContract().TableOf(
      {{"depth_m", depth}, {"force_per_m_N_per_m", per_m}, {"force_3d_N", f3}, {"L_eff_m", l_eff}});
  table.metadata = NewTableMetadata("simchair rubber", hash);
  table.metadata.entries = {{"model", "the insert's 2-D plane-strain section beside its 3-D segment "
                                      "(hold_down_insert.csv); L_eff = F_3D / (F_2D per metre)"}};
  for (Eigen::Index i = 0; i < table.values.size(); ++i)
    if (!std::isfinite(table.values.data()[i])) throw SolverError("rubber: a calibration value is not finite");
  WriteSpringTable(out_dir / HoldDownInsertCalibrationContract().file, table);
  return InsertCalibrationPlot(table, planar.effective_length_m, out_dir);
}

SvgPlot InsertCalibrationPlot(const SpringTable& calibration, double contact_length_m,
                              const std::filesystem::path& out_dir) {
  std::vector<std::vector<double>> rows;
  const Eigen::VectorXd d = calibration.Column("depth_m"), per_m = calibration.Column("force_per_m_N_per_m"),
                        f3 = calibration.Column("force_3d_N"), l = calibration.Column("L_eff_m");
  for (Eigen::Index i = 0; i < d.size(); ++i) rows.push_back({d(i) * 1e3, f3(i), per_m(i) * contact_length_m, l(i) * 1e3});
  std::ostringstream p;
  p << "set title 'hold-down ring insert: 3-D segment against the 2-D section (issue 30)'\n"
       "set xlabel 'depth [mm]'\nset ylabel 'force [N]'\nset y2label 'L_{eff} = F_{3D} / F_{2D} per metre [mm]'\n"
       "set ytics nomirror\nset y2tics\nset grid\nset key top left\n"
    << GnuplotDataBlock("c", rows)
    << "plot $c using 1:2 with linespoints lw 2 title 'F_{3D} (whole head)', $c using 1:3 with lines dt 2 title "
       "'F_{2D} x contact\\_length = "
    << contact_length_m * 1e3 << " mm', $c using 1:4 axes x1y2 with lines lw 2 dt 4 title 'L_{eff}'\n";
  return {out_dir / "hold_down_insert_calibration.svg", p.str()};
}

}  // namespace simchair
