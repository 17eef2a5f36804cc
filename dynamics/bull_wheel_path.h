// The prescribed motion of the rope grip's point of rotation A and of the
// accompanying frame K0 through the three phases of a passage (paper
// "Equations of Motion", Figs. 4, 16, 17).
//
// Frames (docs/conventions.md, binding): K0 sits at A with x0 horizontal,
// across the rope, pointing outside (away from the bull-wheel axis), y0 along
// the direction of travel, z0 up. The wheel frame W is inertial: origin on the
// bull-wheel axis, X towards the entry point, Y the direction of travel at
// entry, Z up.
//   phase 1 (straight before): A = (R, s - L1, 0);
//   phase 2 (bull wheel):      A = (R + lift(s)) e_r(theta), theta = (s - L1)/R;
//   phase 3 (straight after):  A on the tangent at theta = wrap angle.
//
// Heading of K0 (docs/dynamics.md "Entry and exit"). With a transition length
// L > 0, K0 takes the heading of the chord of the rope path over L centred on
// A (the grip's jaws, L long, are what the liner turns): Omega rises
// continuously from 0 to v/R while A travels the last L/2 before entry and the
// first L/2 after it, and falls back likewise at exit; Omega-dot is finite and
// enters the equations as alpha_0. A itself follows the path exactly, so on a
// transition A's velocity is not along y0. With L = 0 the heading follows A
// (0 before, theta on the wheel, the wrap angle after) and Omega jumps at entry
// and exit; the segment after such a jump is marked, and the integrator
// applies the switch the installation asks for (passage_integrator.h).
//
// The intended radial movement of A (Fig. 4) is built up over ramp_length
// after entry and taken off over ramp_length before exit with the quintic
// smoothstep h(u) = 10u^3 - 15u^4 + 6u^5: lift, lift rate and lift
// acceleration are continuous (zero at both ends of a ramp); only the jerk
// jumps, and the integrator stops at every ramp end anyway. Its velocity and
// acceleration are the exact derivatives.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/installation_parameters.h"

namespace simchair {

enum class PassagePhase : int { kStraightBefore = 1, kBullWheel = 2, kStraightAfter = 3 };

// How the intended radial movement of A behaves on a segment.
enum class LiftShape { kNone, kRampUp, kHold, kRampDown };

// Which piece of the nominal rope path a point is on.
enum class PathPiece : int { kStraightBefore = 0, kArc = 1, kStraightAfter = 2 };

// A piece of the path on which every prescribed quantity is analytic: the
// integrator never steps across the boundary of a segment.
struct PathSegment {
  PassagePhase phase = PassagePhase::kStraightBefore;
  LiftShape lift = LiftShape::kNone;
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  // Transition (L > 0): the pieces the chord's rear and front ends are on.
  PathPiece chord_rear = PathPiece::kStraightBefore, chord_front = PathPiece::kStraightBefore;
  // Sudden switch (L = 0): K0's angular velocity jumps at t_begin_s (entry, exit).
  bool frame_rate_jumps_at_begin = false;
};

// Motion of the accompanying frame K0 at one instant; vectors in K0 axes.
struct AccompanyingFrameState {
  PassagePhase phase = PassagePhase::kStraightBefore;
  double s_m = 0.0;                                       // rope travel since the start of phase 1
  double theta_rad = 0.0;                                 // heading of K0: angle of x0 from W's X axis
  double lift_m = 0.0;                                    // intended outward displacement of A
  double lift_rate_m_per_s = 0.0;
  double lift_acceleration_m_per_s2 = 0.0;
  Eigen::Vector3d p_WA_W = Eigen::Vector3d::Zero();       // A in the wheel frame
  Eigen::Vector3d v_A_0 = Eigen::Vector3d::Zero();        // inertial velocity of A
  Eigen::Vector3d a_A_0 = Eigen::Vector3d::Zero();        // inertial acceleration of A
  Eigen::Vector3d w_0 = Eigen::Vector3d::Zero();          // angular velocity of K0
  Eigen::Vector3d alpha_0 = Eigen::Vector3d::Zero();      // angular acceleration of K0 (non-zero on a transition)
};

struct BullWheelPathParameters {
  double speed_m_per_s = 0.0;
  double rope_radius_m = 0.0;
  double wrap_angle_rad = 0.0;       // may be zero: no phase 2
  double straight_before_m = 0.0;    // may be zero: no phase 1
  double straight_after_m = 0.0;     // may be zero: no phase 3
  double lift_m = 0.0;
  double ramp_length_m = 0.0;
  double transition_length_m = 0.0;  // 0: sudden switch of Omega at entry and exit
};

// From the installation's [bull_wheel]; `lift_m` overrides bull_wheel.entry.lift.
BullWheelPathParameters PathParametersFrom(const BullWheelParameters& wheel, double speed_m_per_s,
                                           std::optional<double> lift_m = std::nullopt);

// Quintic smoothstep and its first two derivatives, u in [0, 1].
struct RampValue {
  double h = 0.0, dh_du = 0.0, d2h_du2 = 0.0;
};
RampValue QuinticSmoothstep(double u);

class BullWheelPath {
 public:
  // InputError for a non-positive speed or radius, negative lengths, or ramps
  // longer than half the arc.
  explicit BullWheelPath(const BullWheelPathParameters& parameters);

  const BullWheelPathParameters& parameters() const { return parameters_; }
  const std::vector<PathSegment>& segments() const { return segments_; }  // zero-length ones left out
  double duration_s() const { return duration_s_; }
  double t_entry_s() const { return t_entry_s_; }
  double t_exit_s() const { return t_exit_s_; }
  // The instant the chair arrives at the wheel: the grip's front reaches it
  // and K0 begins to turn (t_entry - L / 2v; t_entry for a sudden switch).
  // Negative when phase 1 is shorter than L / 2.
  double t_arrival_s() const { return t_arrival_s_; }
  double angular_velocity_rad_per_s() const;  // Omega = v / R on the wheel

  // Frame state at t evaluated with the formulas of `segment` (so that at a
  // boundary each side is available; t slightly outside the segment gives its
  // analytic continuation).
  AccompanyingFrameState StateAt(const PathSegment& segment, double t) const;

 private:
  BullWheelPathParameters parameters_;
  std::vector<PathSegment> segments_;
  double duration_s_ = 0.0, t_entry_s_ = 0.0, t_exit_s_ = 0.0, t_arrival_s_ = 0.0;
};

}  // namespace simchair
