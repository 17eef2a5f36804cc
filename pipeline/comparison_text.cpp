// The verdict and the terminal summary of `simchair compare`
// (pipeline/run_comparison.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "pipeline/peak_validity.h"
#include "pipeline/run_comparison.h"

namespace simchair {
namespace {

std::string Format(const char* format, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

std::string FatigueClause(const RunComparison& c) {
  const double ya = c.a.years_to_damage_1, yb = c.b.years_to_damage_1;
  if (std::isnan(ya) || std::isnan(yb)) return "; fatigue life not assessed in " + std::string(std::isnan(ya) ? "A" : "B");
  if (ya == yb) return " and leaves the fatigue life at " + YearsText(ya);
  return std::string(yb > ya ? " and extends" : " and shortens") + " the fatigue life from " +
         (std::isinf(ya) ? YearsText(ya) : Format("%.4g", ya)) + " to " + YearsText(yb);
}

std::string GoverningLine(const RunComparison& c, Governing q) {
  const GoverningInfo info = Describe(q);
  const PassageFacts& ga = c.a.passages[c.Governs(c.a, q)];
  const PassageFacts& gb = c.b.passages[c.Governs(c.b, q)];
  const double a = Value(ga, q), b = Value(gb, q);
  std::ostringstream s;
  s << "  " << info.label << ": A " << Format("%.6g", a * info.scale) << " " << info.unit << " (" << CaseName(ga.row)
    << "), B " << Format("%.6g", b * info.scale) << " " << info.unit << " (" << CaseName(gb.row) << ")";
  if (std::isfinite(a) && std::isfinite(b)) s << ", B - A " << Format("%+.4g", (b - a) * info.scale) << " " << info.unit;
  return s.str() + "\n";
}

std::string Contact(const char* name, const RingContact& a, const RingContact& b, const char* unit, double scale) {
  std::ostringstream s;
  s << name << ": in contact " << Format("%.3g -> %.3g s", a.time_s, b.time_s) << ", peak "
    << Format("%.4g -> ", a.peak * scale) << Format("%.4g ", b.peak * scale) << unit;
  if (std::isfinite(a.depth_m) && std::isfinite(b.depth_m))
    s << ", depth " << Format("%.3g -> %.3g mm", 1e3 * a.depth_m, 1e3 * b.depth_m);
  else
    s << ", depth not recorded";
  return s.str();
}

// Every peak of summary.csv that changed, the largest first: |B - A| over the
// largest |A| of that peak over the cases (absolute change, in units of the
// peak's own scale); the first `limit` of them.
std::string PeakChanges(const RunComparison& c, std::size_t limit) {
  const auto& names = SummaryPeakNames();
  struct PeakChange {
    std::size_t change, peak;
    double weight;
    bool within;  // the peak from computed curves only in A and in B
  };
  std::vector<PeakChange> changes;
  for (std::size_t p = 0; p < names.size(); ++p) {
    double scale = 0.0;
    for (const PassageFacts& a : c.a.passages) scale = std::max(scale, std::abs(a.row.peaks[p].value));
    for (std::size_t k = 0; k < c.cases.size(); ++k) {
      const double delta = std::abs(c.b.passages[c.cases[k].b].row.peaks[p].value -
                                    c.a.passages[c.cases[k].a].row.peaks[p].value);
      const bool within = c.a.passages[c.cases[k].a].row.peaks[p].within_curves &&
                          c.b.passages[c.cases[k].b].row.peaks[p].within_curves;
      if (delta > 0.0) changes.push_back({k, p, scale > 0.0 ? delta / scale : delta, within});
    }
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const PeakChange& x, const PeakChange& y) {
                     if (x.within != y.within) return x.within;
                     return x.weight > y.weight;
                   });
  std::ostringstream s;
  s << changes.size() << " of " << names.size() * c.cases.size() << " peaks changed";
  if (changes.empty()) return s.str() + "\n";
  s << "; the largest (|B - A| over the peak's largest |A|), at most " << limit << ":\n";
  char line[200];
  for (std::size_t i = 0; i < changes.size() && i < limit; ++i) {
    const PeakChange& pc = changes[i];
    const double a = c.a.passages[c.cases[pc.change].a].row.peaks[pc.peak].value;
    const double b = c.b.passages[c.cases[pc.change].b].row.peaks[pc.peak].value;
    std::snprintf(line, sizeof(line), "  %-14s %-16s %14.6g %14.6g %+14.6g %8.2f%% of the largest%s\n",
                  CaseName(c.a.passages[c.cases[pc.change].a].row).c_str(), names[pc.peak].c_str(), a, b, b - a,
                  100.0 * pc.weight, pc.within ? "" : "  (on a table's extension)");
    s << line;
  }
  return s.str();
}

}  // namespace

bool AnyChange(const RunComparison& c) {
  const double ya = c.a.years_to_damage_1, yb = c.b.years_to_damage_1;
  if (ya != yb && !(std::isnan(ya) && std::isnan(yb))) return true;
  for (const CaseChange& change : c.cases) {
    if (change.weight > 0.0) return true;
    const SummaryRow &a = c.a.passages[change.a].row, &b = c.b.passages[change.b].row;
    for (std::size_t p = 0; p < a.peaks.size() && p < b.peaks.size(); ++p)
      if (a.peaks[p].value != b.peaks[p].value) return true;
  }
  return false;
}

std::string YearsText(double years) {
  if (std::isnan(years)) return "not assessed";
  if (std::isinf(years)) return "unlimited (no damaging cycle)";
  return Format("%.4g years", years);
}

std::string ContactCause(const PassageFacts& a, const PassageFacts& b) {
  auto relative = [](const RingContact& x, const RingContact& y) {
    const double m = std::max(std::abs(x.peak), std::abs(y.peak));
    const double t = std::max(x.time_s, y.time_s);
    return std::max(m > 0.0 ? std::abs(y.peak - x.peak) / m : 0.0, t > 0.0 ? std::abs(y.time_s - x.time_s) / t : 0.0);
  };
  const double hold = relative(a.hold_down, b.hold_down), guide = relative(a.guide_ring, b.guide_ring);
  if (hold == 0.0 && guide == 0.0) return "neither ring's contact changed";
  return guide >= hold ? "the guide ring's contact changed most" : "the hold-down ring's contact changed most";
}

std::string ContactText(const PassageFacts& a, const PassageFacts& b) {
  return "  " + ContactCause(a, b) + "\n    " + Contact("hold-down ring", a.hold_down, b.hold_down, "N m", 1.0) +
         "\n    " + Contact("guide ring", a.guide_ring, b.guide_ring, "kN", 1e-3) + "\n";
}

std::string Verdict(const RunComparison& c) {
  if (!AnyChange(c))
    return std::string("B gives the same loads as A") +
           (c.inputs_recorded && c.differences.empty() ? ": no input differs" : "");
  const GoverningInfo info = Describe(Governing::kC);
  const PassageFacts& ga = c.a.passages[c.Governs(c.a, Governing::kC)];
  const PassageFacts& gb = c.b.passages[c.Governs(c.b, Governing::kC)];
  const double a = Value(ga, Governing::kC), b = Value(gb, Governing::kC);
  std::string where = CaseName(ga.row);
  if (CaseName(gb.row) != where) where = "A: " + where + ", B: " + CaseName(gb.row);
  std::string out;
  if (a == b) {
    out = "B leaves the governing |C| at " + Format("%.3g kN", a * info.scale) + " (" + where + ")";
  } else {
    out = std::string("B ") + (b < a ? "lowers" : "raises") + " the governing |C| by " +
          Format("%.3g kN", std::abs(b - a) * info.scale) + " (" + Format("%+.2g %%", 100.0 * (b - a) / a) + ", " +
          where + ")";
  }
  return out + FatigueClause(c);
}

std::string ComparisonText(const RunComparison& c) {
  std::ostringstream s;
  s << Verdict(c) << "\nA = " << c.a.dir.string() << "\nB = " << c.b.dir.string() << "\n";
  if (!c.only_a.empty()) s << "only in A (not compared): " << c.only_a << "\n";
  if (!c.only_b.empty()) s << "only in B (not compared): " << c.only_b << "\n";
  if (!c.inputs_recorded) {
    s << "inputs: not recorded in " << (c.a.inputs ? "B" : "A")
      << " (a run of an older simchair keeps no installation.toml; rerun it)\n";
  } else if (c.differences.empty()) {
    s << "no input differs\n";
  } else {
    s << "inputs that differ (" << c.differences.size() << "):\n";
    for (const InputDifference& d : c.differences) s << "  " << d.key << ": A " << d.a << ", B " << d.b << "\n";
  }
  s << "governing case (largest of each quantity over the load cases and speeds):\n";
  for (const Governing q : kGoverningQuantities) s << GoverningLine(c, q);
  s << "  fatigue life (years to D = 1): A " << YearsText(c.a.years_to_damage_1)
    << (c.a.fatigue_governs.empty() ? "" : " (" + c.a.fatigue_governs + ")") << ", B "
    << YearsText(c.b.years_to_damage_1) << (c.b.fatigue_governs.empty() ? "" : " (" + c.b.fatigue_governs + ")")
    << "\n";
  if (!AnyChange(c)) {
    s << "no changes: all " << SummaryPeakNames().size() * c.cases.size() << " peaks of the " << c.cases.size()
      << " load cases and speeds and the fatigue life are identical\n";
    return s.str();
  }
  // Which contact caused the change: in the governing passage of |C| and in the case that changed most.
  const std::size_t governing_c = c.Governs(c.a, Governing::kC);
  for (const CaseChange& change : c.cases) {
    const bool first = &change == &c.cases.front() && change.weight > 0.0;
    if (!first && change.a != governing_c) continue;
    s << "ring contacts in " << CaseName(c.a.passages[change.a].row)
      << (change.a == governing_c ? " (the governing passage of |C|)" : "")
      << (first && change.weight > 0.0 ? " (the case that changed most)" : "") << ":\n"
      << ContactText(c.a.passages[change.a], c.b.passages[change.b]);
  }
  s << "load cases and speeds, largest change in the governing quantities first:\n";
  char line[240];
  std::snprintf(line, sizeof(line), "  %-16s %11s %11s %10s %11s %11s %10s %9s %9s\n", "case", "|C|_A kN", "|C|_B kN",
                "B-A kN", "|M_C|_A N m", "|M_C|_B N m", "B-A N m", "vM_A MPa", "vM_B MPa");
  s << line;
  for (const CaseChange& change : c.cases) {
    if (!change.within_curves && (&change == &c.cases.front() || (&change - 1)->within_curves))
      s << "  -- ranked apart: passages that left a table's computed range (marked A / B; their peaks rest on its "
           "linear extension, no result to rank by):\n";
    const PassageFacts &a = c.a.passages[change.a], &b = c.b.passages[change.b];
    const double ca = Value(a, Governing::kC) * 1e-3, cb = Value(b, Governing::kC) * 1e-3;
    const double ma = Value(a, Governing::kMC), mb = Value(b, Governing::kMC);
    std::snprintf(line, sizeof(line), "  %-16s %11.5g %11.5g %+10.4g %11.5g %11.5g %+10.4g %9.4g %9.4g  %s\n",
                  CaseName(a.row).c_str(), ca, cb, cb - ca, ma, mb, mb - ma, Value(a, Governing::kStressAA),
                  Value(b, Governing::kStressAA), BeyondMark(c, change).c_str());
    s << line;
  }
  s << PeakChanges(c, 20);
  const PassageFacts& ga = c.a.passages[c.Governs(c.a, Governing::kC)];
  const PassageFacts& gb = c.b.passages[c.Governs(c.b, Governing::kC)];
  s << "validity of the governing |C|: A " << CaseName(ga.row) << " " << PeakValidity(ga.row, 0) << "; B "
    << CaseName(gb.row) << " " << PeakValidity(gb.row, 0) << "\n";
  return s.str();
}

}  // namespace simchair
