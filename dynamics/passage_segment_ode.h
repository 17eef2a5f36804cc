// Internal to dynamics: one path segment of a passage (passage_integrator.h)
// as Boost.Odeint sees it - the state x = (q, q'), the right-hand side with the
// ring contacts frozen (paper Eq. 8 solved for q'', carrier_equations_of_motion.h),
// its time reversal for phase 1 before the initial instant, and the event
// functions of the contact elements (contact_elements.h: the hold-down
// insert's and the cushion's depth, positive in contact) with their roots
// located on the dense output by the Illinois method.
#pragma once

#include <Eigen/Core>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <optional>

#include "dynamics/bull_wheel_path.h"
#include "dynamics/carrier_equations_of_motion.h"
#include "dynamics/contact_elements.h"
#include "dynamics/passage_integrator.h"

namespace simchair::passage {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 6>;

inline Eigen::Vector3d Positions(const State& x) { return Eigen::Vector3d(x[0], x[1], x[2]); }
inline Eigen::Vector3d Rates(const State& x) { return Eigen::Vector3d(x[3], x[4], x[5]); }

inline bool AllFinite(const State& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// Throws InputError for non-positive tolerances or output interval.
void CheckSettings(const IntegratorSettings& settings);

// Dormand-Prince 5(4) under error control with its dense output.
using DenseStepper = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<State>>::type;
DenseStepper MakeDenseStepper(const IntegratorSettings& settings);

// The right-hand side on one segment with the contacts frozen; copied by the
// stepper, so it holds pointers.
struct SegmentOde {
  const CarrierModel* model;
  const BullWheelPath* path;
  const PathSegment* segment;
  ContactState contact;
  long* evaluations;

  void operator()(const State& x, State& dxdt, double t) const;
};

// The reversed ODE on a phase-1 segment, tau = t_start - t: dy/dtau = -f(y, t).
struct ReversedSegmentOde {
  SegmentOde forward;
  double t_start;
  void operator()(const State& y, State& dydtau, double tau) const {
    forward(y, dydtau, t_start - tau);
    for (double& v : dydtau) v = -v;
  }
};

// Event functions per contact element, positive in contact; -1 for the
// elements that do not act on this segment.
struct EventValues {
  EventValues() { depth_m.fill(-1.0); }
  double& operator[](int element) { return depth_m[static_cast<std::size_t>(element)]; }
  double operator[](int element) const { return depth_m[static_cast<std::size_t>(element)]; }
  std::array<double, kMaxContactElements> depth_m;
};

EventValues EvaluateEvents(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                           const State& x, double t);

inline ContactState ContactFromEvents(const EventValues& g) {
  ContactState contact;
  for (int i = 0; i < ContactElements::size(); ++i) contact.Set(i, g[i] > 0.0);
  return contact;
}

// At the entry (the first instant on the wheel, where the rings begin to
// act): InputError when the carrier is already inside a contact element (g >
// kEntryOverlapTolerance_m), naming it, the overlap in mm and whether a
// lead-in would clear it; a contact must begin at depth zero, not with a step
// force of the overlap.
void CheckNoContactStartsInsideARing(const CarrierModel& model, const EventValues& g, double t);

// The motion must stay inside the tables it uses (unless their policy extends them).
void CheckTablesCover(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                      const ContactState& contact, const State& x, double t);

template <typename Dense>
State StateAt(const Dense& dense, double t) {
  State x;
  dense.calc_state(t, x);
  return x;
}

// Illinois (modified regula falsi) on the dense output for the root of one
// event function in [t_lo, t_hi], g(t_lo) and g(t_hi) of opposite sign.
// Returns the bracket end on the new side.
template <typename Dense, typename G>
double LocateEvent(const Dense& dense, const G& g_of_state, double t_lo, double g_lo, double t_hi, double g_hi) {
  int side = 0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (t_hi - t_lo <= 1e-12 + 1e-15 * std::abs(t_hi)) break;
    double t = (t_lo * g_hi - t_hi * g_lo) / (g_hi - g_lo);
    if (!(t > t_lo && t < t_hi)) t = 0.5 * (t_lo + t_hi);
    const double g = g_of_state(StateAt(dense, t), t);
    if ((g > 0.0) == (g_hi > 0.0)) {
      t_hi = t;
      g_hi = g;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    } else {
      t_lo = t;
      g_lo = g;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    }
  }
  return t_hi;
}

// A contact element's contact switching within a step.
struct ContactSwitch {
  std::optional<int> element;  // its index; none: no switch in the step
  double t_s = 0.0;
};

// The earliest sign change in (t, t_stop] of an event function against the
// frozen contact (g_old at t, g_new at t_stop), located on the dense output.
template <typename Dense>
ContactSwitch EarliestContactSwitch(const Dense& dense, const CarrierModel& model, const BullWheelPath& path,
                                    const PathSegment& segment, const ContactState& contact,
                                    const EventValues& g_old, const EventValues& g_new, double t, double t_stop) {
  ContactSwitch first{std::nullopt, t_stop};
  if (segment.phase != PassagePhase::kBullWheel) return first;
  const auto consider = [&](int element, double g0, double g1, bool in_contact) {
    const bool switches = in_contact ? g1 < 0.0 : g1 > 0.0;
    if (!switches) return;
    const auto g_of_state = [&](const State& s, double ts) {
      return EvaluateEvents(model, path, segment, s, ts)[element];
    };
    const double te = LocateEvent(dense, g_of_state, t, g0, t_stop, g1);
    if (te < first.t_s || !first.element) first = {element, te};
  };
  const ContactElements elements(model.forces);
  for (int i = 0; i < elements.size(); ++i)
    if (elements[i].active()) consider(i, g_old[i], g_new[i], contact[i]);
  return first;
}

}  // namespace simchair::passage
