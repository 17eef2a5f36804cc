// The prescribed motion of the accompanying frame K0 for the Simbody peer
// (peers/simbody_carrier_model.h), written here a second time and
// independently of dynamics/bull_wheel_path: the peer must not share the code
// it checks. K0 is a body on a planar mobilizer on the ground (the wheel frame
// W, docs/dynamics.md "Path"), whose three coordinates are prescribed:
//   q = (psi, X_A, Y_A): psi the heading (angle of x0 from W's X axis, about
//   +Z), (X_A, Y_A) the point A in W,
// with their first two time derivatives (Simbody needs q, q', q'' exactly).
//
// The rope path P(s) (s = v t, the rope travel since the start of phase 1):
//   straight before along +Y at X = R up to s_entry, the arc of radius R about
//   the wheel axis, the straight after along the exit tangent.
// A = P(s) + l(s) e_r on the arc (the intended lift, paper Fig. 4, quintic
// ramps after entry and before exit), A = P(s) on the straights.
// Heading: with transition length L = 0, the path tangent (psi = theta on the
// arc, K0 switched on and off suddenly, Omega jumps: the paper's convention);
// with L > 0 (issue 13), the heading of the chord P(s + L/2) - P(s - L/2), so
// that Omega = dpsi/dt rises continuously over L and Omega-dot = d2psi/dt2 is
// finite:
//   psi'  = (c x c') / |c|^2,
//   psi'' = (c x c'') / |c|^2 - 2 (c . c') (c x c') / |c|^4   (per s; times v, v^2)
// with c the chord and ' = d/ds (x the planar cross product).
// Every quantity is analytic between the breakpoints (entry, exit, lift ramp
// ends, and s_entry +- L/2, s_exit +- L/2 where a chord end crosses a kink of
// P); the peer integrates segment by segment and never steps across one.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/installation_parameters.h"
#include "dynamics/bull_wheel_path.h"

namespace simchair::peers {

// At a sudden switch (L = 0) Omega jumps; what stays continuous (issue 13's
// `[bull_wheel.entry] switch`): the rates relative to K0 ("paper", the
// paper's SIMCHAIR and simchair before issue 13) or the generalized momenta
// ("momentum"), core's BullWheelParameters::Switch. Without a jump both are
// the same.

struct RopePathParameters {
  BullWheelPathParameters wheel;     // speed, R, wrap angle, straights, lift, ramp length
  double transition_length_m = 0.0;  // L of the chord heading; 0 = the sudden switch
  BullWheelParameters::Switch sudden_switch = BullWheelParameters::Switch::kPaper;
};

// Which analytic piece of the rope path a point is on.
enum class PathPiece : int { kStraightBefore = 0, kArc = 1, kStraightAfter = 2 };

// An interval of time on which K0's motion is one analytic expression: the
// pieces of the chord ends and of A, and the lift's shape, are fixed.
struct MotionSegment {
  double t_begin_s = 0.0, t_end_s = 0.0;
  PathPiece piece_A = PathPiece::kStraightBefore;       // A (and the tangent when L = 0)
  PathPiece piece_behind = PathPiece::kStraightBefore;  // chord end s - L/2
  PathPiece piece_ahead = PathPiece::kStraightBefore;   // chord end s + L/2
  LiftShape lift = LiftShape::kNone;
  double psi_reference_rad = 0.0;  // unwraps the heading (the tangent's angle at mid-segment)
  bool on_wheel() const { return piece_A == PathPiece::kArc; }
};

// q, q', q'' of K0's planar mobilizer at one instant.
struct PlanarMotion {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // psi (rad), X_A, Y_A (m)
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d q_ddot = Eigen::Vector3d::Zero();
};

class K0PrescribedMotion {
 public:
  // InputError for a non-positive speed or radius, a negative transition
  // length or one longer than the arc.
  explicit K0PrescribedMotion(const RopePathParameters& parameters);

  const std::vector<MotionSegment>& segments() const { return segments_; }
  double duration_s() const { return duration_s_; }
  double t_entry_s() const { return s_entry_m_ / parameters_.wheel.speed_m_per_s; }
  double t_exit_s() const { return s_exit_m_ / parameters_.wheel.speed_m_per_s; }

  // Evaluated with the formulas of `segment` (its analytic continuation just
  // outside it, so that each side of a breakpoint is available).
  PlanarMotion At(const MotionSegment& segment, double t) const;

 private:
  RopePathParameters parameters_;
  double s_entry_m_ = 0.0, s_exit_m_ = 0.0, duration_s_ = 0.0;
  std::vector<MotionSegment> segments_;
};

}  // namespace simchair::peers
