#include "dynamics/passage_integrator.h"

#include <Eigen/Cholesky>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 6>;

Eigen::Vector3d Positions(const State& x) { return Eigen::Vector3d(x[0], x[1], x[2]); }
Eigen::Vector3d Rates(const State& x) { return Eigen::Vector3d(x[3], x[4], x[5]); }

bool AllFinite(const State& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// The right-hand side on one segment with the contacts frozen; copied by the
// stepper, so it holds pointers.
struct SegmentOde {
  const CarrierModel* model;
  const BullWheelPath* path;
  const PathSegment* segment;
  ContactState contact;
  long* evaluations;

  void operator()(const State& x, State& dxdt, double t) const {
    ++*evaluations;
    const AccompanyingFrameState frame = path->StateAt(*segment, t);
    const CarrierEvaluation e = EvaluateCarrier(*model, frame, contact, Positions(x), Rates(x));
    for (int i = 0; i < 3; ++i) {
      dxdt[i] = x[3 + i];
      dxdt[3 + i] = e.q_ddot(i);
    }
  }
};

// Event functions, positive in contact; only rings that exist on this segment.
struct EventValues {
  double hold_down = -1.0;
  double guide_ring = -1.0;
};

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

ContactState ContactFromEvents(const EventValues& g) { return {g.hold_down > 0.0, g.guide_ring > 0.0}; }

// The motion must stay inside the tables it uses (unless their policy extends them).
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

}  // namespace

PassageSample EvaluateSample(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                             const ContactState& contact, double t, const Eigen::Vector3d& q,
                             const Eigen::Vector3d& q_dot) {
  const AccompanyingFrameState frame = path.StateAt(segment, t);
  const CarrierEvaluation e = EvaluateCarrier(model, frame, contact, q, q_dot);
  PassageSample s;
  s.t_s = t;
  s.s_m = frame.s_m;
  s.phase = segment.phase;
  s.contact = contact;
  s.q = q;
  s.q_dot = q_dot;
  s.q_ddot = e.q_ddot;
  s.joint = ComputeJointForces(model, e);
  s.section = SectionForcesAtCut(model.geometry.p_AS_1, model.geometry.p_AC_1, s.joint.C_1, s.joint.MC_1);
  s.loads = e.loads;
  s.energy_J = MechanicalEnergy_J(model, e.kinematics, frame.v_A_0);
  return s;
}

namespace {

// The reversed ODE on a phase-1 segment, tau = t_start - t: dy/dtau = -f(y, t).
struct ReversedSegmentOde {
  SegmentOde forward;
  double t_start;
  void operator()(const State& y, State& dydtau, double tau) const {
    forward(y, dydtau, t_start - tau);
    for (double& v : dydtau) v = -v;
  }
};

// One passage being integrated: the shared state of the forward and backward
// sweeps (samples, contact intervals, statistics) and their steps.
class PassageRun {
 public:
  PassageRun(const CarrierModel& model, const BullWheelPath& path, const IntegratorSettings& settings)
      : model_(model), path_(path), settings_(settings), open_contact_{-1, -1} {
    result_.samples.reserve(static_cast<size_t>(path.duration_s() / settings.output_interval_s) + 2);
    result_.boundary_samples.reserve(4 * path.segments().size() + 16);
  }

  // Phase 1 before t_start, backwards (no ring acts there).
  void Backward(double t_start, const State& x_start);
  // Every segment after t_start, forwards.
  void Forward(double t_start, State x);
  PassageResult Finish();

 private:
  double SampleTime(long k) const { return static_cast<double>(k) * settings_.output_interval_s; }
  void Emit(const PathSegment& segment, const ContactState& contact, double t, const State& state,
            std::vector<PassageSample>* into);
  void Open(Ring ring, double t);
  void Close(Ring ring, double t);
  void ApplySuddenSwitch(const PathSegment& previous, const PathSegment& segment, State* x);
  // One controlled step, every failure a SolverError naming the time t = t0 +
  // sign * (the stepper's time): sign -1, t0 = t_start on the reversed ODE.
  template <typename Dense, typename Ode>
  std::pair<double, double> Advance(Dense& dense, Ode& ode, double t_now, double sign, double t0);

  const CarrierModel& model_;
  const BullWheelPath& path_;
  const IntegratorSettings& settings_;
  PassageResult result_;
  long next_sample_ = 0;  // index k of the next forward sample time k * dt_out
  double dt_ = 0.0;
  int open_contact_[2];   // index into result_.contacts of the open interval per ring
  State x_final_{};
};

void PassageRun::Emit(const PathSegment& segment, const ContactState& contact, double t, const State& state,
                      std::vector<PassageSample>* into) {
  ++result_.statistics.sample_evaluations;
  into->push_back(EvaluateSample(model_, path_, segment, contact, t, Positions(state), Rates(state)));
  const PassageSample& s = into->back();
  if (!s.joint.C_1.allFinite() || !s.joint.MC_1.allFinite() || !s.q_ddot.allFinite()) {
    throw SolverError("non-finite joint force at t = " + std::to_string(t) + " s");
  }
}

void PassageRun::Open(Ring ring, double t) {
  // A contact that goes on across a segment boundary (a lift ramp's end) is one interval.
  std::vector<ContactInterval>& contacts = result_.contacts;
  for (int i = static_cast<int>(contacts.size()) - 1; i >= 0; --i) {
    if (contacts[i].ring != ring) continue;
    if (contacts[i].t_off_s == t) {
      open_contact_[static_cast<int>(ring)] = i;
      return;
    }
    break;
  }
  open_contact_[static_cast<int>(ring)] = static_cast<int>(contacts.size());
  contacts.push_back({ring, t, t});
}

void PassageRun::Close(Ring ring, double t) {
  int& index = open_contact_[static_cast<int>(ring)];
  if (index >= 0) result_.contacts[index].t_off_s = t;
  index = -1;
}

template <typename Dense, typename Ode>
std::pair<double, double> PassageRun::Advance(Dense& dense, Ode& ode, double t_now, double sign, double t0) {
  std::pair<double, double> step;
  try {
    step = dense.do_step(ode);
  } catch (const odeint::odeint_error& e) {
    std::ostringstream message;
    message << "Dormand-Prince step size control failed at t = " << t_now << " s" << (sign < 0 ? ", backwards" : "")
            << " (" << e.what() << ")";
    throw SolverError(message.str());
  }
  if (++result_.statistics.accepted_steps > settings_.max_steps) {
    throw SolverError("more than " + std::to_string(settings_.max_steps) + " steps; the motion is too stiff");
  }
  if (!AllFinite(dense.current_state())) {
    throw SolverError("the state became non-finite at t = " + std::to_string(t0 + sign * step.second) + " s");
  }
  return step;
}

void PassageRun::ApplySuddenSwitch(const PathSegment& previous, const PathSegment& segment, State* x) {
  if (!segment.frame_rate_jumps_at_begin || settings_.sudden_switch != SuddenSwitch::kMomentum) return;
  const double t = segment.t_begin_s;
  const Eigen::Vector3d q_dot_before = Rates(*x);
  const Eigen::Vector3d q_dot_after = RatesAfterMomentumSwitch(model_, path_.StateAt(previous, t),
                                                               path_.StateAt(segment, t), Positions(*x), q_dot_before);
  for (int i = 0; i < 3; ++i) (*x)[3 + i] = q_dot_after(i);
  result_.rate_jumps.push_back({t, q_dot_before, q_dot_after});
}

void PassageRun::Backward(double t_start, const State& x_start) {
  const double dt_out = settings_.output_interval_s;
  std::vector<PassageSample> samples, boundaries;  // in reverse time order
  long k = static_cast<long>(std::ceil(t_start / dt_out - 1e-9)) - 1;  // the last grid time before t_start
  State y = x_start;
  const std::vector<PathSegment>& segments = path_.segments();
  for (auto it = segments.rbegin(); it != segments.rend(); ++it) {
    const PathSegment& segment = *it;
    if (segment.t_begin_s >= t_start) continue;
    const double t_hi = std::min(segment.t_end_s, t_start), t_lo = segment.t_begin_s;
    Emit(segment, ContactState{}, t_hi, y, &boundaries);
    auto dense = odeint::make_dense_output(settings_.absolute_tolerance, settings_.relative_tolerance,
                                           settings_.max_step_s, odeint::runge_kutta_dopri5<State>());
    ReversedSegmentOde ode{SegmentOde{&model_, &path_, &segment, ContactState{}, &result_.statistics.rhs_evaluations},
                           t_start};
    const double tau_end = t_start - t_lo;
    double tau = t_start - t_hi;
    dense.initialize(y, tau, std::min(settings_.initial_step_s, tau_end - tau));
    while (tau < tau_end) {
      const std::pair<double, double> step = Advance(dense, ode, t_start - tau, -1.0, t_start);
      const double tau_stop = std::min(step.second, tau_end);
      while (k >= 0 && t_start - SampleTime(k) <= tau_stop + 1e-12 * dt_out) {
        Emit(segment, ContactState{}, SampleTime(k), StateAt(dense, std::min(t_start - SampleTime(k), tau_stop)),
             &samples);
        --k;
      }
      y = step.second <= tau_end ? dense.current_state() : StateAt(dense, tau_stop);
      tau = tau_stop;
    }
    Emit(segment, ContactState{}, t_lo, y, &boundaries);
    ++result_.statistics.restarts;
  }
  // Forward order, before everything the forward sweep adds.
  result_.samples.insert(result_.samples.begin(), samples.rbegin(), samples.rend());
  result_.boundary_samples.insert(result_.boundary_samples.begin(), boundaries.rbegin(), boundaries.rend());
}

void PassageRun::Forward(double t_start, State x) {
  const double dt_out = settings_.output_interval_s;
  const double t_final = path_.duration_s();
  next_sample_ = static_cast<long>(std::ceil(t_start / dt_out - 1e-9));
  if (next_sample_ < 0) next_sample_ = 0;
  dt_ = settings_.initial_step_s;
  const PathSegment* previous = nullptr;
  for (const PathSegment& segment : path_.segments()) {
    if (segment.t_end_s <= t_start) {
      previous = &segment;
      continue;
    }
    if (previous != nullptr && segment.t_begin_s >= t_start) ApplySuddenSwitch(*previous, segment, &x);
    previous = &segment;
    const double t_begin = std::max(segment.t_begin_s, t_start);
    const double t_end = segment.t_end_s;
    EventValues g_old = EvaluateEvents(model_, path_, segment, x, t_begin);
    ContactState contact = ContactFromEvents(g_old);
    if (contact.hold_down) Open(Ring::kHoldDown, t_begin);
    if (contact.guide_ring) Open(Ring::kGuideRing, t_begin);
    CheckTablesCover(model_, path_, segment, contact, x, t_begin);
    Emit(segment, contact, t_begin, x, &result_.boundary_samples);

    auto dense = odeint::make_dense_output(settings_.absolute_tolerance, settings_.relative_tolerance,
                                           settings_.max_step_s, odeint::runge_kutta_dopri5<State>());
    SegmentOde ode{&model_, &path_, &segment, contact, &result_.statistics.rhs_evaluations};
    dense.initialize(x, t_begin, std::min(dt_, t_end - t_begin));
    double t = t_begin;
    while (t < t_end) {
      const std::pair<double, double> step = Advance(dense, ode, t, 1.0, 0.0);
      const double t_stop = std::min(step.second, t_end);
      State x_stop = step.second <= t_end ? dense.current_state() : StateAt(dense, t_stop);

      // Events in (t, t_stop]: the earliest sign change against the frozen contact.
      const EventValues g_new = EvaluateEvents(model_, path_, segment, x_stop, t_stop);
      double t_event = t_stop;
      int which = -1;  // 0 hold-down, 1 guide ring
      auto consider = [&](int index, double g0, double g1, bool in_contact, auto g_of_state) {
        const bool switches = in_contact ? g1 < 0.0 : g1 > 0.0;
        if (!switches) return;
        const double te = LocateEvent(dense, g_of_state, t, g0, t_stop, g1);
        if (te < t_event || which < 0) {
          t_event = te;
          which = index;
        }
      };
      if (segment.phase == PassagePhase::kBullWheel) {
        if (model_.forces.hold_down) {
          consider(0, g_old.hold_down, g_new.hold_down, contact.hold_down,
                   [&](const State& s, double ts) { return EvaluateEvents(model_, path_, segment, s, ts).hold_down; });
        }
        if (model_.forces.guide_ring) {
          consider(1, g_old.guide_ring, g_new.guide_ring, contact.guide_ring,
                   [&](const State& s, double ts) { return EvaluateEvents(model_, path_, segment, s, ts).guide_ring; });
        }
      }
      if (which >= 0) x_stop = StateAt(dense, t_event);
      const double t_reached = which >= 0 ? t_event : t_stop;

      // Samples on (t, t_reached] with the model of this step.
      while (SampleTime(next_sample_) <= t_reached + 1e-12 * dt_out && SampleTime(next_sample_) <= t_final) {
        const double ts = std::min(SampleTime(next_sample_), t_reached);
        const State xs = StateAt(dense, ts);
        CheckTablesCover(model_, path_, segment, contact, xs, ts);
        Emit(segment, contact, ts, xs, &result_.samples);
        ++next_sample_;
      }
      CheckTablesCover(model_, path_, segment, contact, x_stop, t_reached);
      t = t_reached;
      dt_ = dense.current_time_step();
      if (which >= 0) {
        ++result_.statistics.events;
        ++result_.statistics.restarts;
        Emit(segment, contact, t, x_stop, &result_.boundary_samples);
        const Ring ring = which == 0 ? Ring::kHoldDown : Ring::kGuideRing;
        bool& state_of_ring = which == 0 ? contact.hold_down : contact.guide_ring;
        state_of_ring = !state_of_ring;
        if (state_of_ring) Open(ring, t); else Close(ring, t);
        Emit(segment, contact, t, x_stop, &result_.boundary_samples);
        ode.contact = contact;
        g_old = EvaluateEvents(model_, path_, segment, x_stop, t);
        // Keep the new side's sign exactly (the root is located on the new side).
        if (which == 0) g_old.hold_down = contact.hold_down ? std::max(g_old.hold_down, 0.0) : std::min(g_old.hold_down, 0.0);
        if (which == 1) g_old.guide_ring = contact.guide_ring ? std::max(g_old.guide_ring, 0.0) : std::min(g_old.guide_ring, 0.0);
        dense.initialize(x_stop, t, std::min(dt_, std::max(t_end - t, 1e-12)));
      } else {
        g_old = g_new;
      }
      x = x_stop;
    }
    Emit(segment, contact, t_end, x, &result_.boundary_samples);
    Close(Ring::kHoldDown, t_end);
    Close(Ring::kGuideRing, t_end);
    ++result_.statistics.restarts;
  }
  // The final instant, when the output grid does not end on it.
  if (result_.samples.empty() || result_.samples.back().t_s < t_final - 1e-9 * dt_out) {
    if (!path_.segments().empty()) Emit(path_.segments().back(), ContactState{}, t_final, x, &result_.samples);
  }
  x_final_ = x;
}

PassageResult PassageRun::Finish() {
  for (int i = 0; i < 6; ++i) result_.final_state(i) = x_final_[i];
  return std::move(result_);
}

void CheckSettings(const IntegratorSettings& settings) {
  if (!(settings.relative_tolerance > 0.0) || !(settings.absolute_tolerance > 0.0)) {
    throw InputError("simulation tolerances must be positive (relative " + std::to_string(settings.relative_tolerance) +
                     ", absolute " + std::to_string(settings.absolute_tolerance) + ")");
  }
  if (!(settings.output_interval_s > 0.0)) {
    throw InputError("output interval = " + std::to_string(settings.output_interval_s) + " s: expected > 0");
  }
}

}  // namespace

PassageResult IntegratePassage(const CarrierModel& model, const BullWheelPath& path, const PassageStart& start,
                               const IntegratorSettings& settings) {
  CheckSettings(settings);
  const State x{start.q(0), start.q(1), start.q(2), start.q_dot(0), start.q_dot(1), start.q_dot(2)};
  if (!AllFinite(x)) throw InputError("initial state is not finite");
  if (!(start.t_s >= 0.0 && start.t_s <= path.duration_s())) {
    throw InputError("the initial state's instant t = " + std::to_string(start.t_s) + " s is outside the path [0, " +
                     std::to_string(path.duration_s()) + "] s");
  }
  if (start.t_s > 0.0 && start.t_s > path.t_entry_s()) {
    throw InputError("the initial state's instant t = " + std::to_string(start.t_s) +
                     " s is after the entry (" + std::to_string(path.t_entry_s()) +
                     " s): only phase 1, where no ring acts, is integrated backwards");
  }
  PassageRun run(model, path, settings);
  if (start.t_s > 0.0 && start.integrate_before) run.Backward(start.t_s, x);
  run.Forward(start.t_s, x);
  return run.Finish();
}

PassageResult IntegratePassage(const CarrierModel& model, const BullWheelPath& path, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q_dot0, const IntegratorSettings& settings) {
  return IntegratePassage(model, path, PassageStart{0.0, q0, q_dot0}, settings);
}

Eigen::Vector3d RatesAfterMomentumSwitch(const CarrierModel& model, const AccompanyingFrameState& frame_before,
                                         const AccompanyingFrameState& frame_after, const Eigen::Vector3d& q,
                                         const Eigen::Vector3d& q_dot_before) {
  const CarrierKinematics before = EvaluateCarrierKinematics(model.geometry, q, q_dot_before, frame_before, false, false);
  const CarrierKinematics after = EvaluateCarrierKinematics(model.geometry, q, q_dot_before, frame_after, false, false);
  const Eigen::Vector3d p_before = GeneralizedMomenta(model.mass, before);
  const Eigen::Vector3d p_after = GeneralizedMomenta(model.mass, after);
  // p_after(q') = M q' + b_after is affine with slope M(q): one solve is exact.
  const Eigen::Matrix3d M = AssembleEquationsOfMotion(model.mass, after, Eigen::Vector3d::Zero()).M;
  const Eigen::LLT<Eigen::Matrix3d> llt(M);
  if (llt.info() != Eigen::Success) {
    throw SolverError("the mass matrix M(q) is not positive definite at the switch (phi = " + std::to_string(q(0)) +
                      " rad)");
  }
  return q_dot_before + llt.solve(p_before - p_after);
}

FreeSwing FreeSwingOnTheStraight(const CarrierModel& model, const BullWheelPath& path, const Eigen::Vector3d& q0,
                                 int phases, const IntegratorSettings& settings) {
  CheckSettings(settings);
  if (phases < 1) throw InputError("entry swing phases = " + std::to_string(phases) + ": expected at least 1");
  // The straight rope of phase 1 (K0 translating, no ring, no liner), for as
  // long as it takes; its formulas hold for any t.
  const PathSegment straight{PassagePhase::kStraightBefore, LiftShape::kNone, 0.0, 1e9};
  long evaluations = 0;
  const SegmentOde ode{&model, &path, &straight, ContactState{}, &evaluations};
  auto dense = odeint::make_dense_output(settings.absolute_tolerance, settings.relative_tolerance, settings.max_step_s,
                                         odeint::runge_kutta_dopri5<State>());
  const State x0{q0(0), q0(1), q0(2), 0.0, 0.0, 0.0};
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
        period = LocateEvent(dense, [](const State& s, double) { return s[3]; }, step.first, phi_dot_old, step.second,
                             phi_dot);
      }
    }
    phi_dot_old = phi_dot;
  }
  if (first_sign == 0) throw SolverError("the chair does not swing from phi0");
  // The states at k T / N, on a fresh pass so that each is an interpolation
  // of the same accurate solution.
  FreeSwing swing;
  swing.period_s = period;
  auto sampler = odeint::make_dense_output(settings.absolute_tolerance, settings.relative_tolerance,
                                           settings.max_step_s, odeint::runge_kutta_dopri5<State>());
  sampler.initialize(x0, 0.0, settings.initial_step_s);
  for (int k = 0; k < phases; ++k) {
    const double t_k = period * k / phases;
    while (sampler.current_time() < t_k) sampler.do_step(ode);
    const State x = k == 0 ? x0 : StateAt(sampler, t_k);
    swing.q.push_back(Positions(x));
    swing.q_dot.push_back(Rates(x));
  }
  return swing;
}

}  // namespace simchair
