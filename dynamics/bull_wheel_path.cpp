#include "dynamics/bull_wheel_path.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <sstream>

#include "core/error.h"

namespace simchair {

namespace {

void RequireFinite(double value, const char* key, bool positive) {
  if (!std::isfinite(value) || (positive ? value <= 0.0 : value < 0.0)) {
    std::ostringstream message;
    message << key << " = " << value << ": expected a finite " << (positive ? "positive" : "non-negative")
            << " number";
    throw InputError(message.str());
  }
}

}  // namespace

BullWheelPathParameters PathParametersFrom(const BullWheelParameters& wheel, double speed_m_per_s,
                                           std::optional<double> lift_m) {
  BullWheelPathParameters p;
  p.speed_m_per_s = speed_m_per_s;
  p.rope_radius_m = wheel.rope_radius_m;
  p.wrap_angle_rad = wheel.wrap_angle_rad;
  p.straight_before_m = wheel.straight_before_m;
  p.straight_after_m = wheel.straight_after_m;
  p.lift_m = lift_m.value_or(wheel.entry_lift_m);
  p.ramp_length_m = wheel.entry_ramp_length_m;
  p.transition_length_m = wheel.entry_transition_length_m;
  return p;
}

RampValue QuinticSmoothstep(double u) {
  if (u <= 0.0) return {0.0, 0.0, 0.0};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  const double u2 = u * u;
  return {u * u2 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - 2.0 * u + u2),
          60.0 * u * (1.0 - 3.0 * u + 2.0 * u2)};
}

namespace {

// The nominal rope path (no lift) as a function of sigma = s - s_entry, on a
// given piece (its analytic continuation outside the piece): the point, the
// unit tangent and the curvature vector dT/dsigma, all in W.
struct RopePathPoint {
  Eigen::Vector2d p, tangent, curvature;
};

RopePathPoint RopePathAt(PathPiece piece, double sigma, double R, double wrap) {
  RopePathPoint q;
  switch (piece) {
    case PathPiece::kStraightBefore:
      q.p = {R, sigma};
      q.tangent = {0.0, 1.0};
      q.curvature = {0.0, 0.0};
      break;
    case PathPiece::kArc: {
      const double theta = sigma / R, c = std::cos(theta), s = std::sin(theta);
      q.p = {R * c, R * s};
      q.tangent = {-s, c};
      q.curvature = {-c / R, -s / R};
      break;
    }
    case PathPiece::kStraightAfter: {
      const double c = std::cos(wrap), s = std::sin(wrap), along = sigma - R * wrap;
      q.p = {R * c - along * s, R * s + along * c};
      q.tangent = {-s, c};
      q.curvature = {0.0, 0.0};
      break;
    }
  }
  return q;
}

PathPiece PieceOf(double sigma, double arc_m) {
  if (sigma < 0.0) return PathPiece::kStraightBefore;
  if (sigma <= arc_m) return PathPiece::kArc;
  return PathPiece::kStraightAfter;
}


// A's velocity and acceleration in W axes: what a transition needs, K0's
// heading there being the chord's, not that of A's own piece.
struct MotionInW {
  Eigen::Vector3d v_A_W = Eigen::Vector3d::Zero(), a_A_W = Eigen::Vector3d::Zero();
};

// The intended lift l(s) on a ramp and its time derivatives (s' = v).
void SetRampLift(const BullWheelPathParameters& p, bool up, double s_entry, double s_exit,
                 AccompanyingFrameState* state) {
  const double v = p.speed_m_per_s;
  const double u = up ? (state->s_m - s_entry) / p.ramp_length_m : (s_exit - state->s_m) / p.ramp_length_m;
  // The analytic continuation outside [0, 1] is the polynomial itself.
  const double u2 = u * u;
  const double h = u * u2 * (10.0 - 15.0 * u + 6.0 * u2);
  const double dh = 30.0 * u2 * (1.0 - 2.0 * u + u2);
  const double d2h = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2);
  const double du_dt = (up ? v : -v) / p.ramp_length_m;
  state->lift_m = p.lift_m * h;
  state->lift_rate_m_per_s = p.lift_m * dh * du_dt;
  state->lift_acceleration_m_per_s2 = p.lift_m * d2h * du_dt * du_dt;
}

// Phase 2 with K0's heading theta: polar kinematics of A = r e_r(theta),
// theta' = Omega, in (e_r, e_theta, e_z). A's motion in W only for a
// transition (zero otherwise).
MotionInW SetStateOnWheel(const BullWheelPathParameters& p, LiftShape lift, double s_entry, double s_exit,
                          bool transition, AccompanyingFrameState* state) {
  const double v = p.speed_m_per_s;
  const double R = p.rope_radius_m;
  const double Omega = v / R;
  state->theta_rad = (state->s_m - s_entry) / R;
  if (lift == LiftShape::kRampUp || lift == LiftShape::kRampDown) {
    SetRampLift(p, lift == LiftShape::kRampUp, s_entry, s_exit, state);
  } else if (lift == LiftShape::kHold) {
    state->lift_m = p.lift_m;
  }
  const double r = R + state->lift_m;
  const double c = std::cos(state->theta_rad), s = std::sin(state->theta_rad);
  state->p_WA_W = Eigen::Vector3d(r * c, r * s, 0.0);
  state->v_A_0 = Eigen::Vector3d(state->lift_rate_m_per_s, r * Omega, 0.0);
  state->a_A_0 = Eigen::Vector3d(state->lift_acceleration_m_per_s2 - r * Omega * Omega,
                                 2.0 * state->lift_rate_m_per_s * Omega, 0.0);
  state->w_0 = Eigen::Vector3d(0.0, 0.0, Omega);
  MotionInW motion;
  if (transition) {
    motion.v_A_W << c * state->v_A_0.x() - s * state->v_A_0.y(), s * state->v_A_0.x() + c * state->v_A_0.y(), 0.0;
    motion.a_A_W << c * state->a_A_0.x() - s * state->a_A_0.y(), s * state->a_A_0.x() + c * state->a_A_0.y(), 0.0;
  }
  return motion;
}

// Finite transition: K0's heading is that of the chord d = P(s + L/2) -
// P(s - L/2) of the nominal rope path; with d_s = T_front - T_rear and
// d_ss = K_front - K_rear (K = dT/ds) its angle a = atan2(d_y, d_x) has
//   a' = v (d x d_s) / |d|^2,
//   a'' = v^2 [(d x d_ss) |d|^2 - (d x d_s) 2 d . d_s] / |d|^4.
// A's motion, known in W, is then expressed in K0's axes.
void TurnToChordHeading(const BullWheelPathParameters& p, const PathSegment& segment, double s_entry,
                        const MotionInW& motion, AccompanyingFrameState* state) {
  const double v = p.speed_m_per_s;
  const double R = p.rope_radius_m;
  const double L = p.transition_length_m;
  const double sigma = state->s_m - s_entry;
  const RopePathPoint rear = RopePathAt(segment.chord_rear, sigma - 0.5 * L, R, p.wrap_angle_rad);
  const RopePathPoint front = RopePathAt(segment.chord_front, sigma + 0.5 * L, R, p.wrap_angle_rad);
  const Eigen::Vector2d d = front.p - rear.p, d_s = front.tangent - rear.tangent,
                        d_ss = front.curvature - rear.curvature;
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double n = d.squaredNorm(), c1 = cross(d, d_s), c2 = cross(d, d_ss);
  // y0 along d: x0 at -90 deg from it; unwrapped to within pi of A's own
  // heading (theta on the wheel), so that the heading is continuous.
  const double heading =
      state->theta_rad + std::remainder(std::atan2(d.y(), d.x()) - 0.5 * M_PI - state->theta_rad, 2.0 * M_PI);
  const double heading_rate = v * c1 / n;
  const double heading_acceleration = v * v * (c2 * n - 2.0 * c1 * d.dot(d_s)) / (n * n);
  state->theta_rad = heading;
  state->w_0 = Eigen::Vector3d(0.0, 0.0, heading_rate);
  state->alpha_0 = Eigen::Vector3d(0.0, 0.0, heading_acceleration);
  // R_0_W = Rz(heading)^T.
  const Eigen::Matrix3d R_W_0 = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  state->v_A_0 = R_W_0.transpose() * motion.v_A_W;
  state->a_A_0 = R_W_0.transpose() * motion.a_A_W;
}

}  // namespace

BullWheelPath::BullWheelPath(const BullWheelPathParameters& parameters) : parameters_(parameters) {
  const BullWheelPathParameters& p = parameters_;
  RequireFinite(p.speed_m_per_s, "path speed_m_per_s", true);
  RequireFinite(p.rope_radius_m, "path rope_radius_m", true);
  RequireFinite(p.wrap_angle_rad, "path wrap_angle_rad", false);
  RequireFinite(p.straight_before_m, "path straight_before_m", false);
  RequireFinite(p.straight_after_m, "path straight_after_m", false);
  if (!std::isfinite(p.lift_m)) throw InputError("path lift_m is not finite");
  RequireFinite(p.ramp_length_m, "path ramp_length_m", false);
  RequireFinite(p.transition_length_m, "path transition_length_m", false);
  const double v = p.speed_m_per_s;
  const double arc_m = p.rope_radius_m * p.wrap_angle_rad;
  const bool lifted = p.lift_m != 0.0 && arc_m > 0.0;
  if (lifted && !(p.ramp_length_m > 0.0)) {
    throw InputError("path ramp_length_m = 0 with a lift of " + std::to_string(p.lift_m) +
                     " m: expected a positive ramp length (the lift cannot jump)");
  }
  if (lifted && 2.0 * p.ramp_length_m > arc_m) {
    std::ostringstream message;
    message << "path ramp_length_m = " << p.ramp_length_m << " m: expected at most half the arc ("
            << 0.5 * arc_m << " m), the lift is built up after entry and taken off before exit";
    throw InputError(message.str());
  }
  if (p.transition_length_m > arc_m) {
    std::ostringstream message;
    message << "path transition_length_m = " << p.transition_length_m
            << " m: expected at most the arc on the wheel (" << arc_m << " m)";
    throw InputError(message.str());
  }
  const double L = p.transition_length_m;
  t_entry_s_ = p.straight_before_m / v;
  t_exit_s_ = t_entry_s_ + arc_m / v;
  duration_s_ = t_exit_s_ + p.straight_after_m / v;
  t_arrival_s_ = t_entry_s_ - 0.5 * L / v;

  // Every instant at which some prescribed quantity stops being analytic.
  std::vector<double> cuts = {0.0, t_entry_s_, t_exit_s_, duration_s_};
  const double t_ramp = lifted ? p.ramp_length_m / v : 0.0;
  if (lifted) cuts.insert(cuts.end(), {t_entry_s_ + t_ramp, t_exit_s_ - t_ramp});
  if (L > 0.0) {
    for (double t_kink : {t_entry_s_, t_exit_s_})
      cuts.insert(cuts.end(), {t_kink - 0.5 * L / v, t_kink + 0.5 * L / v});
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> times;
  for (double t : cuts) {
    if (t < 0.0 || t > duration_s_) continue;
    if (!times.empty() && t - times.back() <= 1e-12 * std::max(1.0, duration_s_)) continue;
    times.push_back(t);
  }
  const double s_entry = p.straight_before_m;
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    PathSegment segment;
    segment.t_begin_s = times[i];
    segment.t_end_s = times[i + 1];
    const double sigma_mid = v * 0.5 * (times[i] + times[i + 1]) - s_entry;
    switch (PieceOf(sigma_mid, arc_m)) {
      case PathPiece::kStraightBefore: segment.phase = PassagePhase::kStraightBefore; break;
      case PathPiece::kArc: segment.phase = PassagePhase::kBullWheel; break;
      case PathPiece::kStraightAfter: segment.phase = PassagePhase::kStraightAfter; break;
    }
    if (segment.phase == PassagePhase::kBullWheel && lifted) {
      segment.lift = sigma_mid < p.ramp_length_m        ? LiftShape::kRampUp
                     : sigma_mid > arc_m - p.ramp_length_m ? LiftShape::kRampDown
                                                          : LiftShape::kHold;
    }
    if (L > 0.0) {
      segment.chord_rear = PieceOf(sigma_mid - 0.5 * L, arc_m);
      segment.chord_front = PieceOf(sigma_mid + 0.5 * L, arc_m);
    } else if (arc_m > 0.0) {
      // The phase changes at this segment's start: Omega jumps there.
      segment.frame_rate_jumps_at_begin =
          i > 0 && segment.phase != segments_.back().phase;
    }
    segments_.push_back(segment);
  }
}

double BullWheelPath::angular_velocity_rad_per_s() const {
  return parameters_.speed_m_per_s / parameters_.rope_radius_m;
}

AccompanyingFrameState BullWheelPath::StateAt(const PathSegment& segment, double t) const {
  const BullWheelPathParameters& p = parameters_;
  const double v = p.speed_m_per_s;
  const double R = p.rope_radius_m;
  AccompanyingFrameState state;
  state.phase = segment.phase;
  state.s_m = v * t;
  const double s_entry = p.straight_before_m;
  const double s_exit = s_entry + R * p.wrap_angle_rad;
  const bool transition = p.transition_length_m > 0.0;
  // A in W and, for a sudden switch, K0 with the heading of A's own piece
  // (v_A_0, a_A_0 in K0 axes, exact polar kinematics on the wheel).
  MotionInW motion;
  switch (segment.phase) {
    case PassagePhase::kStraightBefore:
      state.theta_rad = 0.0;
      state.p_WA_W = Eigen::Vector3d(R, state.s_m - s_entry, 0.0);
      state.v_A_0 = Eigen::Vector3d(0.0, v, 0.0);
      motion.v_A_W = state.v_A_0;
      break;
    case PassagePhase::kBullWheel:
      motion = SetStateOnWheel(p, segment.lift, s_entry, s_exit, transition, &state);
      break;
    case PassagePhase::kStraightAfter: {
      state.theta_rad = p.wrap_angle_rad;
      const double c = std::cos(state.theta_rad), s = std::sin(state.theta_rad);
      const double along = state.s_m - s_exit;
      state.p_WA_W = Eigen::Vector3d(R * c - along * s, R * s + along * c, 0.0);
      state.v_A_0 = Eigen::Vector3d(0.0, v, 0.0);
      motion.v_A_W = Eigen::Vector3d(-v * s, v * c, 0.0);
      break;
    }
  }
  if (transition) TurnToChordHeading(p, segment, s_entry, motion, &state);
  return state;
}

}  // namespace simchair
