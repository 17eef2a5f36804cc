// The free swing on the straight rope before the wheel (passage_integrator.h's
// FreeSwingOnTheStraight): the swing's period from the turning point phi0,
// located on the dense output, and the states at N equally spaced phases of
// it, the initial states of the entry-swing envelope (paper Fig. 16, phase 1).
#include "dynamics/passage_integrator.h"

#include <string>
#include <utility>

#include "core/error.h"
#include "dynamics/passage_segment_ode.h"

namespace simchair {

using passage::CheckSettings;
using passage::DenseStepper;
using passage::LocateEvent;
using passage::MakeDenseStepper;
using passage::SegmentOde;

FreeSwing FreeSwingOnTheStraight(const CarrierModel& model, const BullWheelPath& path, const Eigen::Vector3d& q0,
                                 int phases, const IntegratorSettings& settings) {
  CheckSettings(settings);
  if (phases < 1) throw InputError("entry swing phases = " + std::to_string(phases) + ": expected at least 1");
  // The straight rope of phase 1 (K0 translating, no ring, no liner), for as
  // long as it takes; its formulas hold for any t.
  const PathSegment straight{PassagePhase::kStraightBefore, LiftShape::kNone, 0.0, 1e9};
  long evaluations = 0;
  const SegmentOde ode{&model, &path, &straight, ContactState{}, &evaluations};
  DenseStepper dense = MakeDenseStepper(settings);
  const passage::State x0{q0(0), q0(1), q0(2), 0.0, 0.0, 0.0};
  dense.initialize(x0, 0.0, settings.initial_step_s);
  // From the turning point q0, phi' keeps one sign for half a period and the
  // other for the next half: the period ends at phi''s second sign change.
  constexpr double kMaxPeriod_s = 60.0;
  double phi_dot_old = 0.0;
  int sign_changes = 0, first_sign = 0;
  double period = 0.0;
  long steps = 0;
  while (period == 0.0) {
    const std::pair<double, double> step = dense.do_step(ode);
    if (++steps > settings.max_steps || step.second > kMaxPeriod_s) {
      throw SolverError("the free swing on the straight from phi0 did not return within " +
                        std::to_string(kMaxPeriod_s) + " s (is the chair at rest at phi0?)");
    }
    const double phi_dot = dense.current_state()[3];
    if (first_sign == 0) {
      if (phi_dot != 0.0) first_sign = phi_dot > 0.0 ? 1 : -1;
    } else {
      const bool changed = (phi_dot > 0.0) != (phi_dot_old > 0.0);
      if (changed && ++sign_changes == 2) {
        period = LocateEvent(dense, [](const passage::State& s, double) { return s[3]; }, step.first, phi_dot_old,
                             step.second, phi_dot);
      }
    }
    phi_dot_old = phi_dot;
  }
  if (first_sign == 0) throw SolverError("the chair does not swing from phi0");
  // The states at k T / N, on a fresh pass so that each is an interpolation
  // of the same accurate solution.
  FreeSwing swing;
  swing.period_s = period;
  DenseStepper sampler = MakeDenseStepper(settings);
  sampler.initialize(x0, 0.0, settings.initial_step_s);
  for (int k = 0; k < phases; ++k) {
    const double t_k = period * k / phases;
    while (sampler.current_time() < t_k) sampler.do_step(ode);
    const passage::State x = k == 0 ? x0 : passage::StateAt(sampler, t_k);
    swing.q.push_back(passage::Positions(x));
    swing.q_dot.push_back(passage::Rates(x));
  }
  return swing;
}

}  // namespace simchair
