#include "dynamics/passage_segment_ode.h"

#include <cstdio>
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
  if (!model.forces.hold_down && !model.forces.guide_ring) return g;
  const AccompanyingFrameState frame = path.StateAt(segment, t);
  const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, Positions(x));
  if (model.forces.hold_down) g.hold_down = HoldDownDepth_m(model.forces, frame, c.p_AH_0);
  if (model.forces.guide_ring) g.guide_ring = GuideRingDepth_m(model.forces, frame, c.p_AP_0);
  return g;
}

void CheckTablesCover(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                      const ContactState& contact, const State& x, double t) {
  if (segment.phase != PassagePhase::kBullWheel) return;
  const CarrierForceModel& f = model.forces;
  if (f.liner) f.liner->CheckCovers(x[0], "phi_rad", t);
  if (!(contact.hold_down && f.hold_down) && !(contact.guide_ring && f.guide_ring)) return;
  const AccompanyingFrameState frame = path.StateAt(segment, t);
  const CarrierConfiguration<double> c = CarrierConfigurationAt(model.geometry, Positions(x));
  if (contact.hold_down && f.hold_down) {
    f.hold_down->CheckCovers(HoldDownDepth_m(f, frame, c.p_AH_0), "depth_m", t);
  }
  if (contact.guide_ring && f.guide_ring) {
    const GuideRingContact g = GuideRingCushionContact(f.guide_ring_cushion, c.p_AP_0, frame);
    f.guide_ring->CheckCovers(g.offset_m, g.depth_m, t);
  }
}

namespace {

std::string Millimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", m * 1e3);
  return text;
}

// The one ring's message: where it is pressed and what would clear it.
void RefuseOverlap(const std::string& ring, const std::string& key, double overlap_m, double lead_in_rad,
                   double clearance_m, double t) {
  std::string message = "the carrier enters the wheel (t = " + std::to_string(t) + " s) " + Millimetres(overlap_m) +
                        " inside the " + ring + ": a contact that starts inside a ring would push with a step "
                        "force of the overlap; ";
  if (!(lead_in_rad > 0.0)) {
    message += "the ring has no lead-in (" + key + " = 0, in place from the entry instant). ";
  } else {
    message += "its lead-in starts it only " + Millimetres(clearance_m) + " clear. ";
  }
  if (overlap_m < clearance_m) {
    message += "A lead-in would clear it: " + key + " > 0 (e.g. 10 deg) starts the ring " + Millimetres(clearance_m) +
               " clear, more than the " + Millimetres(overlap_m) + " overlap, and eases it into place after the entry";
  } else {
    message += "No lead-in clears it (the ring starts at most " + Millimetres(clearance_m) +
               " clear): move the ring or start the carrier elsewhere";
  }
  throw InputError(message);
}

}  // namespace

void CheckNoContactStartsInsideARing(const CarrierModel& model, const EventValues& g, double t) {
  const CarrierForceModel& f = model.forces;
  if (f.hold_down && g.hold_down > kEntryOverlapTolerance_m)
    RefuseOverlap("hold-down ring's insert", "[hold_down_ring] lead_in_angle_deg", g.hold_down,
                  f.hold_down_insert.lead_in_rad, f.hold_down_insert.clearance_m, t);
  if (f.guide_ring && g.guide_ring > kEntryOverlapTolerance_m)
    RefuseOverlap("guide ring's cushion", "[guide_ring] lead_in_angle_deg", g.guide_ring,
                  f.guide_ring_cushion.lead_in.lead_in_rad, f.guide_ring_cushion.lead_in.clearance_m, t);
}

}  // namespace simchair::passage
