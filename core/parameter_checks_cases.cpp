// The checks of the run sections' parameter types (core/parameter_checks.h):
// [simulation], a [[load_cases]] entry, [fatigue] with its S-N curve and
// spectrum. What needs the file's other tables stays in the reader
// (installation_case_sections.cpp): a load case's id unique among the cases,
// its phi0_deg in the file's degrees, its total mass against grip +
// hanger_chair, a payload's seat index into seats.lateral; fatigue's section
// (grip.section_aa described) and its spectrum's load-case ids.
#include <cmath>
#include <string>
#include <vector>

#include "core/parameter_checks.h"
#include "core/parameter_problem_list.h"

namespace simchair {
using parameter_checks::ProblemList;
using parameter_checks::ValueText;

std::vector<ParameterProblem> Problems(const SimulationControls& sim) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("relative_tolerance", sim.relative_tolerance);
  c.Positive("absolute_tolerance", sim.absolute_tolerance);
  c.Positive("output_interval", sim.output_interval_s);
  c.IntegerIn("entry_swing_phases", sim.entry_swing_phases, 0, SimulationControls::kMaxEntrySwingPhases);
  return out;
}

std::vector<ParameterProblem> Problems(const LoadCase& load_case) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.IntegerIn("id", load_case.id, 0, 1000000);
  c.Positive("total_mass", load_case.total_mass_kg);
  for (std::size_t j = 0; j < load_case.payload.size(); ++j) {
    const std::string item = "payload[" + std::to_string(j) + "]";
    c.Positive(item + ".mass", load_case.payload[j].mass_kg);
    for (int i = 0; i < 3; ++i) c.Finite(item + ".at[" + std::to_string(i) + "]", load_case.payload[j].p_AP(i));
  }
  return out;
}

namespace {

// EN 1993-1-9's detail category with its slopes, knee and cut-off, or
// explicit points of a falling curve.
void CheckSnCurve(const FatigueParameters& f, ProblemList& c) {
  if (f.sn_points.empty()) {
    c.Positive("delta_sigma_c", f.delta_sigma_C_Pa);
    c.Positive("m1", f.m1);
    c.Positive("m2", f.m2);
    const bool knee = c.Positive("knee_cycles", f.knee_cycles);
    const bool cutoff = c.Positive("cutoff_cycles", f.cutoff_cycles);
    if (knee && !(f.knee_cycles >= 2e6))
      c.Fail("knee_cycles", "got " + ValueText(f.knee_cycles) + ", expected at least 2e6 (EN 1993-1-9: 5e6)");
    if (knee && cutoff && !(f.cutoff_cycles > f.knee_cycles))
      c.Fail("cutoff_cycles", "got " + ValueText(f.cutoff_cycles) + ", expected more than knee_cycles = " +
                                  ValueText(f.knee_cycles) + " (EN 1993-1-9: 1e8)");
    return;
  }
  if (f.sn_points.size() < 2)
    c.Fail("sn_points", "got " + std::to_string(f.sn_points.size()) + " points, expected at least 2 [cycles, range_Pa]");
  for (std::size_t i = 0; i < f.sn_points.size(); ++i) {
    const std::string key = "sn_points[" + std::to_string(i) + "]";
    const auto [n, range] = f.sn_points[i];
    if (!c.Positive(key + "[0]", n) || !c.Positive(key + "[1]", range)) continue;
    if (i > 0 && !(n > f.sn_points[i - 1].first && range < f.sn_points[i - 1].second))
      c.Fail(key, "got [" + ValueText(n) + ", " + ValueText(range) + "], expected more cycles and a smaller range "
                  "than the point before (a falling S-N curve)");
  }
}

// Each load case and speed once, the shares summing to 1.
void CheckSpectrum(const std::vector<FatigueSpectrumEntry>& spectrum, ProblemList& c) {
  if (spectrum.empty()) c.Fail("spectrum", "got an empty array, expected { load_case, speed, share } items");
  double sum = 0.0;
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const std::string path = "spectrum[" + std::to_string(i) + "].";
    const FatigueSpectrumEntry& entry = spectrum[i];
    c.IntegerIn(path + "load_case", entry.load_case_id, 0, 1000000);
    c.Positive(path + "speed", entry.speed_m_per_s);
    if (c.NonNegative(path + "share", entry.share) && entry.share > 1.0)
      c.Fail(path + "share", "got " + ValueText(entry.share) + ", expected a share of passages 0..1");
    for (std::size_t j = 0; j < i; ++j)
      if (spectrum[j].load_case_id == entry.load_case_id && spectrum[j].speed_m_per_s == entry.speed_m_per_s) {
        c.Fail(path + "load_case", "load case " + std::to_string(entry.load_case_id) + " at " +
                                       ValueText(entry.speed_m_per_s) +
                                       " m/s is in the spectrum twice; expected each load case and speed once");
        break;
      }
    sum += entry.share;
  }
  if (!spectrum.empty() && std::abs(sum - 1.0) > 1e-6)
    c.Fail("spectrum", "the shares sum to " + ValueText(sum) + ", expected 1 (within 1e-6): every passage has one "
                       "load case and speed");
}

}  // namespace

std::vector<ParameterProblem> Problems(const FatigueParameters& fatigue) {
  std::vector<ParameterProblem> out;
  if (!fatigue.present) return out;
  ProblemList c(&out);
  CheckSnCurve(fatigue, c);
  c.Positive("partial_factor", fatigue.partial_factor);
  c.Positive("load_factor", fatigue.load_factor);
  c.Positive("passages_per_hour", fatigue.passages_per_hour);
  if (c.Positive("hours_per_year", fatigue.hours_per_year) && fatigue.hours_per_year > 8784.0)
    c.Fail("hours_per_year", "got " + ValueText(fatigue.hours_per_year) + ", expected at most 8784 (a leap year)");
  c.Positive("design_life_years", fatigue.design_life_years);
  CheckSpectrum(fatigue.spectrum, c);
  return out;
}

template void Validate(const SimulationControls&, const std::string&);
template void Validate(const LoadCase&, const std::string&);
template void Validate(const FatigueParameters&, const std::string&);

}  // namespace simchair
