#include "dynamics/passage_segment_ode.h"

#include <string>

#include "core/error.h"
#include "dynamics/carrier_forces.h"

namespace simchair::passage {

void CheckSettings(const IntegratorSettings& settings) {
  if (!(settings.relative_tolerance > 0.0) || !(settings.absolute_tolerance > 0.0)) {
    throw InputError("simulation tolerances must be positive (relative " + std::to_string(settings.relative_tolerance) +
                     ", absolute " + std::to_string(settings.absolute_tolerance) + ")");
  }
  if (!(settings.output_interval_s > 0.0)) {
    throw InputError("output interval = " + std::to_string(settings.output_interval_s) + " s: expected > 0");
  }
}

DenseStepper MakeDenseStepper(const IntegratorSettings& settings) {
  return odeint::make_dense_output(settings.absolute_tolerance, settings.relative_tolerance, settings.max_step_s,
                                   odeint::runge_kutta_dopri5<State>());
}

void SegmentOde::operator()(const State& x, State& dxdt, double t) const {
  ++*evaluations;
  const AccompanyingFrameState frame = path->StateAt(*segment, t);
  const CarrierEvaluation e = EvaluateCarrier(*model, frame, contact, Positions(x), Rates(x));
  for (int i = 0; i < 3; ++i) {
    dxdt[i] = x[3 + i];
    dxdt[3 + i] = e.q_ddot(i);
  }
}

EventValues EvaluateEvents(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                           const State& x, double t) {
  EventValues g;
  if (segment.phase != PassagePhase::kBullWheel) return g;
  const ContactElements elements(model.forces);
  if (!elements.AnyActive()) return g;
  const AccompanyingFrameState frame = path.StateAt(segment, t);
  const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, Positions(x));
  for (int i = 0; i < elements.size(); ++i)
    if (elements[i].active()) g[i] = elements[i].Depth_m(frame, c);
  return g;
}

void CheckTablesCover(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                      const ContactState& contact, const State& x, double t) {
  if (segment.phase != PassagePhase::kBullWheel) return;
  const CarrierForceModel& f = model.forces;
  if (f.liner) f.liner->CheckCovers(x[0], "phi_rad", t);
  const ContactElements elements(f);
  bool any = false;
  for (int i = 0; i < elements.size(); ++i) any = any || (contact[i] && elements[i].active());
  if (!any) return;
  const AccompanyingFrameState frame = path.StateAt(segment, t);
  const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, Positions(x));
  for (int i = 0; i < elements.size(); ++i)
    if (contact[i] && elements[i].active()) elements[i].CheckCovers(frame, c, t);
}

void CheckNoContactStartsInsideARing(const CarrierModel& model, const EventValues& g, double t) {
  const ContactElements elements(model.forces);
  for (int i = 0; i < elements.size(); ++i)
    if (elements[i].active() && g[i] > kEntryOverlapTolerance_m) elements[i].RefuseStartInside(g[i], t);
}

}  // namespace simchair::passage
