// The overlay pictures of `simchair compare --out DIR` (pipeline/compare_report.h):
// the governing passage of |C| (design A's), A and B against time.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/gnuplot.h"
#include "core/spring_table.h"
#include "pipeline/compare_report.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

struct Overlay {
  const char* file;
  const char* title;
  const char* ylabel;
  std::function<double(const SpringTable&, Eigen::Index)> get;
};

double At(const SpringTable& t, const char* column, Eigen::Index r) {
  return t.HasColumn(column) ? t.values(r, t.ColumnIndex(column)) : std::nan("");
}

std::vector<Overlay> Overlays() {
  return {
      {"overlay_phi.svg", "side swing phi", "phi (deg)",
       [](const SpringTable& t, Eigen::Index r) { return At(t, "phi_rad", r) * 180.0 / M_PI; }},
      {"overlay_MC.svg", "joint moment |M_C| at C", "|M_C| (N m)",
       [](const SpringTable& t, Eigen::Index r) {
         return std::sqrt(std::pow(At(t, "MC_x_Nm", r), 2) + std::pow(At(t, "MC_y_Nm", r), 2) +
                          std::pow(At(t, "MC_z_Nm", r), 2));
       }},
      {"overlay_guide_ring_force.svg", "guide ring force |F| on the hanger arm", "|F| (kN)",
       [](const SpringTable& t, Eigen::Index r) {
         return 1e-3 * std::hypot(At(t, "guide_ring_F_h_N", r), At(t, "guide_ring_F_v_N", r));
       }},
      {"overlay_hold_down_moment.svg", "hold-down ring moment on the grip", "M (N m)",
       [](const SpringTable& t, Eigen::Index r) { return At(t, "hold_down_M_Nm", r); }},
  };
}

std::vector<std::vector<double>> Points(const SpringTable& t, const Overlay& overlay) {
  std::vector<std::vector<double>> points;
  // The rows are time-ordered except each column's peak row, appended where
  // it belongs in time by the writer; sort to be safe for the line plot.
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) points.push_back({At(t, "t_s", r), overlay.get(t, r)});
  std::sort(points.begin(), points.end());
  return points;
}

}  // namespace

std::string OverlayFigures(const RunComparison& c, const fs::path& out_dir, const Log& log) {
  const PassageFacts& a = c.a.passages[c.Governs(c.a, Governing::kC)];
  const PassageFacts* b = nullptr;
  for (const CaseChange& change : c.cases)
    if (&c.a.passages[change.a] == &a) b = &c.b.passages[change.b];
  std::string html = "<h2>Time histories of the governing passage (" + CaseName(a.row) + "), A and B</h2>\n";
  const fs::path file_a = a.dir / "timeseries.csv";
  if (b == nullptr || !fs::exists(file_a) || !fs::exists(b->dir / "timeseries.csv"))
    return html + "<p class=\"note\">not drawn: the passage's timeseries.csv is not in both runs (a run with "
                  "--timeseries-format csv.gz or mat, or a case of one run only)</p>\n";
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 1;
  const SpringTable ta = ReadSpringTable(file_a, options), tb = ReadSpringTable(b->dir / "timeseries.csv", options);
  std::vector<SvgPlot> plots;
  for (const Overlay& overlay : Overlays()) {
    std::string script = std::string("set title '") + overlay.title + ", " + CaseName(a.row) +
                         "'\nset xlabel 'time t (s)'\nset ylabel '" + overlay.ylabel + "'\nset grid\nset key top right\n";
    script += GnuplotDataBlock("a", Points(ta, overlay)) + GnuplotDataBlock("b", Points(tb, overlay));
    script += "plot $a with lines lw 2 lc rgb '#1f77b4' title 'A', $b with lines lw 2 dt 2 lc rgb '#d62728' title 'B'\n";
    plots.push_back({out_dir / overlay.file, script});
  }
  GnuplotSession plotter(log);
  plotter.Render(plots);
  for (const Overlay& overlay : Overlays())
    if (fs::exists(out_dir / overlay.file))
      html += std::string("<figure><img alt=\"") + overlay.title + "\" src=\"" + overlay.file + "\"><figcaption>" +
              overlay.file + "</figcaption></figure>\n";
  return html;
}

}  // namespace simchair
