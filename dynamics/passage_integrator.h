// Integration of one passage through the three phases (paper Fig. 16) with
// Boost.Odeint's Dormand-Prince 5(4) under error control, with dense output
// (controlled runge_kutta_dopri5 + its 4th-order continuous extension).
//
// Why this integrator: the problem is small (6 states), non-stiff at the
// springs' stiffness (the stiffest mode, a ring contact, is ~20 rad/s), and
// the right-hand side is cheap; an explicit embedded pair with FSAL costs six
// evaluations per step and its dense output lets events be located without
// extra steps. CVODE's BDF would pay Newton solves for no stiffness.
//
// Never across a kink: the path is cut into segments (phases, lift ramps,
// bull_wheel_path.h) and each is integrated with its own analytic model; a
// step that overshoots a segment's end is cut back by interpolation to the
// end and the stepper restarted there. Ring contacts are frozen over a step
// (the force law in contact is the table's analytic continuation); after each
// step the event functions (the hold-down insert's and the cushion's depth) are
// checked, a sign change is located on the dense output to 1e-12 s by the
// Illinois method, and integration restarts at the event with the contact
// switched. q is continuous at every restart, and q' too (the paper: the end
// state of one phase is the initial state of the next) except where K0's
// angular velocity jumps (a sudden switch at entry or exit, bull_wheel_path.h):
// there the rule of `BullWheelParameters::Switch` (core) applies.
//
// The state may be given at any instant t_start (the "entry" initial state
// holds when the chair arrives at the wheel): phase 1 before it is integrated
// backwards in time (the reversed ODE, tau = t_start - t, on the same
// Dormand-Prince stepper), the rest forwards; both write the same sample grid
// k * output_interval from t = 0.
#pragma once

#include <atomic>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynamics/bull_wheel_path.h"
#include "dynamics/carrier_equations_of_motion.h"
#include "dynamics/joint_forces.h"
#include "dynamics/section_forces.h"

namespace simchair {

// Defaults from the tolerance convergence study (docs/dynamics.md); used when
// the installation gives none ([simulation] defaults to the same values).
inline constexpr double kDefaultRelativeTolerance = 1e-8;
inline constexpr double kDefaultAbsoluteTolerance = 1e-10;  // = the schema's [simulation] defaults

// What is continuous where K0's angular velocity jumps by dOmega (a sudden
// switch at entry or exit, transition length 0) is the installation's
// `[bull_wheel.entry] switch`, core's BullWheelParameters::Switch:
//  - kMomentum: the generalized momenta p = dT/dq' (T the kinetic energy in
//    the ground frame) - the limit of a finite transition, since no spring or
//    damper can deliver an impulse; only the prescribed directions (the rope's
//    hold on the grip: A's position and K0's heading) take one. The jump is
//    M(q) dq' = -(b_after - b_before), b = p at q' = 0.
//  - kPaper: the rates q' relative to K0 (the paper's SIMCHAIR); the bodies'
//    absolute yaw rate then jumps by dOmega with no torque to cause it.
struct IntegratorSettings {
  double relative_tolerance = kDefaultRelativeTolerance;
  double absolute_tolerance = kDefaultAbsoluteTolerance;  // rad, rad/s
  double output_interval_s = 1e-3;
  double max_step_s = 0.02;      // so that no contact shorter than this is stepped over
  double initial_step_s = 1e-4;
  long max_steps = 2'000'000;
  BullWheelParameters::Switch sudden_switch = BullWheelParameters::Switch::kMomentum;
  // A carrier already inside a ring at the entry (where the rings begin to
  // act) deeper than kEntryOverlapTolerance_m: InputError instead of a step
  // force from the overlap (passage_segment_ode.h). Off for hand-built models
  // (the Lagrange reference starts inside a ring on purpose); every passage
  // of an installation (SimulatePassage) has it on.
  bool refuse_contact_inside_ring_at_entry = false;
  // Set by another thread to stop the passage at its next step with
  // Cancelled (core/error.h; Ctrl-C from Python). No result depends on it.
  const std::atomic<bool>* cancel = nullptr;
};

// The deepest overlap at the entry a passage accepts (the step force of 0.1 mm
// of the reference's insert curve is ~0.3 kN, of its cushion ~0.1 kN).
inline constexpr double kEntryOverlapTolerance_m = 1e-4;

struct IntegratorStatistics {
  long accepted_steps = 0;
  long rhs_evaluations = 0;      // by the integrator (samples are evaluated separately)
  long sample_evaluations = 0;
  int events = 0;                // located contact onsets and releases
  int restarts = 0;              // segment boundaries + events
};

// One contact of a contact element (contact_elements.h), from onset to release.
struct ContactInterval {
  int element = kHoldDownRingElement;  // its index in the carrier's list
  std::string ring = "hold_down";       // its name (ContactElement::name)
  double t_on_s = 0.0;
  double t_off_s = 0.0;
};

struct PassageSample {
  double t_s = 0.0;
  double s_m = 0.0;
  PassagePhase phase = PassagePhase::kStraightBefore;
  ContactState contact;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d q_ddot = Eigen::Vector3d::Zero();
  JointForces joint;
  SectionForces section;
  AppliedLoads loads;
  double energy_J = 0.0;
};

// The jump of the rates q' at a sudden switch (kMomentum).
struct RateJump {
  double t_s = 0.0;
  Eigen::Vector3d q_dot_before = Eigen::Vector3d::Zero(), q_dot_after = Eigen::Vector3d::Zero();
};

// Where and in which state a passage starts.
struct PassageStart {
  double t_s = 0.0;  // in [0, duration]; phase 1 before it is integrated backwards
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();
  // false: the passage starts at t_s (nothing before it is computed); the
  // entry-swing envelope's further phases, whose approach is the free swing
  // that phase 0's phase 1 already shows.
  bool integrate_before = true;
};

struct PassageResult {
  std::vector<PassageSample> samples;           // every output_interval_s, and the final instant
  std::vector<PassageSample> boundary_samples;  // both sides of every segment boundary and event
  std::vector<ContactInterval> contacts;
  std::vector<RateJump> rate_jumps;
  IntegratorStatistics statistics;
  Eigen::Matrix<double, 6, 1> final_state = Eigen::Matrix<double, 6, 1>::Zero();
};

// Integrates the whole path from the state `start` holds at start.t_s
// (backwards to t = 0 over phase 1, forwards to the end). Throws SolverError
// when the integrator fails (no partial result), InputError when the motion
// leaves a table whose policy is "error" or when start.t_s is not in phase 1
// (a ring could act before it) or outside the path.
PassageResult IntegratePassage(const CarrierModel& model, const BullWheelPath& path, const PassageStart& start,
                               const IntegratorSettings& settings);
// From (q0, q_dot0) at t = 0.
PassageResult IntegratePassage(const CarrierModel& model, const BullWheelPath& path, const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q_dot0, const IntegratorSettings& settings);

// q' just after a sudden switch from frame_before to frame_after at fixed q,
// keeping the generalized momenta continuous (Switch::kMomentum).
Eigen::Vector3d RatesAfterMomentumSwitch(const CarrierModel& model, const AccompanyingFrameState& frame_before,
                                         const AccompanyingFrameState& frame_after, const Eigen::Vector3d& q,
                                         const Eigen::Vector3d& q_dot_before);

// The free swing on the straight rope before the wheel, from q0 at rest:
// the period (time from the turning point q0 back to the next one on the same
// side, located on the dense output) and the states at N equally spaced phases
// of it (phase 0 = q0 at rest). Used for the entry-swing envelope.
struct FreeSwing {
  double period_s = 0.0;
  std::vector<Eigen::Vector3d> q, q_dot;  // N states
};
FreeSwing FreeSwingOnTheStraight(const CarrierModel& model, const BullWheelPath& path, const Eigen::Vector3d& q0,
                                 int phases, const IntegratorSettings& settings);

// The full sample (joint and section forces included) at one state.
PassageSample EvaluateSample(const CarrierModel& model, const BullWheelPath& path, const PathSegment& segment,
                             const ContactState& contact, double t, const Eigen::Vector3d& q,
                             const Eigen::Vector3d& q_dot);

}  // namespace simchair
