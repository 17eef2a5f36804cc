#include "dynamics/table_coverage.h"

#include <optional>

#include "dynamics/contact_elements.h"
#include "dynamics/table_excursion_tracker.h"

namespace simchair {

std::vector<TableExcursion> TableExcursions(const CarrierModel& model, const PassageResult& result,
                                            double output_interval_s) {
  const CarrierForceModel& f = model.forces;
  std::vector<TableExcursion> excursions, on_steel;
  if (f.liner) {
    coverage::ExcursionTracker liner("liner", "phi_rad", f.liner->x_min(), f.liner->x_max());
    coverage::ForEachSampleOnTheWheel(result, [&](const PassageSample& s, bool on_grid) {
      liner.Add(s.q(0), s.t_s, on_grid);
    });
    if (std::optional<TableExcursion> e = liner.Result(output_interval_s)) excursions.push_back(*e);
  }
  // Each contact element's tables, in the elements' order; the steel after all.
  const ContactElements elements(f);
  for (int i = 0; i < elements.size(); ++i)
    if (elements[i].active()) elements[i].AddExcursions(i, result, output_interval_s, &excursions, &on_steel);
  excursions.insert(excursions.end(), on_steel.begin(), on_steel.end());
  return excursions;
}

}  // namespace simchair
