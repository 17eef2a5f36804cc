// The readers of the installation file's run sections: [simulation] (the
// integrator's tolerances and initial state), [[load_cases]] (the paper's
// Table 1, each total mass checked against its parts) and [fatigue] (S-N
// curve, partial factors, load spectrum; read after the load cases, which the
// spectrum names). Called by core/installation.cpp's Read last.
#include "core/installation_sections.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/units.h"

namespace simchair::installation_toml {

// [simulation] (optional; defaults from the tolerance study, docs/dynamics.md).
void ReadSimulation(TableReader& top, Installation* inst) {
  SimulationControls& sim = inst->simulation;
  sim.relative_tolerance = 1e-7;  // tolerance study, docs/dynamics.md: joint moments to ~1e-7 of peak
  sim.absolute_tolerance = 1e-10;
  sim.output_interval_s = 1e-3;
  if (auto r = top.OptionalSub("simulation")) {
    sim.relative_tolerance = r->NumberOr("relative_tolerance", sim.relative_tolerance);
    sim.absolute_tolerance = r->NumberOr("absolute_tolerance", sim.absolute_tolerance);
    sim.output_interval_s = r->NumberOr("output_interval", sim.output_interval_s);
    if (r->Has("initial_state")) {
      const std::string state = r->String("initial_state");
      if (state == "entry") sim.initial_state = SimulationControls::InitialState::kEntry;
      else if (state == "start") sim.initial_state = SimulationControls::InitialState::kStart;
      else r->Fail("initial_state", "got \"" + state + "\", expected \"entry\" or \"start\"");
    }
    sim.entry_swing_phases = r->IntegerOr("entry_swing_phases", 0, std::numeric_limits<int>::min(),
                                          std::numeric_limits<int>::max());
    FailOnProblems(*r, Problems(sim));
    r->Finish();
  }
}

// [[load_cases]]: Table 1; each total mass checked against its parts.
void ReadLoadCases(TableReader& top, const std::string& file_name, Installation* inst) {
  const toml::array& cases = top.Array("load_cases");
  if (cases.empty()) top.Fail("load_cases", "got an empty array, expected at least one [[load_cases]]");
  std::set<int> ids;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = "load_cases[" + std::to_string(i) + "]";
    if (!cases[i].is_table()) top.Fail(path, "got " + Describe(cases[i]) + ", expected a table");
    TableReader r(*cases[i].as_table(), path, file_name);
    LoadCase lc;
    lc.id = r.Integer("id", 0, 1000000);
    if (!ids.insert(lc.id).second) r.Fail("id", "got " + std::to_string(lc.id) + ", expected a unique id");
    lc.description = r.String("description");
    lc.total_mass_kg = r.Number("total_mass");
    const double phi0_deg = r.Number("phi0_deg");
    CheckAngle(r, "phi0_deg", phi0_deg, -kMaximumPhi0_deg, kMaximumPhi0_deg);
    lc.phi0_rad = phi0_deg * kDegree;
    const toml::array& payload = r.Array("payload");
    double mass_sum = inst->grip.mass_kg + inst->hanger_chair.mass_kg;
    for (std::size_t j = 0; j < payload.size(); ++j) {
      const std::string item_path = path + ".payload[" + std::to_string(j) + "]";
      if (!payload[j].is_table()) r.Fail("payload[" + std::to_string(j) + "]",
                                         "got " + Describe(payload[j]) + ", expected { mass = .., seat = .. } "
                                         "or { mass = .., at = [x, y, z] }");
      TableReader p(*payload[j].as_table(), item_path, file_name);
      PayloadItem item;
      item.mass_kg = p.Number("mass");
      if (p.Has("seat") == p.Has("at"))
        p.Fail("seat", "expected exactly one of 'seat' (index into seats.lateral) and 'at' ([x, y, z] m from A)");
      if (p.Has("seat")) {
        const toml::node& node = p.Node("seat");
        const auto seat = node.value_exact<int64_t>();
        const int seats = static_cast<int>(inst->seats.lateral_m.size());
        if (!seat || *seat < 0 || *seat >= seats)
          p.Fail("seat", "got " + Describe(node) + ", expected a seat index 0.." + std::to_string(seats - 1) +
                             " (seats.lateral has " + std::to_string(seats) + " seats)");
        item.seat = static_cast<int>(*seat);
        item.p_AP = {inst->seats.lateral_m[*item.seat], inst->seats.forward_m, inst->seats.height_m};
      } else {
        item.p_AP = p.Vector3("at");
      }
      p.Finish();
      mass_sum += item.mass_kg;
      lc.payload.push_back(item);
    }
    FailOnProblems(r, Problems(lc));
    if (std::abs(mass_sum - lc.total_mass_kg) > 0.01)
      r.Fail("total_mass", "load case " + std::to_string(lc.id) + " (" + lc.description + "): total_mass = " +
                               Format(lc.total_mass_kg) + " kg but grip + hanger_chair + payload = " +
                               Format(mass_sum) + " kg; expected equal within 0.01 kg");
    r.Finish();
    inst->load_cases.push_back(std::move(lc));
  }
}

namespace {

// [fatigue]'s S-N curve: either EN 1993-1-9's detail category (delta_sigma_c
// with its slopes, knee and cut-off) or explicit points.
void ReadSnCurve(TableReader& r, FatigueParameters* f) {
  if (r.Has("delta_sigma_c") == r.Has("sn_points"))
    r.Fail("delta_sigma_c", "expected exactly one of delta_sigma_c (Pa at 2e6 cycles, EN 1993-1-9 detail "
                            "category) and sn_points ([[cycles, range_Pa], ...])");
  if (r.Has("delta_sigma_c")) {
    f->delta_sigma_C_Pa = r.Number("delta_sigma_c");
    f->m1 = r.NumberOr("m1", 3.0);
    f->m2 = r.NumberOr("m2", 5.0);
    f->knee_cycles = r.NumberOr("knee_cycles", 5e6);
    f->cutoff_cycles = r.NumberOr("cutoff_cycles", 1e8);
    return;
  }
  const toml::array& points = r.Array("sn_points");
  // Empty points are the detail-category form in the value; the file's to refuse.
  if (points.size() < 2)
    r.Fail("sn_points", "got " + std::to_string(points.size()) + " points, expected at least 2 [cycles, range_Pa]");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "sn_points[" + std::to_string(i) + "]";
    const toml::array* pair = points[i].as_array();
    if (pair == nullptr || pair->size() != 2)
      r.Fail(key, "got " + Describe(points[i]) + ", expected [cycles, range_Pa]");
    f->sn_points.emplace_back(r.CheckedNumber((*pair)[0], key + "[0]", Sign::kAny),
                              r.CheckedNumber((*pair)[1], key + "[1]", Sign::kAny));
  }
}

// [fatigue].spectrum: { load_case, speed, share } items, each load case and
// speed once, the shares summing to 1.
std::vector<FatigueSpectrumEntry> ReadFatigueSpectrum(TableReader& r, const Installation& inst) {
  std::vector<FatigueSpectrumEntry> entries;
  const toml::array& spectrum = r.Array("spectrum");
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const std::string path = "fatigue.spectrum[" + std::to_string(i) + "]";
    if (!spectrum[i].is_table())
      r.Fail("spectrum[" + std::to_string(i) + "]", "got " + Describe(spectrum[i]) +
                                                    ", expected { load_case = id, speed = m/s, share = 0..1 }");
    TableReader e(*spectrum[i].as_table(), path, r.file());
    FatigueSpectrumEntry entry;
    entry.load_case_id = e.Integer("load_case", 0, 1000000);
    bool known = false;
    std::string ids;
    for (const LoadCase& lc : inst.load_cases) {
      known = known || lc.id == entry.load_case_id;
      ids += (ids.empty() ? "" : ", ") + std::to_string(lc.id);
    }
    if (!known) e.Fail("load_case", "got " + std::to_string(entry.load_case_id) + ", expected a load case id (" + ids + ")");
    // Checked against rope.speeds by `check` and `run` (pipeline/input_checks.h),
    // not here: a sweep's grid may set rope.speeds, and `simchair run`
    // skips the fatigue stage with a warning naming the entry when its
    // passage was not simulated.
    entry.speed_m_per_s = e.Number("speed");
    entry.share = e.Number("share");
    e.Finish();
    entries.push_back(entry);
  }
  return entries;
}

}  // namespace

// [fatigue]: S-N curve, partial factors and the load spectrum (after the
// load cases, which the spectrum names).
FatigueParameters ReadFatigue(TableReader r, const Installation& inst) {
  FatigueParameters f;
  f.present = true;
  f.where = r.file() + ": fatigue";
  if (!inst.grip.section_aa.described)
    r.Fail("spectrum", "a fatigue assessment needs the section: write grip.section_aa as a table "
                       "([grip.section_aa] with centre and a designation or explicit properties)");
  ReadSnCurve(r, &f);
  f.partial_factor = r.NumberOr("partial_factor", 1.0);
  f.load_factor = r.NumberOr("load_factor", 1.0);
  f.passages_per_hour = r.Number("passages_per_hour");
  f.hours_per_year = r.Number("hours_per_year");
  f.design_life_years = r.NumberOr("design_life_years", 40.0);
  f.spectrum = ReadFatigueSpectrum(r, inst);
  FailOnProblems(r, Problems(f));
  r.Finish();
  return f;
}

}  // namespace simchair::installation_toml
