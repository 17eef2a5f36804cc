// The outputs of `simchair sensitivity` (pipeline/design_sensitivity.h):
// DIR/sensitivity/sensitivity.csv, one tornado chart per governing quantity
// and the report's fragment section.html.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/gnuplot.h"
#include "pipeline/design_sensitivity.h"
#include "simchair/version.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

std::string Num(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return "inf";
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", v);
  return text;
}

std::string HtmlText(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

// (v - base) / |base| in %, NaN where either is not a finite number or base is 0.
double ChangePercent(double v, double base) {
  return std::isfinite(v) && std::isfinite(base) && base != 0.0 ? 100.0 * (v - base) / std::abs(base) : std::nan("");
}

std::string Keys(const SensitivityInput& input) {
  std::string keys;
  for (const std::string& k : input.keys) keys += std::string(keys.empty() ? "" : " ") + k;
  return keys;
}

// A CSV field: quoted (quotes doubled) when it holds a comma or a quote.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (const char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string LevelText(const SensitivityPlan& plan, std::size_t l) {
  const SensitivityLevel& level = plan.levels[l];
  const SensitivityInput& input = plan.inputs[level.input];
  return std::string(input.factor ? "x" : "") + Num(level.high ? input.high : input.low);
}

std::string CsvText(const SensitivityPlan& plan, const SensitivityResult& result, const std::string& hash) {
  std::ostringstream csv;
  csv << "# simchair table\n# producer: simchair sensitivity\n# version: " << kVersion
      << "\n# installation_hash: " << hash << "\n# installation: " << fs::absolute(plan.base_file).string()
      << "\n# level: x = a factor on the file's value, else the value set (the key's unit); base = the file as it is"
      << "\n# change_pct: (level - base) / |base| x 100 of the governing quantity (largest over load cases and speeds)"
      << "\n# governing_peaks_validity: whether the governing |C|, |M_C|, |M_Cy| come from computed curves only, or"
         " which rests on the steel behind the rubber or on a table's extension"
      << "\n";
  for (std::size_t l = 0; l < plan.levels.size(); ++l)
    if (!result.failed[l].empty())
      csv << "# not_computed: " << plan.levels[l].Name() << " " << plan.inputs[plan.levels[l].input].name << " "
          << LevelText(plan, l) << ": " << result.failed[l] << "\n";
  csv << "# rows: " << plan.levels.size() + 1 << "\ninput,keys,level,values";
  for (const StudyQuantity& q : StudyQuantities()) csv << "," << q.column << "," << q.column << "_change_pct";
  csv << ",paper_statements_holding,governing_peaks_validity\n" << "base,,base,";
  for (const double v : result.base) csv << "," << Num(v) << ",0";
  csv << "," << result.base_statements << "," << CsvField(result.base_validity) << "\n";
  for (std::size_t l = 0; l < plan.levels.size(); ++l) {
    const SensitivityLevel& level = plan.levels[l];
    std::string values;
    for (const double v : level.values) values += std::string(values.empty() ? "" : " ") + Num(v);
    csv << plan.inputs[level.input].name << "," << Keys(plan.inputs[level.input]) << "," << LevelText(plan, l) << ","
        << values;
    for (std::size_t q = 0; q < result.base.size(); ++q)
      csv << "," << Num(result.levels[l][q]) << "," << Num(ChangePercent(result.levels[l][q], result.base[q]));
    csv << "," << result.level_statements[l] << "," << CsvField(result.level_validity[l]) << "\n";
  }
  return csv.str();
}

// One horizontal bar per input and level (low blue, high red), the input of
// the largest change of this quantity on top.
SvgPlot Tornado(const SensitivityPlan& plan, const SensitivityResult& result, std::size_t q,
                const std::vector<std::size_t>& ranked, const fs::path& dir) {
  std::vector<std::vector<double>> low, high;
  std::string tics;
  for (std::size_t r = 0; r < ranked.size(); ++r) {
    const double y = static_cast<double>(ranked.size() - 1 - r);
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
      if (plan.levels[l].input != ranked[r]) continue;
      const double c = ChangePercent(result.levels[l][q], result.base[q]);
      const double x = std::isfinite(c) ? c : 0.0;
      (plan.levels[l].high ? high : low).push_back({x / 2, y, std::min(0.0, x), std::max(0.0, x), y - 0.35, y + 0.35});
    }
    tics += std::string(tics.empty() ? "" : ", ") + "'" + plan.inputs[ranked[r]].name + "' " + Num(y);
  }
  const StudyQuantity& quantity = StudyQuantities()[q];
  std::string script = std::string("set title 'What ") + quantity.label + " depends on (base " +
                       Num(result.base[q]) + ")'\nset xlabel 'change from the base (%)'\nset ytics (" + tics +
                       ") noenhanced\nset grid xtics\nset key bottom right\nset style fill solid 0.7\nset yrange [-0.7:" +
                       Num(static_cast<double>(ranked.size()) - 0.3) + "]\nset arrow from 0, graph 0 to 0, graph 1 nohead\n";
  script += GnuplotDataBlock("low", low) + GnuplotDataBlock("high", high);
  script += "plot $low with boxxyerror lc rgb '#1f77b4' title 'low level', "
            "$high with boxxyerror lc rgb '#d62728' title 'high level'\n";
  return {dir / ("tornado_" + std::string(quantity.column) + ".svg"), script, "800,420"};
}

std::string SectionHtml(const SensitivityPlan& plan, const SensitivityResult& result,
                        const std::vector<std::size_t>& ranked) {
  std::ostringstream html;
  html << "<p>One input at a time at its low and high level, the others at the file's values; each number the "
          "largest over the load cases and speeds, its change from the file as it is in %. Inputs ranked by their "
          "largest change. The paper's statements: 1 the empty chair touches neither ring, 2 the full chair loads the "
          "grip most, 7 every curve covers the motion (at the nominal speed). Table: "
          "<code>sensitivity/sensitivity.csv</code>.</p>\n<table><tr><th>input</th>"
          "<th>low</th><th>high</th>";
  for (const StudyQuantity& q : StudyQuantities()) html << "<th>" << q.label << "<br>low / high %</th>";
  html << "<th>paper's statements that hold<br>low / high</th><th>governing peaks from<br>low / high</th></tr>\n"
          "<tr><td>base (the file)</td><td></td><td></td>";
  for (const double v : result.base) html << "<td>" << Num(v) << "</td>";
  html << "<td>" << result.base_statements << "</td><td>" << HtmlText(result.base_validity) << "</td></tr>\n";
  for (const std::size_t i : ranked) {
    html << "<tr><td>" << HtmlText(plan.inputs[i].name) << "</td>";
    std::size_t lo = 0, hi = 0;
    for (std::size_t l = 0; l < plan.levels.size(); ++l)
      if (plan.levels[l].input == i) (plan.levels[l].high ? hi : lo) = l;
    html << "<td>" << LevelText(plan, lo) << "</td><td>" << LevelText(plan, hi) << "</td>";
    for (std::size_t q = 0; q < result.base.size(); ++q) {
      char cell[64];
      std::snprintf(cell, sizeof(cell), "%+.3g / %+.3g", ChangePercent(result.levels[lo][q], result.base[q]),
                    ChangePercent(result.levels[hi][q], result.base[q]));
      html << "<td>" << cell << "</td>";  // "nan": a level not computed, said below
    }
    html << "<td>" << result.level_statements[lo] << " / " << result.level_statements[hi] << "</td><td>"
         << HtmlText(result.level_validity[lo]) << " / " << HtmlText(result.level_validity[hi]) << "</td></tr>\n";
  }
  html << "</table>\n";
  for (std::size_t l = 0; l < plan.levels.size(); ++l)
    if (!result.failed[l].empty())
      html << "<p class=\"beyond\"><b>Not computed</b>: " << HtmlText(plan.inputs[plan.levels[l].input].name)
           << " at " << LevelText(plan, l) << ": the solver did not converge (" << HtmlText(result.failed[l])
           << ").</p>\n";
  return html.str();
}

}  // namespace

void WriteSensitivityOutputs(const SensitivityPlan& plan, const SensitivityResult& result, const fs::path& dir,
                             const Log& log) {
  std::ifstream in(plan.base_file, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::vector<std::size_t> ranked = RankInputs(plan, result);
  std::vector<SvgPlot> plots;
  for (std::size_t q = 0; q < result.base.size(); ++q)
    if (std::isfinite(result.base[q])) plots.push_back(Tornado(plan, result, q, RankInputs(plan, result, q), dir));
  GnuplotSession plotter(log);
  plotter.Render(plots);
  WriteFileAtomically(dir / "section.html", SectionHtml(plan, result, ranked));
  WriteFileAtomically(dir / "sensitivity.csv", CsvText(plan, result, HashOf(text)));
}

}  // namespace simchair
