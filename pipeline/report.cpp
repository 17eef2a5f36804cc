#include "pipeline/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/gnuplot.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/segment_figure.h"
#include "simchair/version.h"
#include "stages/all_stages.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {kAlphabet[(v >> 18) & 63], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {kAlphabet[(v >> 18) & 63], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {kAlphabet[(v >> 18) & 63], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

// Every SVG of a directory, embedded, with its file name as caption.
std::string Figures(const fs::path& dir) {
  std::vector<fs::path> svgs;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".svg") svgs.push_back(entry.path());
  std::sort(svgs.begin(), svgs.end());
  std::string html;
  for (const fs::path& svg : svgs) {
    html += "<figure><img alt=\"" + Escape(svg.filename().string()) + "\" src=\"data:image/svg+xml;base64," +
            Base64(ReadText(svg)) + "\"><figcaption>" + Escape(fs::relative(svg, dir.parent_path()).string()) +
            "</figcaption></figure>\n";
  }
  if (svgs.empty()) html = "<p class=\"note\">no plots in " + Escape(dir.filename().string()) + "</p>\n";
  return html;
}

// The paper's Fig. 8 (pipeline/segment_figure.h), with a 3-D insert.
std::string Fig8Html(const Installation& installation, const fs::path& rubber_dir) {
  if (installation.hold_down_ring.model.dimension != RubberModelControls::kSolidDimension) return {};
  const SegmentFigure fig = Fig8SegmentFigure(installation, rubber_dir);
  if (fig.svg.empty()) return "<p class=\"note\">Fig. 8 (the 3-D segment at phi = -7.4 deg): " + Escape(fig.note) + "</p>\n";
  char caption[512];
  std::snprintf(caption, sizeof caption,
                "The 3-D insert segment as the paper's Fig. 8: phi = %.1f deg presses the head %.2f mm into the "
                "insert in the nominal state; drawn is the stage's picture nearest to it, at %.2f mm (%s; von Mises "
                "in the rubber; a quarter, cut by the symmetry planes through the head's centre)",
                fig.phi_deg, 1e3 * fig.depth_m, 1e3 * fig.picture_depth_m, fig.picture_file.c_str());
  return "<figure><img alt=\"Fig. 8\" src=\"data:image/svg+xml;base64," + Base64(fig.svg) + "\"><figcaption>" +
         Escape(caption) + "</figcaption></figure>\n";
}

std::string HtmlNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

const char* PhaseName(int phase) {
  switch (phase) {
    case 1: return "before";
    case 2: return "wheel";
    case 3: return "after";
    default: return "-";
  }
}

}  // namespace

std::size_t WorstCase(const std::vector<SummaryRow>& rows) {
  const auto& names = SummaryPeakNames();
  const std::size_t mc = static_cast<std::size_t>(std::find(names.begin(), names.end(), "MC_abs_Nm") - names.begin());
  std::size_t worst = 0;
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (std::abs(rows[r].peaks[mc].value) > std::abs(rows[worst].peaks[mc].value)) worst = r;
  return worst;
}

namespace {

// The report's own picture: peak |M_C| against speed per load case.
void WritePeakMomentPlot(const std::vector<SummaryRow>& rows, const std::vector<int>& ids,
                         const fs::path& report_dir, GnuplotSession& plotter) {
  const auto& names = SummaryPeakNames();
  const std::size_t mc = static_cast<std::size_t>(std::find(names.begin(), names.end(), "MC_abs_Nm") - names.begin());
  std::string plot = "set title 'Peak joint moment |M_C| at C against rope speed'\nset xlabel 'rope speed v (m/s)'\n"
                     "set ylabel 'peak |M_C| (N m)'\nset key outside right\nset grid\n";
  for (const int id : ids) {
    std::vector<std::vector<double>> points;
    for (const SummaryRow& r : rows)
      if (r.load_case_id == id) points.push_back({r.speed_m_per_s, std::abs(r.peaks[mc].value)});
    plot += GnuplotDataBlock("lc" + std::to_string(id), points);
  }
  plot += "plot ";
  for (std::size_t i = 0; i < ids.size(); ++i)
    plot += std::string(i ? ", " : "") + "$lc" + std::to_string(ids[i]) + " with linespoints lw 2 title 'LC " +
            std::to_string(ids[i]) + "'";
  plot += "\n";
  plotter.Render({{report_dir / "peak_joint_moment_vs_speed.svg", plot}});

}

// The page's head: its title and style (the peak table scrolls in its box).
std::string PageHead(const Installation& installation) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>simchair report: "
       << Escape(installation.name) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:2em;max-width:1400px}figure{display:inline-block;margin:0.5em;"
          "vertical-align:top}img{width:640px;max-width:100%;border:1px solid #ccc}table{border-collapse:collapse;font-size:0.8em}"
          "td,th{border:1px solid #bbb;padding:2px 5px;text-align:right}tr.worst{background:#fdd;font-weight:bold}"
          "tr.beyond{background:#ffc}"
          "pre{background:#f6f6f6;padding:1em;overflow:auto;font-size:0.8em}.note{color:#666}"
          // The peak table is wider than a 1400 px window: it scrolls inside
          // its box, with the key columns (load case, speed) kept in view.
          ".wide{overflow-x:auto;max-width:100%}#peaks th,#peaks td{white-space:nowrap}"
          "#peaks th:nth-child(-n+2),#peaks td:nth-child(-n+2){position:sticky;background:#fff;z-index:1;"
          "box-sizing:border-box;width:4em;min-width:4em;max-width:4em}"
          "#peaks th:nth-child(1),#peaks td:nth-child(1){left:0}#peaks th:nth-child(2),#peaks td:nth-child(2){left:4em}"
          "#peaks tr.worst td{background:#fdd}#peaks tr.beyond td{background:#ffc}td.none{color:#888}\n"
       << "</style></head><body>\n";
  html << "<h1>simchair report: " << Escape(installation.name) << "</h1>\n";
  html << "<p>Dynamic loads on the rope grip of a fixed-grip chair passing around the bull wheel (after Luger, "
          "SIMCHAIR). simchair " << kVersion << ". SI units: N, N m, rad, s.</p>\n";

  return html.str();
}

// The table of peak loads, one row per run, the worst case marked.
std::string PeakTable(const std::vector<SummaryRow>& rows) {
  const auto& names = SummaryPeakNames();
  const std::size_t worst = rows.empty() ? 0 : WorstCase(rows);
  std::ostringstream html;
  html << "<h2>Peak loads</h2>\n<p>Signed value of largest magnitude per run; time and phase in the passage below "
          "each value. Joint C: force and moment of body 1 (grip) on body 2 (hanger), body-1 axes. A-A: section "
          "forces of the grip. The worst case (largest |M_C|) is marked.</p>\n";
  const int envelope_phases = rows.empty() ? 0 : rows.front().entry_swing_phases;
  if (envelope_phases > 0) {
    html << "<p><b>Envelope over " << envelope_phases << " entry-swing phases</b>: each value is the largest over "
         << envelope_phases << " passages whose chair reaches the wheel at " << envelope_phases
         << " equally spaced phases of its free swing about the rest angle (amplitude |phi0 - phi at rest|); the "
            "phase (degrees of the swing period, 0 = at rest at phi0) that gave it is below the value.</p>\n";
  } else {
    html << "<p><b>Single passage</b> per run, from the load case's entry state (phi0 at rest where the chair "
            "reaches the wheel); <code>[simulation] entry_swing_phases</code> gives the envelope over the entry "
            "swing.</p>\n";
  }
  html << "<div class=\"wide\"><table id=\"peaks\"><thead><tr><th title=\"load_case_id\">LC</th>"
          "<th title=\"speed_m_per_s\">v m/s</th>";
  for (const std::string& n : names) html << "<th>" << Escape(n) << "</th>";
  html << "</tr></thead><tbody>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const bool beyond = rows[r].AnyTableBeyond();
    html << "<tr" << (r == worst ? " class=\"worst\" title=\"worst case\"" : beyond ? " class=\"beyond\"" : "")
         << "><td>" << rows[r].load_case_id << (beyond ? " *" : "") << "</td><td>" << HtmlNumber(rows[r].speed_m_per_s)
         << "</td>";
    for (const PeakEntry& p : rows[r].peaks) {
      if (p.phase == kNoContactPhase)
        html << "<td data-value=\"0\" class=\"none\">no contact</td>";
      else
        html << "<td data-value=\"" << HtmlNumber(p.value) << "\">" << HtmlNumber(p.value) << "<br><small>" << HtmlNumber(p.t_s)
             << " s, " << PhaseName(p.phase)
             << (envelope_phases > 0 ? ", entry " + HtmlNumber(p.entry_phase_deg) + "&deg;" : std::string())
             << "</small></td>";
    }
    html << "</tr>\n";
  }
  html << "</tbody></table></div>\n";
  return html.str();
}

// Where a spring table's linear extension, not a computed curve, gave a force.
std::string BeyondTheTables(const std::vector<SummaryRow>& rows) {
  std::ostringstream html, beyond_list;
  for (const SummaryRow& row : rows) {
    if (!row.AnyTableBeyond()) continue;
    beyond_list << "<li>LC " << row.load_case_id << ", " << HtmlNumber(row.speed_m_per_s) << " m/s:";
    const auto& tables = SummaryTableNames();
    for (std::size_t t = 0; t < tables.size(); ++t) {
      const TableBeyond& b = row.beyond[t];
      if (!(b.beyond_by > 0.0)) continue;
      beyond_list << " " << tables[t] << " ";
      if (tables[t] == "hold_down_ring") {
        beyond_list << "insert pressed " << HtmlNumber(1e3 * row.hold_down_insert_depth_reached_m) << " mm deep, computed to "
                    << HtmlNumber(1e3 * row.hold_down_insert_depth_computed_m) << " mm";
      } else if (tables[t] == "guide_ring") {
        beyond_list << HtmlNumber(1e3 * b.beyond_by) << " mm past the computed depth";
      } else if (tables[t] == "guide_ring_offset") {
        beyond_list << HtmlNumber(1e3 * b.beyond_by) << " mm past the computed approach offsets";
      } else {
        beyond_list << HtmlNumber(b.beyond_by * 180.0 / M_PI) << " deg past the measured phi";
      }
      beyond_list << " (for " << HtmlNumber(b.duration_s) << " s);";
    }
    beyond_list << "</li>\n";
  }
  if (!beyond_list.str().empty()) {
    html << "<p class=\"beyond\"><b>* Rows whose loads rest on a table's linear extension</b> (the motion went past "
            "the range the table was computed for; its end slope continued): treat them as estimates and extend the "
            "table (for the rubber curves <code>model.max_depth_fraction</code>).</p>\n<ul>\n"
         << beyond_list.str() << "</ul>\n";
  }
  // Issue 26: past the rubber's deepest computed depth the force is the ring's steel.
  std::ostringstream steel_list;
  for (const SummaryRow& row : rows) {
    if (!row.AnyOnSteel()) continue;
    steel_list << "<li>LC " << row.load_case_id << ", " << HtmlNumber(row.speed_m_per_s) << " m/s:";
    if (row.hold_down_ring_on_steel_m > 0.0)
      steel_list << " hold_down_ring " << HtmlNumber(1e3 * row.hold_down_ring_on_steel_m) << " mm past its rubber;";
    if (row.guide_ring_on_steel_m > 0.0)
      steel_list << " guide_ring " << HtmlNumber(1e3 * row.guide_ring_on_steel_m) << " mm past its rubber;";
    steel_list << "</li>\n";
  }
  if (!steel_list.str().empty()) {
    html << "<p class=\"steel\"><b>Rows on the steel</b>: the head or the arm pressed its rubber past the deepest "
            "depth the rubber model computed; there the rubber is taken as locked and the force rises with the ring's "
            "steel (a modelled force, not an extension: summary.csv <code>P_on_steel</code>; "
            "docs/characteristics.md).</p>\n<ul>\n"
         << steel_list.str() << "</ul>\n";
  }
  return html.str();
}

// The passages' pictures at the speed closest to the nominal (the ones the run plotted).
std::string TimeHistories(const Installation& installation, const fs::path& run_dir,
                          const std::vector<SummaryRow>& rows, const std::vector<int>& ids) {
  std::ostringstream html;
  const double nominal = installation.rope.speed_m_per_s;
  html << "<h2>Time histories at the nominal speed (Figs. 20-22)</h2>\n";
  for (const int id : ids) {
    // The run closest to the nominal speed (the one the run plotted).
    double best = -1;
    for (const SummaryRow& r : rows)
      if (r.load_case_id == id && (best < 0 || std::abs(r.speed_m_per_s - nominal) < std::abs(best - nominal)))
        best = r.speed_m_per_s;
    html << "<h3>Load case " << id << " (" << Escape(installation.FindLoadCase(id).description) << "), v = "
         << HtmlNumber(best) << " m/s</h3>\n"
         << Figures(StageFolder(SimulateStage(), run_dir) / SimulateRunName(id, best));
  }

  return html.str();
}

// A fit used outside the pull test's tensions is said where its curve is
// shown (fit-liner writes tension_extrapolated into liner_moment.csv).
std::string TensionExtrapolationNote(const fs::path& run_dir) {
  const fs::path table = LinerMomentContract().InRun(run_dir);
  std::error_code ec;
  if (!fs::is_regular_file(table, ec)) return "";
  const std::string text = ReadText(table);
  if (text.find("\n# tension_extrapolated:") == std::string::npos) return "";
  return "<p id=\"tension-extrapolated\"><b>Extrapolated:</b> <code>rope.tension</code> lies outside the pull "
         "test's tensions; the liner curve is the fit extrapolated in tension (its band says how far to trust "
         "it).</p>\n";
}

// "What the loads depend on": the study `simchair sensitivity` wrote into
// DIR/sensitivity for this very file (issue 29), when it has [sensitivity].
std::string SensitivitySection(const Installation& installation, const fs::path& run_dir) {
  if (installation.sensitivity.empty()) return "";
  const fs::path study = run_dir / "sensitivity";
  std::string html = "<h2>What the loads depend on</h2>\n";
  const std::string table = ReadText(study / "sensitivity.csv");
  if (table.empty() || !fs::exists(study / "section.html"))
    return html + "<p class=\"note\">Not computed: <code>simchair sensitivity " + Escape(installation.source.string()) +
           " --out DIR</code>, DIR this run's directory, varies the " +
           std::to_string(installation.sensitivity.size()) + " inputs of its [sensitivity] table and draws it here.</p>\n";
  if (table.find("# installation_hash: " + HashOf(ReadText(installation.source)) + "\n") == std::string::npos)
    return html + "<p class=\"note\">The study in this run's <code>sensitivity/</code> is of another version of "
           "the installation file: rerun <code>simchair sensitivity</code>.</p>\n";
  return html + ReadText(study / "section.html") + Figures(study);
}

}  // namespace

fs::path WriteReport(const Installation& installation, const fs::path& run_dir, const std::vector<SummaryRow>& rows,
                     GnuplotSession& plotter, const std::vector<std::string>& notes) {
  const fs::path report_dir = run_dir / "report";
  fs::create_directories(report_dir);
  std::vector<int> ids;
  for (const SummaryRow& r : rows)
    if (std::find(ids.begin(), ids.end(), r.load_case_id) == ids.end()) ids.push_back(r.load_case_id);
  WritePeakMomentPlot(rows, ids, report_dir, plotter);

  std::ostringstream html;
  html << PageHead(installation) << PeakTable(rows) << BeyondTheTables(rows);
  if (!notes.empty()) {  // what the run did of its own accord (issue 26)
    html << "<p><b>The run extended rubber curves itself</b> (passages on the steel past a curve the rubber could "
            "go deeper than; the tables above are the deeper curves'):</p>\n<ul>\n";
    for (const std::string& n : notes) html << "<li>" << Escape(n) << "</li>\n";
    html << "</ul>\n";
  }
  html << Figures(report_dir);
  const fs::path fatigue = StageFolder(FatigueStage(), run_dir);
  if (fs::exists(fatigue / "section.html"))  // the fatigue stage's damage table and histograms
    html << ReadText(fatigue / "section.html") << Figures(fatigue);

  html << SensitivitySection(installation, run_dir);
  html << "<h2>Characteristic curves</h2>\n";
  html << "<h3>Liner moment from the pull test (Fig. 6)</h3>\n" << TensionExtrapolationNote(run_dir)
       << Figures(StageFolder(FitLinerStage(), run_dir));
  html << "<h3>Guide-ring steel stiffness k1 (Fig. 12)</h3>\n" << Figures(StageFolder(RingStage(), run_dir));
  html << "<h3>Rubber contact curves (Figs. 8, 13, 14)</h3>\n" << Figures(StageFolder(RubberStage(), run_dir))
       << Fig8Html(installation, StageFolder(RubberStage(), run_dir));
  html << "<h3>Effective ring characteristics (Figs. 9, 13)</h3>\n" << Figures(StageFolder(CombineStage(), run_dir));
  html << TimeHistories(installation, run_dir, rows, ids);

  const std::string input = ReadText(installation.source);
  html << "<h2>Inputs</h2>\n<p>Installation file <code>" << Escape(installation.source.string())
       << "</code>, content hash " << HashOf(input) << ":</p>\n<pre>" << Escape(input) << "</pre>\n";
  html << "</body></html>\n";
  const fs::path index = report_dir / "index.html";
  WriteFileAtomically(index, html.str());
  return index;
}

void MarkReportStale(const fs::path& index_html) {
  std::error_code ec;
  if (!fs::is_regular_file(index_html, ec)) return;
  std::string html = ReadText(index_html);
  const std::string banner = "<p id=\"stale\" style=\"background:#fdd;padding:0.5em\"><b>Stale:</b> a later "
                             "<code>simchair run</code> into this directory has not finished (see "
                             "<code>../run-incomplete.txt</code>); this report is of an earlier run.</p>\n";
  const std::size_t body = html.find("<body>");
  if (body == std::string::npos || html.find("<p id=\"stale\"") != std::string::npos) return;
  html.insert(body + 6 + (html.compare(body + 6, 1, "\n") == 0 ? 1 : 0), banner);
  WriteFileAtomically(index_html, html);
}

}  // namespace simchair
