// Internal to dynamics: the running record of one table argument over a
// passage's samples (table_coverage.h) -- how far and for how long it went
// outside the table's computed range (ExcursionTracker), or past a ring's
// rubber onto its steel (SteelTracker, issue 26).
#pragma once

#include <algorithm>
#include <optional>

#include "dynamics/table_coverage.h"

namespace simchair::coverage {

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

// Calls add(sample, on_grid) for each sample on the wheel: the output
// samples (on the grid), then the boundary samples (extremes at events).
template <typename Add>
void ForEachSampleOnTheWheel(const PassageResult& result, Add&& add) {
  for (const PassageSample& s : result.samples)
    if (s.phase == PassagePhase::kBullWheel) add(s, true);
  for (const PassageSample& s : result.boundary_samples)
    if (s.phase == PassagePhase::kBullWheel) add(s, false);
}

}  // namespace simchair::coverage
