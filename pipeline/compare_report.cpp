#include "pipeline/compare_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "core/gnuplot.h"
#include "pipeline/peak_validity.h"
#include "simchair/version.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

// A number as the report prints it (6 significant digits, as report.cpp), "-" when not recorded.
std::string CellNumber(double v, double scale = 1.0) {
  if (!std::isfinite(v)) return std::isinf(v) ? "unlimited" : "not recorded";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v * scale);
  return text;
}

std::string CellDelta(double a, double b, double scale) {
  if (!std::isfinite(a) || !std::isfinite(b)) return "";
  char text[64];
  if (a != 0.0) std::snprintf(text, sizeof(text), "%+.4g (%+.3g %%)", (b - a) * scale, 100.0 * (b - a) / std::abs(a));
  else std::snprintf(text, sizeof(text), "%+.4g", (b - a) * scale);
  return text;
}

std::string CompareHead() {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>simchair compare</title>\n<style>\n"
         "body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse;font-size:0.85em;"
         "margin-bottom:1em}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}td.key,th.key{text-align:left}"
         "p.verdict{font-size:1.3em;font-weight:bold;background:#eef6ee;padding:0.5em;border-left:6px solid #393}"
         "figure{display:inline-block;margin:0.5em;vertical-align:top}img{width:640px;max-width:100%;"
         "border:1px solid #ccc}.note{color:#666}\n</style></head><body>\n";
}

std::string InputsSection(const RunComparison& c) {
  std::ostringstream html;
  html << "<h2>Inputs that differ</h2>\n";
  if (!c.inputs_recorded) {
    html << "<p class=\"note\">Not recorded: " << (c.a.inputs ? "B" : "A")
         << " is a run of an older simchair, which kept no installation.toml; rerun it.</p>\n";
  } else if (c.differences.empty()) {
    html << "<p id=\"no-input-differs\">No input differs (every key of the two installation files, and the "
            "pull-test data's content, are the same).</p>\n";
  } else {
    html << "<table id=\"inputs\"><tr><th class=\"key\">key</th><th class=\"key\">A</th><th class=\"key\">B</th></tr>\n";
    for (const InputDifference& d : c.differences)
      html << "<tr><td class=\"key\"><code>" << EscapeHtml(d.key) << "</code></td><td class=\"key\">" << EscapeHtml(d.a)
           << "</td><td class=\"key\">" << EscapeHtml(d.b) << "</td></tr>\n";
    html << "</table>\n";
  }
  return html.str();
}

std::string GoverningSection(const RunComparison& c) {
  std::ostringstream html;
  html << "<h2>Governing case</h2>\n<p>The largest value of each quantity over the load cases and speeds, and which "
          "case gives it.</p>\n<table id=\"governing\"><tr><th class=\"key\">quantity</th><th>A</th><th "
          "class=\"key\">A: case</th><th>B</th><th class=\"key\">B: case</th><th>B - A</th></tr>\n";
  for (const Governing q : kGoverningQuantities) {
    const GoverningInfo info = Describe(q);
    const PassageFacts& ga = c.a.passages[c.Governs(c.a, q)];
    const PassageFacts& gb = c.b.passages[c.Governs(c.b, q)];
    html << "<tr><td class=\"key\">" << info.label << " (" << info.unit << ")</td><td>" << CellNumber(Value(ga, q), info.scale)
         << "</td><td class=\"key\">" << CaseName(ga.row) << "</td><td>" << CellNumber(Value(gb, q), info.scale)
         << "</td><td class=\"key\">" << CaseName(gb.row) << "</td><td>"
         << CellDelta(Value(ga, q), Value(gb, q), info.scale) << "</td></tr>\n";
  }
  html << "<tr><td class=\"key\">fatigue life, years to D = 1 (section A-A)</td><td>" << CellNumber(c.a.years_to_damage_1)
       << "</td><td class=\"key\">" << EscapeHtml(c.a.fatigue_governs) << "</td><td>"
       << CellNumber(c.b.years_to_damage_1) << "</td><td class=\"key\">" << EscapeHtml(c.b.fatigue_governs)
       << "</td><td>" << CellDelta(c.a.years_to_damage_1, c.b.years_to_damage_1, 1.0)
       << "</td></tr>\n<tr><td class=\"key\">damage per year</td><td>" << CellNumber(c.a.damage_per_year)
       << "</td><td></td><td>" << CellNumber(c.b.damage_per_year) << "</td><td></td><td>"
       << CellDelta(c.a.damage_per_year, c.b.damage_per_year, 1.0) << "</td></tr>\n</table>\n";
  const PassageFacts& ga = c.a.passages[c.Governs(c.a, Governing::kC)];
  for (const CaseChange& change : c.cases) {
    if (&c.a.passages[change.a] != &ga) continue;
    html << "<h3>Ring contacts in the governing passage of |C| (" << CaseName(ga.row) << ")</h3>\n<pre>"
         << EscapeHtml(ContactText(ga, c.b.passages[change.b])) << "</pre>\n";
  }
  return html.str();
}

// Every load case and speed, largest change first.
std::string CasesSection(const RunComparison& c) {
  std::ostringstream html;
  html << "<h2>Every load case and speed, largest change first</h2>\n<p>Ordered by the largest of |B - A| / A's "
          "governing value over |C|, |M_C| and the stress at A-A (absolute changes in their units; a small value's "
          "sign flip does not lead); the cases whose passage left a table's computed range, in A or B, come after the "
          "others, ranked apart: their peaks rest on the table's linear extension. The tables each passage's motion "
          "left are given.</p>\n<table id=\"cases\"><tr><th class=\"key\">case</th>";
  for (const Governing q : kGoverningQuantities) {
    const GoverningInfo info = Describe(q);
    html << "<th>" << info.label << " A (" << info.unit << ")</th><th>B</th><th>B - A</th>";
  }
  html << "<th>damage / passage A</th><th>B</th><th class=\"key\">contact</th><th class=\"key\">validity A</th>"
          "<th class=\"key\">validity B</th></tr>\n";
  for (const CaseChange& change : c.cases) {
    const PassageFacts &a = c.a.passages[change.a], &b = c.b.passages[change.b];
    html << (change.within_curves ? "<tr>" : "<tr class=\"beyond\">") << "<td class=\"key\">" << CaseName(a.row)
         << (change.within_curves ? "" : " (ranked apart: on a table's extension in " + BeyondMark(c, change) + ")")
         << "</td>";
    for (const Governing q : kGoverningQuantities) {
      const double scale = Describe(q).scale;
      html << "<td>" << CellNumber(Value(a, q), scale) << "</td><td>" << CellNumber(Value(b, q), scale) << "</td><td>"
           << CellDelta(Value(a, q), Value(b, q), scale) << "</td>";
    }
    html << "<td>" << CellNumber(a.damage_per_passage) << "</td><td>" << CellNumber(b.damage_per_passage)
         << "</td><td class=\"key\">" << EscapeHtml(ContactCause(a, b)) << "</td><td class=\"key\">"
         << EscapeHtml(PassageTablesLeft(a.row)) << "</td><td class=\"key\">" << EscapeHtml(PassageTablesLeft(b.row))
         << "</td></tr>\n";
  }
  html << "</table>\n";
  return html.str();
}

}  // namespace

fs::path WriteCompareReport(const RunComparison& c, const fs::path& out_dir, const Log& log) {
  fs::create_directories(out_dir);
  WriteComparisonTable(c, out_dir);
  std::ostringstream html;
  html << CompareHead() << "<h1>simchair compare</h1>\n<p class=\"verdict\" id=\"verdict\">" << EscapeHtml(Verdict(c))
       << "</p>\n<p>A = <code>" << EscapeHtml(c.a.dir.string()) << "</code><br>B = <code>" << EscapeHtml(c.b.dir.string())
       << "</code><br>simchair " << kVersion << "; SI units (kN, N m, MPa as stated); the numbers of both runs' "
       << "summary.csv and fatigue/fatigue.json; the table as <a href=\"comparison.csv\">comparison.csv</a>.</p>\n";
  if (!c.only_a.empty() || !c.only_b.empty())
    html << "<p class=\"note\">Not compared (--common-only): only in A " << EscapeHtml(c.only_a.empty() ? "none" : c.only_a)
         << "; only in B " << EscapeHtml(c.only_b.empty() ? "none" : c.only_b) << ".</p>\n";
  html << InputsSection(c) << GoverningSection(c);
  if (AnyChange(c))
    html << OverlayFigures(c, out_dir, log) << CasesSection(c);
  else
    html << "<p id=\"no-changes\">No changes: every peak of the " << c.cases.size()
         << " load cases and speeds and the fatigue life are identical.</p>\n";
  html << "</body></html>\n";
  const fs::path index = out_dir / "index.html";
  WriteFileAtomically(index, html.str());
  return index;
}

}  // namespace simchair
