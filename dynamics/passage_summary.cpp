#include "dynamics/passage_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "dynamics/timeseries_table.h"
#include "simchair/version.h"

namespace simchair {
namespace {

const char* PhaseName(PassagePhase phase) {
  switch (phase) {
    case PassagePhase::kStraightBefore: return "straight before";
    case PassagePhase::kBullWheel: return "bull wheel";
    case PassagePhase::kStraightAfter: return "straight after";
  }
  return "?";
}

void Track(PeakValue* peak, double value, const PassageSample& s) {
  if (std::abs(value) > std::abs(peak->value)) {
    peak->value = value;
    peak->t_s = s.t_s;
    peak->phase = s.phase;
  }
}

}  // namespace

PassageSummary Summarize(const PassageResult& result) {
  PassageSummary summary;
  std::vector<const PassageSample*> all;
  for (const PassageSample& s : result.samples) all.push_back(&s);
  for (const PassageSample& s : result.boundary_samples) all.push_back(&s);
  // Samples outer, columns inner: each sample is read once (a passage's
  // samples are several MB; a pass per column would stream them 37 times).
  std::vector<const TimeseriesColumn*> loads;
  for (const TimeseriesColumn& c : TimeseriesColumns())
    if (c.is_load) loads.push_back(&c);
  summary.peaks.reserve(loads.size() + 3);
  for (const TimeseriesColumn* c : loads) summary.peaks.push_back(PeakValue{c->name});
  for (const PassageSample* s : all)
    for (size_t i = 0; i < loads.size(); ++i) Track(&summary.peaks[i], loads[i]->get(*s), *s);
  PeakValue c_abs{"C_abs_N"}, mc_abs{"MC_abs_Nm"}, ma_abs{"MA_abs_Nm"};
  double max_mc_x = 0.0, max_ma_free = 0.0;
  summary.phi_min = {"phi_min_rad", std::numeric_limits<double>::infinity()};
  summary.phi_max = {"phi_max_rad", -std::numeric_limits<double>::infinity()};
  summary.hold_down_moment_peak = {"hold_down_M_Nm"};
  summary.guide_ring_force_peak = {"guide_ring_F_N"};
  for (const PassageSample* s : all) {
    Track(&c_abs, s->joint.C_1.norm(), *s);
    Track(&mc_abs, s->joint.MC_1.norm(), *s);
    Track(&ma_abs, s->joint.MA_1.norm(), *s);
    max_mc_x = std::max(max_mc_x, std::abs(s->joint.MC_pin_axis_Nm));
    max_ma_free = std::max({max_ma_free, std::abs(s->joint.MA_about_y0_Nm), std::abs(s->joint.MA_about_z1_Nm)});
    if (s->q(0) < summary.phi_min.value) summary.phi_min = {"phi_min_rad", s->q(0), s->t_s, s->phase};
    if (s->q(0) > summary.phi_max.value) summary.phi_max = {"phi_max_rad", s->q(0), s->t_s, s->phase};
    Track(&summary.hold_down_moment_peak, s->loads.hold_down_moment_Nm, *s);
    Track(&summary.guide_ring_force_peak, std::hypot(s->loads.guide_ring_F_h_N, s->loads.guide_ring_F_v_N), *s);
  }
  summary.peaks.push_back(c_abs);
  summary.peaks.push_back(mc_abs);
  summary.peaks.push_back(ma_abs);
  summary.mc_pin_axis_ratio = mc_abs.value > 0.0 ? max_mc_x / mc_abs.value : 0.0;
  summary.ma_free_axes_ratio = ma_abs.value > 0.0 ? max_ma_free / ma_abs.value : 0.0;
  summary.contacts = result.contacts;
  summary.statistics = result.statistics;
  return summary;
}

const PeakValue& PassageSummary::Peak(const std::string& name) const {
  for (const PeakValue& p : peaks)
    if (p.name == name) return p;
  throw std::out_of_range("no peak named " + name);
}

namespace {

void KeepLarger(PeakValue* envelope, const PeakValue& peak, int k) {
  if (std::abs(peak.value) > std::abs(envelope->value)) {
    const std::string name = envelope->name;
    *envelope = peak;
    envelope->name = name;
    envelope->entry_swing_phase = k;
  }
}

// The furthest and the longest excursion per table over several passages.
void MergeExcursions(std::vector<TableExcursion>* into, const std::vector<TableExcursion>& more) {
  for (const TableExcursion& e : more) {
    TableExcursion* same = nullptr;
    for (TableExcursion& i : *into)
      if (i.table == e.table && i.on_steel == e.on_steel) same = &i;
    if (same == nullptr) {
      into->push_back(e);
      continue;
    }
    const double duration = std::max(same->duration_s, e.duration_s);
    const double first = std::min(same->t_first_s, e.t_first_s);
    if (e.beyond_by > same->beyond_by) *same = e;
    same->duration_s = duration;
    same->t_first_s = first;
  }
}

// Adds passage k's peaks to the envelope (k = 0 initialises it).
}  // namespace

void AddToEnvelope(EntrySwingEnvelope* envelope, const PassageSummary& summary, int k) {
  MergeExcursions(&envelope->table_excursions, summary.table_excursions);
  if (k == 0) {
    envelope->peaks = summary.peaks;
    envelope->phi_min = summary.phi_min;
    envelope->phi_max = summary.phi_max;
    envelope->hold_down_moment_peak = summary.hold_down_moment_peak;
    envelope->guide_ring_force_peak = summary.guide_ring_force_peak;
    return;
  }
  for (std::size_t i = 0; i < summary.peaks.size(); ++i) KeepLarger(&envelope->peaks[i], summary.peaks[i], k);
  KeepLarger(&envelope->hold_down_moment_peak, summary.hold_down_moment_peak, k);
  KeepLarger(&envelope->guide_ring_force_peak, summary.guide_ring_force_peak, k);
  if (summary.phi_min.value < envelope->phi_min.value) {
    envelope->phi_min = summary.phi_min;
    envelope->phi_min.entry_swing_phase = k;
  }
  if (summary.phi_max.value > envelope->phi_max.value) {
    envelope->phi_max = summary.phi_max;
    envelope->phi_max.entry_swing_phase = k;
  }
}

void MarkTablesLeft(PassageSummary* summary) {
  const auto mark = [&](PeakValue* p) {
    p->tables_left.clear();
    p->on_steel.clear();
    for (const TableExcursion& e : summary->table_excursions)
      if (e.t_first_s <= p->t_s) (e.on_steel ? p->on_steel : p->tables_left).push_back(e.table);
  };
  for (PeakValue& p : summary->peaks) mark(&p);
  for (PeakValue* p : {&summary->phi_min, &summary->phi_max, &summary->hold_down_moment_peak,
                       &summary->guide_ring_force_peak})
    mark(p);
}

namespace {
bool AnyLeft(const std::vector<TableExcursion>& excursions) {
  return std::any_of(excursions.begin(), excursions.end(), [](const TableExcursion& e) { return !e.on_steel; });
}
}  // namespace

bool WithinCurves(const PassageSummary& summary) {
  return !AnyLeft(summary.table_excursions) && (!summary.envelope || !AnyLeft(summary.envelope->table_excursions));
}

namespace {

using nlohmann::json;

json PeakJson(const PeakValue& p) {
  json j{{"value", p.value}, {"t_s", p.t_s}, {"phase", static_cast<int>(p.phase)}, {"phase_name", PhaseName(p.phase)},
         {"within_curves", p.WithinCurves()}};
  if (!p.WithinCurves()) j["tables_left"] = p.tables_left;
  j["on_steel"] = p.OnSteel();
  if (p.OnSteel()) j["on_the_steel_of"] = p.on_steel;
  return j;
}

json VectorJson(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }

json ExcursionsJson(const std::vector<TableExcursion>& excursions, bool on_steel = false) {
  json list = json::array();
  for (const TableExcursion& e : excursions) {
    if (e.on_steel != on_steel) continue;
    if (on_steel) {
      list.push_back({{"ring", e.table}, {"rubber_computed_to_m", e.x_max}, {"reached_m", e.reached},
                      {"past_the_rubber_m", e.beyond_by}, {"first_t_s", e.t_first_s}, {"duration_s", e.duration_s}});
      continue;
    }
    json item = {{"table", e.table},
                 {"argument", e.argument},
                 {"computed_range", json::array({e.x_min, e.x_max})},
                 {"reached", e.reached},
                 {"beyond_by", e.beyond_by},
                 {"first_t_s", e.t_first_s},
                 {"duration_s", e.duration_s}};
    if (e.table == "hold_down_ring") {
      item["insert_depth_reached_m"] = e.depth_reached_m;
      item["insert_depth_computed_m"] = e.depth_computed_m;
    }
    list.push_back(item);
  }
  return list;
}

// The entry-swing envelope's block: its phases, entry states and peaks, each
// peak with the phase that gave it.
json EnvelopeJson(const EntrySwingEnvelope& e) {
  auto envelope_peak_json = [&](const PeakValue& p) {
    json value = PeakJson(p);
    value["entry_swing_phase"] = p.entry_swing_phase;
    value["entry_swing_phase_deg"] = 360.0 * p.entry_swing_phase / e.phases;
    return value;
  };
  json env;
  env["phases"] = e.phases;
  env["period_s"] = e.period_s;
  env["phi_rest_rad"] = e.phi_rest_rad;
  env["amplitude_rad"] = e.amplitude_rad;
  json states = json::array();
  for (std::size_t k = 0; k < e.q_entry.size(); ++k) {
    states.push_back({{"phase_deg", 360.0 * static_cast<double>(k) / e.phases}, {"q_rad", VectorJson(e.q_entry[k])},
                      {"q_dot_rad_s", VectorJson(e.q_dot_entry[k])}});
  }
  env["entry_states"] = states;
  json peaks_env = json::object();
  for (const PeakValue& p : e.peaks) peaks_env[p.name] = envelope_peak_json(p);
  env["peaks"] = peaks_env;
  env["phi_min_rad"] = envelope_peak_json(e.phi_min);
  env["phi_max_rad"] = envelope_peak_json(e.phi_max);
  env["peak_hold_down_moment_Nm"] = envelope_peak_json(e.hold_down_moment_peak);
  env["peak_guide_ring_force_N"] = envelope_peak_json(e.guide_ring_force_peak);
  env["within_curves"] = !AnyLeft(e.table_excursions);
  env["tables_beyond_range"] = ExcursionsJson(e.table_excursions);
  env["on_the_steel"] = ExcursionsJson(e.table_excursions, true);
  return env;
}

}  // namespace

std::string SummaryJson(const PassageSummary& summary) {
  json j;
  j["producer"] = "simchair simulate";
  j["version"] = kVersion;
  j["input_hash"] = summary.input_hash;
  j["load_case"] = summary.load_case_id;
  j["speed_m_per_s"] = summary.speed_m_per_s;
  j["initial_state"] = {{"kind", summary.initial_state},
                        {"t_s", summary.t_initial_s},
                        {"phi_rad", summary.q0(0)},
                        {"beta_rad", summary.q0(1)},
                        {"chi_rad", summary.q0(2)},
                        {"rates", "zero (relative to K0)"}};
  j["entry_exit"] = {{"switch", summary.entry_switch}, {"transition_length_m", summary.transition_length_m}};
  json jumps = json::array();
  for (const RateJump& r : summary.rate_jumps) {
    jumps.push_back({{"t_s", r.t_s}, {"q_dot_before_rad_s", VectorJson(r.q_dot_before)},
                     {"q_dot_after_rad_s", VectorJson(r.q_dot_after)}});
  }
  j["entry_exit"]["rate_jumps"] = jumps;
  j["t_entry_s"] = summary.t_entry_s;
  j["t_exit_s"] = summary.t_exit_s;
  j["duration_s"] = summary.duration_s;
  // Validity (issue 27): true when every peak below (and the envelope's) came
  // from computed curves only; else tables_beyond_range says what was left.
  j["within_curves"] = WithinCurves(summary);
  json peaks = json::object();
  for (const PeakValue& p : summary.peaks) peaks[p.name] = PeakJson(p);
  j["peaks"] = peaks;
  j["phi_min_rad"] = PeakJson(summary.phi_min);
  j["phi_max_rad"] = PeakJson(summary.phi_max);
  json contacts = json::array();
  for (const ContactInterval& c : summary.contacts) {
    contacts.push_back({{"ring", c.ring},
                        {"t_on_s", c.t_on_s},
                        {"t_off_s", c.t_off_s}});
  }
  j["ring_contacts"] = contacts;
  // Where the tables' linear extension, not a computed curve, gave the force.
  j["tables_beyond_range"] = ExcursionsJson(summary.table_excursions);
  // Where a ring's steel took over past the rubber's deepest computed depth (issue 26).
  j["on_the_steel"] = ExcursionsJson(summary.table_excursions, true);
  j["peak_hold_down_moment_Nm"] = PeakJson(summary.hold_down_moment_peak);
  j["peak_guide_ring_force_N"] = PeakJson(summary.guide_ring_force_peak);
  j["checks"] = {{"max_abs_MC_x_over_max_abs_MC", summary.mc_pin_axis_ratio},
                 {"max_abs_MA_free_axes_over_max_abs_MA", summary.ma_free_axes_ratio}};
  if (summary.envelope) j["entry_swing_envelope"] = EnvelopeJson(*summary.envelope);
  const IntegratorStatistics& st = summary.statistics;
  j["integrator"] = {{"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
                     {"relative_tolerance", summary.relative_tolerance},
                     {"absolute_tolerance", summary.absolute_tolerance},
                     {"accepted_steps", st.accepted_steps},
                     {"rhs_evaluations", st.rhs_evaluations},
                     {"sample_evaluations", st.sample_evaluations},
                     {"events", st.events},
                     {"restarts", st.restarts},
                     {"compute_time_s", summary.compute_time_s}};
  return j.dump(2) + "\n";
}

}  // namespace simchair
