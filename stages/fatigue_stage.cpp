#include "stages/fatigue_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "characteristics/fatigue_damage.h"
#include "core/atomic_file.h"
#include "core/gnuplot.h"
#include "core/error.h"
#include "simchair/version.h"
#include "stages/stage_inputs.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
constexpr double kMPa = 1e6;

struct PassageCycles {
  PassageCyclesFile source;
  std::vector<std::string> points;                    // names, by index
  std::vector<std::vector<RainflowCycle>> cycles;     // per point, MPa
  std::vector<double> damage;                         // per point, per passage
};

std::string G(double v, int digits = 4) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.*g", digits, v);
  return text;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

PassageCycles ReadCycles(const PassageCyclesFile& source) {
  const SpringTable table = ReadSpringTable(source.file, SectionCyclesContract().ReadOptions());
  PassageCycles passage;
  passage.source = source;
  const std::string* names = table.metadata.Find("points");
  if (names == nullptr) throw InputError(source.file.string() + ": no '# points:' metadata line (rerun simulate)");
  std::istringstream in(*names);
  for (std::string item; in >> item;) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || item.substr(0, eq) != std::to_string(passage.points.size()))
      throw InputError(source.file.string() + ": points metadata '" + *names + "', expected '0=name 1=name ...'");
    passage.points.push_back(item.substr(eq + 1));
  }
  passage.cycles.resize(passage.points.size());
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    const double p = table.values(r, table.ColumnIndex("point_index"));
    const double range = table.values(r, table.ColumnIndex("range_MPa"));
    const double count = table.values(r, table.ColumnIndex("count_cycles"));
    if (p < 0 || p >= static_cast<double>(passage.points.size()) || p != std::floor(p) || range < 0 || count < 0)
      throw InputError(source.file.string() + ": row " + std::to_string(r + 1) +
                       ": expected a point_index of the points metadata, range_MPa >= 0 and count_cycles >= 0");
    passage.cycles[static_cast<std::size_t>(p)].push_back(
        {range, table.values(r, table.ColumnIndex("mean_MPa")), count, 0, 0});
  }
  return passage;
}

SnCurve CurveOf(const FatigueParameters& f) {
  if (!f.sn_points.empty()) {
    std::vector<SnPoint> points;
    for (const auto& [n, range] : f.sn_points) points.push_back({n, range});
    return SnCurve::FromPoints(points, f.where + ".sn_points");
  }
  return SnCurve::Eurocode(f.delta_sigma_C_Pa, f.m1, f.m2, f.knee_cycles, f.cutoff_cycles, f.where);
}

std::string CurveText(const FatigueParameters& f) {
  if (!f.sn_points.empty()) {
    std::string text = "explicit S-N points (cycles, MPa):";
    for (const auto& [n, range] : f.sn_points) text += " (" + G(n) + ", " + G(range / kMPa) + ")";
    return text;
  }
  return "EN 1993-1-9: Delta_sigma_C = " + G(f.delta_sigma_C_Pa / kMPa) + " MPa at 2e6, m1 = " + G(f.m1) +
         ", m2 = " + G(f.m2) + ", knee " + G(f.knee_cycles) + ", cut-off " + G(f.cutoff_cycles) + " cycles";
}

}  // namespace

const StageDescriptor& FatigueStage() {
  // Besides [fatigue]: what section.html prints beside the numbers, the
  // section's name and notch factor and the load cases' descriptions.
  static const StageDescriptor stage = WithTasks(WithInputs<FatigueStageInputs>({"fatigue",
                                     "miner-1",
                                     {"fatigue", "grip.section_aa.designation", "grip.section_aa.K_t_normal",
                                      "load_cases[*].id", "load_cases[*].description"},
                                     {},
                                     {},
                                     {&SpectrumDamageContract(), &PassageDamageContract()}}), &FatigueStageTasks);
  return stage;
}

std::string FatigueStageInputHash(const Installation& installation, const std::vector<PassageCyclesFile>& passages) {
  return FatigueStageInputHash(FatigueStageInputs::From(installation), passages);
}

std::string FatigueStageInputHash(const FatigueStageInputs& inputs, const std::vector<PassageCyclesFile>& passages) {
  StageInputs run;
  std::ostringstream text;
  text.precision(17);
  for (const PassageCyclesFile& p : passages) {
    text << "LC" << p.load_case_id << " at " << p.speed_m_per_s << " m/s; ";
    run.tables.push_back(p.file);
  }
  run.options = text.str();
  return InputHashOf(FatigueStage(), {}, CanonicalText(inputs), run);
}

namespace {

// The spectrum's damage at every critical point: each passage's cycles read
// and summed by Miner's rule, weighted by the spectrum's shares (docs/fatigue.md).
struct SpectrumAssessment {
  SnCurve curve;
  PartialFactors factors;
  std::vector<PassageCycles> passages;
  std::vector<const PassageCycles*> entry_passage;  // per spectrum entry, into passages
  std::vector<std::string> points;
  double passages_per_year = 0.0;
  std::vector<double> damage_per_year;  // per point
  std::size_t governing = 0;            // the point of the largest damage per year
  double total_per_year = 0.0, years = 0.0, life_damage = 0.0, equivalent_Pa = 0.0;
};

SpectrumAssessment AssessSpectrum(const FatigueParameters& f, const std::vector<PassageCyclesFile>& sources) {
  // Every member without a default of its own named (-Wmissing-field-initializers).
  SpectrumAssessment a{.curve = CurveOf(f),
                       .factors = PartialFactors{f.load_factor, f.partial_factor},
                       .passages = {},
                       .entry_passage = {},
                       .points = {},
                       .passages_per_year = 0.0,
                       .damage_per_year = {}};
  for (const PassageCyclesFile& source : sources) {
    a.passages.push_back(ReadCycles(source));
    PassageCycles& p = a.passages.back();
    for (const std::vector<RainflowCycle>& cycles : p.cycles)
      p.damage.push_back(MinerDamage(cycles, a.curve, a.factors, kMPa));
    if (p.points != a.passages.front().points)
      throw InputError(source.file.string() + ": critical points differ from " +
                       a.passages.front().source.file.string() + " (rerun simulate)");
  }
  if (a.passages.empty()) throw InputError(f.where + ": no passage with section cycles to assess");
  a.points = a.passages.front().points;
  a.passages_per_year = f.passages_per_hour * f.hours_per_year;
  for (const FatigueSpectrumEntry& e : f.spectrum) {
    const PassageCycles* found = nullptr;
    for (const PassageCycles& p : a.passages)
      if (p.source.load_case_id == e.load_case_id && SameSpeed(p.source.speed_m_per_s, e.speed_m_per_s)) found = &p;
    if (found == nullptr)
      throw InputError(f.where + ".spectrum: load case " + std::to_string(e.load_case_id) + " at " + G(e.speed_m_per_s) +
                       " m/s was not simulated in this run; run every load case and speed of the spectrum");
    a.entry_passage.push_back(found);
  }
  a.damage_per_year.assign(a.points.size(), 0.0);
  for (std::size_t k = 0; k < f.spectrum.size(); ++k)
    for (std::size_t p = 0; p < a.points.size(); ++p)
      a.damage_per_year[p] += a.passages_per_year * f.spectrum[k].share * a.entry_passage[k]->damage[p];
  a.governing = static_cast<std::size_t>(std::max_element(a.damage_per_year.begin(), a.damage_per_year.end()) -
                                 a.damage_per_year.begin());
  a.total_per_year = a.damage_per_year[a.governing];
  a.years = a.total_per_year > 0.0 ? 1.0 / a.total_per_year : std::numeric_limits<double>::infinity();
  a.life_damage = a.total_per_year * f.design_life_years;
  a.equivalent_Pa = EquivalentRangeAt2e6(a.life_damage, a.curve, a.factors);
  return a;
}

// One spectrum entry at the governing point.
struct EntryDamage {
  double per_passage, per_year, fraction, max_range;
};

EntryDamage EntryDamageAt(const SpectrumAssessment& a, const FatigueSpectrumEntry& e, std::size_t k) {
  const PassageCycles& p = *a.entry_passage[k];
  EntryDamage d{p.damage[a.governing], 0.0, 0.0, 0.0};
  d.per_year = a.passages_per_year * e.share * d.per_passage;
  for (const RainflowCycle& c : p.cycles[a.governing]) d.max_range = std::max(d.max_range, c.range);
  d.fraction = a.total_per_year > 0.0 ? d.per_year / a.total_per_year : 0.0;
  return d;
}

// damage.csv: per spectrum entry, at the governing point.
SpringTable DamageTable(const FatigueParameters& f, const SpectrumAssessment& a, const std::string& input_hash) {
  SpringTable damage;
  damage.metadata = NewTableMetadata("simchair run (fatigue)", input_hash);
  damage.metadata.entries.push_back({"curve", CurveText(f)});
  damage.metadata.entries.push_back({"partial_factors", "gamma_Ff = " + G(f.load_factor) + ", gamma_Mf = " + G(f.partial_factor)});
  damage.metadata.entries.push_back({"governing_point", a.points[a.governing] + " (sigma_AA_" + a.points[a.governing] + "_MPa)"});
  damage.metadata.entries.push_back({"total_damage_per_year", G(a.total_per_year, 6)});
  damage.metadata.entries.push_back({"years_to_damage_1", std::isfinite(a.years) ? G(a.years, 6) : "never (no damaging cycle)"});
  const Eigen::Index rows = static_cast<Eigen::Index>(f.spectrum.size());
  Eigen::VectorXd id(rows), speed(rows), share(rows), passages(rows), per_passage(rows), per_year(rows),
      fraction(rows), max_range(rows);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const FatigueSpectrumEntry& e = f.spectrum[static_cast<std::size_t>(k)];
    const EntryDamage d = EntryDamageAt(a, e, static_cast<std::size_t>(k));
    id(k) = e.load_case_id, speed(k) = e.speed_m_per_s, share(k) = e.share;
    passages(k) = a.passages_per_year * e.share, per_passage(k) = d.per_passage, per_year(k) = d.per_year;
    fraction(k) = d.fraction, max_range(k) = d.max_range;
  }
  SpringTable table = SpectrumDamageContract().TableOf(
      {{"load_case_id", id}, {"speed_m_per_s", speed}, {"share", share}, {"passages_per_year", passages},
       {"damage_per_passage", per_passage}, {"damage_per_year", per_year}, {"damage_fraction", fraction},
       {"max_range_MPa", max_range}});
  table.metadata = std::move(damage.metadata);
  return table;
}

// passage_damage.csv: every simulated passage, every point.
SpringTable PassageDamageTable(const SpectrumAssessment& a, const TableMetadata& metadata) {
  const Eigen::Index rows = static_cast<Eigen::Index>(a.passages.size());
  Eigen::VectorXd load_case(rows), speed(rows), governing(rows);
  Eigen::MatrixXd at_point(rows, static_cast<Eigen::Index>(a.points.size()));
  for (Eigen::Index r = 0; r < rows; ++r) {
    const auto& passage = a.passages[static_cast<std::size_t>(r)];
    load_case(r) = passage.source.load_case_id, speed(r) = passage.source.speed_m_per_s;
    governing(r) = passage.damage[a.governing];
    for (std::size_t p = 0; p < a.points.size(); ++p) at_point(r, static_cast<Eigen::Index>(p)) = passage.damage[p];
  }
  TableContract::NamedColumns per_point;
  for (std::size_t p = 0; p < a.points.size(); ++p)
    per_point.emplace_back("damage_" + a.points[p], at_point.col(static_cast<Eigen::Index>(p)));
  SpringTable per_passage = PassageDamageContract().TableOf(
      {{"load_case_id", load_case}, {"speed_m_per_s", speed}, {"damage_per_passage", governing}}, per_point);
  per_passage.metadata = metadata;
  PassageDamageContract().CheckWritten(per_passage);
  return per_passage;
}

nlohmann::json FatigueJson(const FatigueParameters& f, const SpectrumAssessment& a) {
  nlohmann::json j;
  j["producer"] = "simchair run (fatigue)";
  j["version"] = kVersion;
  j["curve"] = CurveText(f);
  j["load_factor_gamma_Ff"] = f.load_factor;
  j["partial_factor_gamma_Mf"] = f.partial_factor;
  j["passages_per_year"] = a.passages_per_year;
  j["governing_point"] = a.points[a.governing];
  nlohmann::json per_point = nlohmann::json::object();
  for (std::size_t p = 0; p < a.points.size(); ++p) per_point[a.points[p]] = a.damage_per_year[p];
  j["damage_per_year_by_point"] = per_point;
  j["damage_per_year"] = a.total_per_year;
  j["years_to_damage_1"] = std::isfinite(a.years) ? nlohmann::json(a.years) : nlohmann::json(nullptr);
  j["design_life_years"] = f.design_life_years;
  j["damage_over_design_life"] = a.life_damage;
  j["equivalent_range_2e6_MPa"] = a.equivalent_Pa / kMPa;
  return j;
}

// Histograms: per load case of the spectrum, the governing point's cycles per speed.
std::vector<SvgPlot> RainflowPlots(const FatigueParameters& f, const SpectrumAssessment& a, const fs::path& out_dir) {
  constexpr std::size_t kBins = 30;
  const std::size_t g = a.governing;
  const double cutoff_MPa = a.curve.cutoff_range_Pa() / (a.factors.load * a.factors.strength) / kMPa;
  std::vector<int> ids;
  for (const FatigueSpectrumEntry& e : f.spectrum)
    if (std::find(ids.begin(), ids.end(), e.load_case_id) == ids.end()) ids.push_back(e.load_case_id);
  std::vector<SvgPlot> plots;
  for (const int id : ids) {
    double max_range = 0.0;
    for (std::size_t k = 0; k < f.spectrum.size(); ++k)
      if (f.spectrum[k].load_case_id == id)
        for (const RainflowCycle& c : a.entry_passage[k]->cycles[g]) max_range = std::max(max_range, c.range);
    std::string script = "set title 'Rainflow histogram, LC " + std::to_string(id) + ", sigma at point " + a.points[g] +
                         " of A-A (one passage)'\nset xlabel 'stress range (MPa)'\nset ylabel 'cycles per passage'\n"
                         "set logscale y\nset grid\nset key outside right\n";
    script += "set arrow from " + G(cutoff_MPa, 8) + ", graph 0 to " + G(cutoff_MPa, 8) +
              ", graph 1 nohead dt 2 lc rgb 'red'\nset label 'cut-off / gamma' at " + G(cutoff_MPa, 8) +
              ", graph 0.95 right offset -0.5,0\n";
    std::string plot = "plot ";
    int series = 0;
    for (std::size_t k = 0; k < f.spectrum.size(); ++k) {
      if (f.spectrum[k].load_case_id != id) continue;
      const std::vector<double> counts = RangeHistogram(a.entry_passage[k]->cycles[g], kBins, max_range);
      std::string block = "v";
      block += std::to_string(series);
      const double width = max_range > 0.0 ? max_range / kBins : 1.0;
      std::vector<std::vector<double>> bins;
      for (std::size_t b = 0; b < kBins; ++b)
        if (counts[b] > 0.0) bins.push_back({(b + 0.5) * width, counts[b]});
      script += GnuplotDataBlock(block, bins, 8);
      plot += std::string(series ? ", " : "") + "$" + block + " with linespoints pt 7 title 'v = " +
              G(f.spectrum[k].speed_m_per_s) + " m/s'";
      ++series;
    }
    if (max_range <= 0.0) continue;  // nothing counted: no plot
    plots.push_back({out_dir / ("rainflow_lc" + std::to_string(id) + ".svg"), script + plot + "\n"});
  }
  return plots;
}

// section.html, the report's fatigue section.
std::string SectionHtml(const FatigueStageInputs& inputs, const SpectrumAssessment& a) {
  const FatigueParameters& f = inputs.fatigue;
  std::ostringstream rows_html;
  for (std::size_t k = 0; k < f.spectrum.size(); ++k) {
    const FatigueSpectrumEntry& e = f.spectrum[k];
    const EntryDamage d = EntryDamageAt(a, e, k);
    rows_html << "<tr><td>" << e.load_case_id << "</td><td style=\"text-align:left\">"
              << Escape(inputs.LoadCaseDescription(e.load_case_id)) << "</td><td>" << G(e.speed_m_per_s)
              << "</td><td>" << G(e.share) << "</td><td>" << G(a.passages_per_year * e.share) << "</td><td>"
              << G(d.per_passage) << "</td><td>" << G(d.per_year) << "</td><td>" << G(100.0 * d.fraction, 3)
              << "</td><td>" << (d.per_year > 0.0 ? G(1.0 / d.per_year) : "never") << "</td><td>" << G(d.max_range)
              << "</td></tr>\n";
  }
  std::ostringstream html;
  html << "<h2>Fatigue of section A-A</h2>\n<p>Normal stress at the critical points of A-A (section "
       << Escape(a.passages.front().points.empty() ? "" : inputs.section_designation.empty()
                                                             ? std::string("explicit properties")
                                                             : inputs.section_designation)
       << ", K_t = " << G(inputs.section_K_t_normal) << "), rainflow-counted per passage (ASTM "
       << "E1049-85), damage by Miner's rule on " << Escape(CurveText(f)) << "; gamma_Ff = " << G(f.load_factor)
       << ", gamma_Mf = " << G(f.partial_factor) << "; " << G(f.passages_per_hour) << " passages/h x "
       << G(f.hours_per_year) << " h/a = " << G(a.passages_per_year) << " passages a year. Governing point: <b>"
       << Escape(a.points[a.governing]) << "</b>.</p>\n";
  html << "<table id=\"damage\"><thead><tr><th>load case</th><th>description</th><th>speed (m/s)</th><th>share</th>"
          "<th>passages/a</th><th>damage per passage</th><th>damage per year</th><th>% of damage</th>"
          "<th>years to D = 1 (alone)</th><th>max range (MPa)</th></tr></thead><tbody>\n"
       << rows_html.str() << "<tr class=\"worst\"><td>total</td><td></td><td></td><td>1</td><td>"
       << G(a.passages_per_year) << "</td><td></td><td>" << G(a.total_per_year) << "</td><td>100</td><td>"
       << (std::isfinite(a.years) ? G(a.years) : "never") << "</td><td></td></tr>\n</tbody></table>\n";
  html << "<p>Over a design life of " << G(f.design_life_years) << " years: D = " << G(a.life_damage)
       << "; equivalent constant-amplitude range at 2e6 cycles Delta_sigma_E,2 = " << G(a.equivalent_Pa / kMPa)
       << " MPa (D &lt;= 1 when gamma_Ff Delta_sigma_E,2 &lt;= Delta_sigma_C / gamma_Mf). Damage per year by point:";
  for (std::size_t p = 0; p < a.points.size(); ++p) html << " " << Escape(a.points[p]) << " " << G(a.damage_per_year[p]);
  html << ". Tables: <code>fatigue/damage.csv</code>, <code>fatigue/passage_damage.csv</code>, "
          "<code>fatigue/fatigue.json</code>.</p>\n";
  return html.str();
}

}  // namespace

void RunFatigueStage(const Installation& installation, const std::vector<PassageCyclesFile>& sources,
                     const fs::path& out_dir, GnuplotSession& plotter, const Log& log) {
  RunFatigueStage(FatigueStageInputs::From(installation), sources, out_dir, plotter, log);
}

void RunFatigueStage(const FatigueStageInputs& inputs, const std::vector<PassageCyclesFile>& sources,
                     const fs::path& out_dir, GnuplotSession& plotter, const Log& log) {
  const FatigueParameters& f = inputs.fatigue;
  const SpectrumAssessment a = AssessSpectrum(f, sources);
  const SpringTable damage = DamageTable(f, a, FatigueStageInputHash(inputs, sources));
  SpectrumDamageContract().CheckWritten(damage);
  WriteSpringTable(out_dir / SpectrumDamageContract().file, damage);
  WriteSpringTable(out_dir / PassageDamageContract().file, PassageDamageTable(a, damage.metadata));
  WriteFileAtomically(out_dir / "fatigue.json", FatigueJson(f, a).dump(2) + "\n");
  const std::vector<SvgPlot> plots = RainflowPlots(f, a, out_dir);
  if (!plots.empty()) plotter.Render(plots);
  WriteFileAtomically(out_dir / "section.html", SectionHtml(inputs, a));
  log.Info("fatigue: damage per year " + G(a.total_per_year) + " at point " + a.points[a.governing] + ", " +
           (std::isfinite(a.years) ? G(a.years) + " years to D = 1" : std::string("no damaging cycle")));
}

std::map<std::pair<int, double>, double> ReadPassageDamage(const fs::path& fatigue_dir) {
  const SpringTable table = ReadSpringTable(fatigue_dir / PassageDamageContract().file, PassageDamageContract().ReadOptions());
  std::map<std::pair<int, double>, double> damage;
  for (Eigen::Index r = 0; r < table.values.rows(); ++r)
    damage[{static_cast<int>(table.values(r, 0)), table.values(r, 1)}] = table.values(r, 2);
  return damage;
}

void AppendDamageColumn(const fs::path& fatigue_dir, SpringTable* summary) {
  const std::map<std::pair<int, double>, double> damage = ReadPassageDamage(fatigue_dir);
  const Eigen::Index rows = summary->values.rows(), cols = summary->values.cols();
  summary->values.conservativeResize(rows, cols + 1);
  summary->columns.push_back("damage_per_passage");
  summary->metadata.entries.push_back({"damage_per_passage", "Miner's sum of one passage at the governing point of "
                                                             "A-A (fatigue/damage.csv)"});
  const Eigen::Index lc = summary->ColumnIndex("load_case_id"), v = summary->ColumnIndex("speed_m_per_s");
  for (Eigen::Index r = 0; r < rows; ++r) {
    double value = 0.0;
    for (const auto& [key, d] : damage)
      if (key.first == static_cast<int>(summary->values(r, lc)) && SameSpeed(key.second, summary->values(r, v))) value = d;
    summary->values(r, cols) = value;
  }
}

}  // namespace simchair
