#include "dynamics/table_coverage.h"

#include <cmath>
#include <optional>

namespace simchair {

namespace {

class ExcursionTracker {
 public:
  ExcursionTracker(const char* table, const char* argument, double x_min, double x_max)
      : table_(table), argument_(argument), x_min_(x_min), x_max_(x_max) {}

  void Add(double x, double t_s, bool on_grid) {
    const double beyond = x < x_min_ ? x_min_ - x : x > x_max_ ? x - x_max_ : 0.0;
    // Round-off slack: an event located on a table end is inside it.
    if (!(beyond > 1e-9 * (x_max_ - x_min_))) return;
    if (!excursion_) {
      excursion_ = TableExcursion{table_, argument_, x_min_, x_max_, x, beyond, t_s, 0.0};
    } else if (beyond > excursion_->beyond_by) {
      excursion_->reached = x;
      excursion_->beyond_by = beyond;
    }
    excursion_->t_first_s = std::min(excursion_->t_first_s, t_s);
    if (on_grid) ++grid_samples_;
  }
  std::optional<TableExcursion> Result(double output_interval_s) const {
    if (!excursion_) return std::nullopt;
    TableExcursion e = *excursion_;
    e.duration_s = static_cast<double>(grid_samples_) * output_interval_s;
    return e;
  }

 private:
  const char* table_;
  const char* argument_;
  double x_min_, x_max_;
  std::optional<TableExcursion> excursion_;
  long grid_samples_ = 0;
};

// Past the rubber's deepest computed depth onto the steel (issue 26): per
// ring, the furthest depth past it (the guide ring's at the sample's offset).
class SteelTracker {
 public:
  explicit SteelTracker(const char* ring) : ring_(ring) {}
  void Add(double depth_m, double steel_from_m, double t_s, bool on_grid) {
    const double past = depth_m - steel_from_m;
    if (!(past > 1e-9 * steel_from_m)) return;
    if (!contact_ || past > contact_->beyond_by) {
      const double first = contact_ ? contact_->t_first_s : t_s;
      contact_ = TableExcursion{ring_, "depth_m", 0.0, steel_from_m, depth_m, past, first, 0.0};
      contact_->on_steel = true;
    }
    contact_->t_first_s = std::min(contact_->t_first_s, t_s);
    if (on_grid) ++grid_samples_;
  }
  std::optional<TableExcursion> Result(double output_interval_s) const {
    if (!contact_) return std::nullopt;
    TableExcursion e = *contact_;
    e.duration_s = static_cast<double>(grid_samples_) * output_interval_s;
    return e;
  }

 private:
  const char* ring_;
  std::optional<TableExcursion> contact_;
  long grid_samples_ = 0;
};

std::vector<TableExcursion> SteelContacts(const CarrierModel& model, const PassageResult& result,
                                          double output_interval_s) {
  const CarrierForceModel& f = model.forces;
  SteelTracker hold_down("hold_down_ring"), guide_ring("guide_ring");
  auto add = [&](const PassageSample& s, bool on_grid) {
    if (s.phase != PassagePhase::kBullWheel) return;
    if (f.hold_down && s.contact.hold_down)
      hold_down.Add(s.loads.hold_down_depth_m, f.hold_down_steel_from_depth_m, s.t_s, on_grid);
    if (f.guide_ring && s.contact.guide_ring)
      guide_ring.Add(s.loads.guide_ring_depth_m, f.guide_ring->SteelFromDepth_m(s.loads.guide_ring_offset_m), s.t_s,
                     on_grid);
  };
  for (const PassageSample& s : result.samples) add(s, true);
  for (const PassageSample& s : result.boundary_samples) add(s, false);
  std::vector<TableExcursion> contacts;
  for (const SteelTracker* t : {&hold_down, &guide_ring})
    if (std::optional<TableExcursion> e = t->Result(output_interval_s)) contacts.push_back(*e);
  return contacts;
}

}  // namespace

std::vector<TableExcursion> TableExcursions(const CarrierModel& model, const PassageResult& result,
                                            double output_interval_s) {
  const CarrierForceModel& f = model.forces;
  std::optional<ExcursionTracker> liner, hold_down, guide_ring, guide_ring_offset;
  if (f.liner) liner.emplace("liner", "phi_rad", f.liner->x_min(), f.liner->x_max());
  // A ring whose table continues on the steel past its rubber (issue 26) has
  // the steel's line past its last row as well: there it is on the steel
  // (SteelContacts), not off its table.
  const bool hold_down_steel = f.hold_down && std::isfinite(f.hold_down_steel_from_depth_m);
  const bool guide_ring_steel = f.guide_ring && std::isfinite(f.guide_ring->SteelFromDepth_m(0.0));
  if (f.hold_down && !hold_down_steel)
    hold_down.emplace("hold_down_ring", "depth_m", f.hold_down->x_min(), f.hold_down->x_max());
  if (f.guide_ring) {
    if (!guide_ring_steel)
      guide_ring.emplace("guide_ring", "depth_m", f.guide_ring->depth_min(), f.guide_ring->depth_max());
    if (f.guide_ring->has_offsets())
      guide_ring_offset.emplace("guide_ring_offset", "offset_m", f.guide_ring->offset_min(), f.guide_ring->offset_max());
  }
  auto add = [&](const PassageSample& s, bool on_grid) {
    if (s.phase != PassagePhase::kBullWheel) return;
    if (liner) liner->Add(s.q(0), s.t_s, on_grid);
    if (hold_down && s.contact.hold_down) hold_down->Add(s.loads.hold_down_depth_m, s.t_s, on_grid);
    if (guide_ring && s.contact.guide_ring) guide_ring->Add(s.loads.guide_ring_depth_m, s.t_s, on_grid);
    if (guide_ring_offset && s.contact.guide_ring) guide_ring_offset->Add(s.loads.guide_ring_offset_m, s.t_s, on_grid);
  };
  for (const PassageSample& s : result.samples) add(s, true);
  for (const PassageSample& s : result.boundary_samples) add(s, false);
  std::vector<TableExcursion> excursions;
  for (const std::optional<ExcursionTracker>* t : {&liner, &hold_down, &guide_ring, &guide_ring_offset}) {
    if (!t->has_value()) continue;
    if (std::optional<TableExcursion> e = (*t)->Result(output_interval_s)) excursions.push_back(*e);
  }
  // The hold-down ring's argument is the insert depth itself.
  for (TableExcursion& e : excursions) {
    if (e.table != "hold_down_ring") continue;
    e.depth_reached_m = e.reached;
    e.depth_computed_m = e.x_max;
  }
  for (TableExcursion& e : SteelContacts(model, result, output_interval_s)) excursions.push_back(e);
  return excursions;
}

}  // namespace simchair
