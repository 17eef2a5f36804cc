#include "peers/k0_prescribed_motion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair::peers {

namespace {

using Vector2 = Eigen::Vector2d;

double Cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vector2 RadialUnit(double theta) { return {std::cos(theta), std::sin(theta)}; }
Vector2 TangentUnit(double theta) { return {-std::sin(theta), std::cos(theta)}; }

// P and its first three derivatives by s, on one piece (continued analytically
// beyond it).
struct PathPoint {
  Vector2 p, d1, d2, d3;
};

struct PathGeometry {
  double R, wrap, s_entry, s_exit;

  PathPiece PieceOf(double s) const {
    if (s < s_entry) return PathPiece::kStraightBefore;
    if (s < s_exit) return PathPiece::kArc;
    return PathPiece::kStraightAfter;
  }

  PathPoint At(PathPiece piece, double s) const {
    switch (piece) {
      case PathPiece::kStraightBefore:
        return {Vector2(R, s - s_entry), Vector2(0.0, 1.0), Vector2::Zero(), Vector2::Zero()};
      case PathPiece::kArc: {
        const double theta = (s - s_entry) / R;
        return {R * RadialUnit(theta), TangentUnit(theta), -RadialUnit(theta) / R, -TangentUnit(theta) / (R * R)};
      }
      case PathPiece::kStraightAfter:
        return {R * RadialUnit(wrap) + (s - s_exit) * TangentUnit(wrap), TangentUnit(wrap), Vector2::Zero(),
                Vector2::Zero()};
    }
    return {};
  }
};

// l, dl/ds, d2l/ds2 of the quintic ramp h(u) = 10u^3 - 15u^4 + 6u^5 (the
// polynomial itself outside [0, 1]: the segment's analytic continuation).
struct LiftValue {
  double l = 0.0, d1 = 0.0, d2 = 0.0;
};

LiftValue Lift(LiftShape shape, double s, double lift, double ramp, double s_entry, double s_exit) {
  if (shape == LiftShape::kNone) return {};
  if (shape == LiftShape::kHold) return {lift, 0.0, 0.0};
  const bool up = shape == LiftShape::kRampUp;
  const double u = up ? (s - s_entry) / ramp : (s_exit - s) / ramp;
  const double du = (up ? 1.0 : -1.0) / ramp;
  const double h = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double dh = u * u * (30.0 + u * (-60.0 + 30.0 * u));
  const double d2h = u * (60.0 + u * (-180.0 + 120.0 * u));
  return {lift * h, lift * dh * du, lift * d2h * du * du};
}

void Require(bool ok, const char* key, double value, const char* expected) {
  if (ok) return;
  std::ostringstream message;
  message << key << " = " << value << ": expected " << expected;
  throw InputError(message.str());
}

}  // namespace

K0PrescribedMotion::K0PrescribedMotion(const RopePathParameters& parameters) : parameters_(parameters) {
  const BullWheelPathParameters& w = parameters_.wheel;
  const double L = parameters_.transition_length_m;
  Require(std::isfinite(w.speed_m_per_s) && w.speed_m_per_s > 0.0, "speed (m/s)", w.speed_m_per_s, "> 0");
  Require(std::isfinite(w.rope_radius_m) && w.rope_radius_m > 0.0, "rope radius (m)", w.rope_radius_m, "> 0");
  const double arc = w.rope_radius_m * w.wrap_angle_rad;
  Require(std::isfinite(L) && L >= 0.0 && L <= arc, "transition_length (m)", L, "in [0, arc length]");
  const bool lifted = w.lift_m != 0.0 && arc > 0.0;
  Require(!lifted || (w.ramp_length_m > 0.0 && 2.0 * w.ramp_length_m <= arc), "ramp_length (m)", w.ramp_length_m,
          "in (0, arc / 2] with a lift");
  s_entry_m_ = w.straight_before_m;
  s_exit_m_ = s_entry_m_ + arc;
  const double s_end = s_exit_m_ + w.straight_after_m;
  duration_s_ = s_end / w.speed_m_per_s;

  std::vector<double> breaks = {0.0, s_entry_m_, s_exit_m_, s_end};
  if (L > 0.0) {
    for (double s : {s_entry_m_ - 0.5 * L, s_entry_m_ + 0.5 * L, s_exit_m_ - 0.5 * L, s_exit_m_ + 0.5 * L})
      breaks.push_back(s);
  }
  if (lifted) {
    breaks.push_back(s_entry_m_ + w.ramp_length_m);
    breaks.push_back(s_exit_m_ - w.ramp_length_m);
  }
  std::sort(breaks.begin(), breaks.end());
  const PathGeometry path{w.rope_radius_m, w.wrap_angle_rad, s_entry_m_, s_exit_m_};
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double s0 = std::max(breaks[i], 0.0), s1 = std::min(breaks[i + 1], s_end);
    if (!(s1 - s0 > 1e-12 * std::max(1.0, s_end))) continue;
    const double s_mid = 0.5 * (s0 + s1);
    MotionSegment segment;
    segment.t_begin_s = s0 / w.speed_m_per_s;
    segment.t_end_s = s1 / w.speed_m_per_s;
    segment.piece_A = path.PieceOf(s_mid);
    segment.piece_behind = path.PieceOf(s_mid - 0.5 * L);
    segment.piece_ahead = path.PieceOf(s_mid + 0.5 * L);
    if (lifted && segment.on_wheel()) {
      segment.lift = s_mid < s_entry_m_ + w.ramp_length_m  ? LiftShape::kRampUp
                     : s_mid > s_exit_m_ - w.ramp_length_m ? LiftShape::kRampDown
                                                           : LiftShape::kHold;
    }
    segment.psi_reference_rad = std::clamp((s_mid - s_entry_m_) / w.rope_radius_m, 0.0, w.wrap_angle_rad);
    segments_.push_back(segment);
  }
}

PlanarMotion K0PrescribedMotion::At(const MotionSegment& segment, double t) const {
  const BullWheelPathParameters& w = parameters_.wheel;
  const double v = w.speed_m_per_s, R = w.rope_radius_m, L = parameters_.transition_length_m;
  const PathGeometry path{R, w.wrap_angle_rad, s_entry_m_, s_exit_m_};
  const double s = v * t;
  PlanarMotion m;

  // Heading: the direction c of y0 and its derivatives by s.
  Vector2 c, c1, c2;
  if (L > 0.0) {
    const PathPoint ahead = path.At(segment.piece_ahead, s + 0.5 * L);
    const PathPoint behind = path.At(segment.piece_behind, s - 0.5 * L);
    c = ahead.p - behind.p;
    c1 = ahead.d1 - behind.d1;
    c2 = ahead.d2 - behind.d2;
  } else {
    const PathPoint at = path.At(segment.piece_A, s);
    c = at.d1;
    c1 = at.d2;
    c2 = at.d3;
  }
  // y0 = (-sin psi, cos psi): psi = psi_ref + the angle from y0(psi_ref) to c.
  const double psi_ref = segment.psi_reference_rad;
  const Vector2 y_ref = TangentUnit(psi_ref);
  const double c2norm = c.squaredNorm();
  const double psi = psi_ref + std::atan2(Cross(y_ref, c), y_ref.dot(c));
  const double psi_s = Cross(c, c1) / c2norm;
  const double psi_ss = Cross(c, c2) / c2norm - 2.0 * c.dot(c1) * Cross(c, c1) / (c2norm * c2norm);
  m.q(0) = psi;
  m.q_dot(0) = v * psi_s;
  m.q_ddot(0) = v * v * psi_ss;

  // A: on the path, pushed out radially by the lift on the arc (polar form).
  Vector2 a, a1, a2;
  if (segment.piece_A == PathPiece::kArc) {
    const LiftValue l = Lift(segment.lift, s, w.lift_m, w.ramp_length_m, s_entry_m_, s_exit_m_);
    const double theta = (s - s_entry_m_) / R, r = R + l.l;
    const Vector2 e_r = RadialUnit(theta), e_t = TangentUnit(theta);
    a = r * e_r;
    a1 = l.d1 * e_r + (r / R) * e_t;
    a2 = (l.d2 - r / (R * R)) * e_r + (2.0 * l.d1 / R) * e_t;
  } else {
    const PathPoint at = path.At(segment.piece_A, s);
    a = at.p;
    a1 = at.d1;
    a2 = at.d2;
  }
  m.q.tail<2>() = a;
  m.q_dot.tail<2>() = v * a1;
  m.q_ddot.tail<2>() = v * v * a2;
  return m;
}

}  // namespace simchair::peers
