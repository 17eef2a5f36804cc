#include "dynamics/passage_integrator.h"

#include <Eigen/Cholesky>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "dynamics/contact_elements.h"
#include "dynamics/passage_segment_ode.h"

namespace simchair {

using passage::AllFinite;
using passage::CheckSettings;
using passage::CheckTablesCover;
using passage::ContactFromEvents;
using passage::ContactSwitch;
using passage::DenseStepper;
using passage::EarliestContactSwitch;
using passage::EvaluateEvents;
using passage::EventValues;
using passage::MakeDenseStepper;
using passage::Positions;
using passage::Rates;
using passage::ReversedSegmentOde;
using passage::SegmentOde;
using passage::State;
using passage::StateAt;
namespace odeint = boost::numeric::odeint;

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

// One passage being integrated: the shared state of the forward and backward
// sweeps (samples, contact intervals, statistics) and their steps.
class PassageRun {
 public:
  PassageRun(const CarrierModel& model, const BullWheelPath& path, const IntegratorSettings& settings)
      : model_(model), path_(path), settings_(settings), elements_(model.forces) {
    open_contact_.fill(-1);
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
  void Open(int element, double t);
  void Close(int element, double t);
  void ApplySuddenSwitch(const PathSegment& previous, const PathSegment& segment, State* x);
  // One segment from t_begin to its end; *x the state at t_begin, then at the end.
  void ForwardSegment(const PathSegment& segment, double t_begin, State* x);
  // The forward samples on the output grid up to t_reached, with the model of this step.
  void EmitSamplesUpTo(const DenseStepper& dense, const PathSegment& segment, const ContactState& contact,
                       double t_reached);
  // The event of contact element `element` at t: both sides' samples, the
  // contact interval, and the event functions g on the new side.
  void SwitchContact(int element, const PathSegment& segment, double t, const State& x, ContactState* contact,
                     EventValues* g);
  // One controlled step, every failure a SolverError naming the time t = t0 +
  // sign * (the stepper's time): sign -1, t0 = t_start on the reversed ODE.
  template <typename Dense, typename Ode>
  std::pair<double, double> Advance(Dense& dense, Ode& ode, double t_now, double sign, double t0);

  const CarrierModel& model_;
  const BullWheelPath& path_;
  const IntegratorSettings& settings_;
  const ContactElements elements_;
  PassageResult result_;
  long next_sample_ = 0;  // index k of the next forward sample time k * dt_out
  double dt_ = 0.0;
  // Per contact element, the index into result_.contacts of its open interval (-1: none).
  std::array<int, kMaxContactElements> open_contact_;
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

void PassageRun::Open(int element, double t) {
  // A contact that goes on across a segment boundary (a lift ramp's end) is one interval.
  std::vector<ContactInterval>& contacts = result_.contacts;
  int& open = open_contact_[static_cast<std::size_t>(element)];
  for (int i = static_cast<int>(contacts.size()) - 1; i >= 0; --i) {
    if (contacts[i].element != element) continue;
    if (contacts[i].t_off_s == t) {
      open = i;
      return;
    }
    break;
  }
  open = static_cast<int>(contacts.size());
  contacts.push_back({element, elements_[element].name(), t, t});
}

void PassageRun::Close(int element, double t) {
  int& index = open_contact_[static_cast<std::size_t>(element)];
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
  if (settings_.cancel != nullptr && settings_.cancel->load(std::memory_order_relaxed))
    throw Cancelled("interrupted at t = " + std::to_string(t_now) + " s of the passage");
  if (++result_.statistics.accepted_steps > settings_.max_steps) {
    throw SolverError("more than " + std::to_string(settings_.max_steps) + " steps; the motion is too stiff");
  }
  if (!AllFinite(dense.current_state())) {
    throw SolverError("the state became non-finite at t = " + std::to_string(t0 + sign * step.second) + " s");
  }
  return step;
}

void PassageRun::ApplySuddenSwitch(const PathSegment& previous, const PathSegment& segment, State* x) {
  if (!segment.frame_rate_jumps_at_begin || settings_.sudden_switch != BullWheelParameters::Switch::kMomentum) return;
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
    DenseStepper dense = MakeDenseStepper(settings_);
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
    ForwardSegment(segment, std::max(segment.t_begin_s, t_start), &x);
  }
  // The final instant, when the output grid does not end on it.
  if (result_.samples.empty() || result_.samples.back().t_s < t_final - 1e-9 * dt_out) {
    if (!path_.segments().empty()) Emit(path_.segments().back(), ContactState{}, t_final, x, &result_.samples);
  }
  x_final_ = x;
}

void PassageRun::ForwardSegment(const PathSegment& segment, double t_begin, State* x) {
  const double t_end = segment.t_end_s;
  EventValues g_old = EvaluateEvents(model_, path_, segment, *x, t_begin);
  if (settings_.refuse_contact_inside_ring_at_entry && segment.phase == PassagePhase::kBullWheel &&
      t_begin == path_.t_entry_s())
    CheckNoContactStartsInsideARing(model_, g_old, t_begin);
  ContactState contact = ContactFromEvents(g_old);
  for (int i = 0; i < elements_.size(); ++i)
    if (contact[i]) Open(i, t_begin);
  CheckTablesCover(model_, path_, segment, contact, *x, t_begin);
  Emit(segment, contact, t_begin, *x, &result_.boundary_samples);

  DenseStepper dense = MakeDenseStepper(settings_);
  SegmentOde ode{&model_, &path_, &segment, contact, &result_.statistics.rhs_evaluations};
  dense.initialize(*x, t_begin, std::min(dt_, t_end - t_begin));
  double t = t_begin;
  while (t < t_end) {
    const std::pair<double, double> step = Advance(dense, ode, t, 1.0, 0.0);
    const double t_stop = std::min(step.second, t_end);
    State x_stop = step.second <= t_end ? dense.current_state() : StateAt(dense, t_stop);
    const EventValues g_new = EvaluateEvents(model_, path_, segment, x_stop, t_stop);
    const ContactSwitch event =
        EarliestContactSwitch(dense, model_, path_, segment, contact, g_old, g_new, t, t_stop);
    if (event.element) x_stop = StateAt(dense, event.t_s);
    const double t_reached = event.element ? event.t_s : t_stop;
    EmitSamplesUpTo(dense, segment, contact, t_reached);
    CheckTablesCover(model_, path_, segment, contact, x_stop, t_reached);
    t = t_reached;
    dt_ = dense.current_time_step();
    if (event.element) {
      SwitchContact(*event.element, segment, t, x_stop, &contact, &g_old);
      ode.contact = contact;
      dense.initialize(x_stop, t, std::min(dt_, std::max(t_end - t, 1e-12)));
    } else {
      g_old = g_new;
    }
    *x = x_stop;
  }
  Emit(segment, contact, t_end, *x, &result_.boundary_samples);
  for (int i = 0; i < elements_.size(); ++i) Close(i, t_end);
  ++result_.statistics.restarts;
}

void PassageRun::EmitSamplesUpTo(const DenseStepper& dense, const PathSegment& segment, const ContactState& contact,
                                 double t_reached) {
  const double dt_out = settings_.output_interval_s;
  const double t_final = path_.duration_s();
  while (SampleTime(next_sample_) <= t_reached + 1e-12 * dt_out && SampleTime(next_sample_) <= t_final) {
    const double ts = std::min(SampleTime(next_sample_), t_reached);
    const State xs = StateAt(dense, ts);
    CheckTablesCover(model_, path_, segment, contact, xs, ts);
    Emit(segment, contact, ts, xs, &result_.samples);
    ++next_sample_;
  }
}

void PassageRun::SwitchContact(int element, const PathSegment& segment, double t, const State& x,
                               ContactState* contact, EventValues* g) {
  ++result_.statistics.events;
  ++result_.statistics.restarts;
  Emit(segment, *contact, t, x, &result_.boundary_samples);
  const bool in_contact = !(*contact)[element];
  contact->Set(element, in_contact);
  if (in_contact) Open(element, t); else Close(element, t);
  Emit(segment, *contact, t, x, &result_.boundary_samples);
  *g = EvaluateEvents(model_, path_, segment, x, t);
  // Keep the new side's sign exactly (the root is located on the new side).
  double& g_element = (*g)[element];
  g_element = in_contact ? std::max(g_element, 0.0) : std::min(g_element, 0.0);
}

PassageResult PassageRun::Finish() {
  for (int i = 0; i < 6; ++i) result_.final_state(i) = x_final_[i];
  return std::move(result_);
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
  const CarrierKinematics before = EvaluateCarrierKinematics(model.geometry, q, q_dot_before, frame_before,
                                                             ContactPointMotion::PositionsOnly());
  const CarrierKinematics after = EvaluateCarrierKinematics(model.geometry, q, q_dot_before, frame_after,
                                                            ContactPointMotion::PositionsOnly());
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

}  // namespace simchair
