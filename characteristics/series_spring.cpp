#include "characteristics/series_spring.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

// One component (0: F_h = F_res sin alpha, 1: F_v = F_res cos alpha) of the
// cushion force as a monotone-cubic curve over depth, with the unloaded point
// (0, 0) added when the table starts deeper.
TabulatedCurve CushionComponent(const Eigen::VectorXd& depth, const Eigen::VectorXd& F_res,
                                const Eigen::VectorXd& alpha, const std::string& name, int component) {
  const Eigen::Index n = depth.size();
  if (n < 2 || F_res.size() != n || alpha.size() != n) {
    throw InputError(name + ": the cushion characteristic needs at least two rows of depth, F_res and alpha");
  }
  if (!depth.allFinite() || !F_res.allFinite() || !alpha.allFinite()) {
    throw InputError(name + ": the cushion characteristic has a non-finite value");
  }
  if (depth(0) < 0.0) {
    throw InputError(name + ": depth " + std::to_string(depth(0)) + " m is negative; expected depth >= 0");
  }
  const Eigen::Index offset = depth(0) > 0.0 ? 1 : 0;
  Eigen::VectorXd x(n + offset), y(n + offset);
  if (offset == 1) x(0) = y(0) = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (F_res(i) < 0.0) {
      throw InputError(name + ": row " + std::to_string(i + 1) + ": F_res_N " + std::to_string(F_res(i)) +
                       " is negative; expected the magnitude of the cushion force");
    }
    x(i + offset) = depth(i);
    y(i + offset) = F_res(i) * (component == 0 ? std::sin(alpha(i)) : std::cos(alpha(i)));
  }
  return TabulatedCurve(x, y, Interpolation::kMonotoneCubic, OutOfRange::kLinearExtension,
                        name + (component == 0 ? ": F_h_N(depth_m)" : ": F_v_N(depth_m)"));
}

}  // namespace

CushionCharacteristic::CushionCharacteristic(const Eigen::VectorXd& depth_m, const Eigen::VectorXd& F_res_N,
                                             const Eigen::VectorXd& alpha_rad, std::string name)
    : F_h_(CushionComponent(depth_m, F_res_N, alpha_rad, name, 0)),
      F_v_(CushionComponent(depth_m, F_res_N, alpha_rad, name, 1)) {}

Eigen::Vector2d CushionCharacteristic::Force(double d) const {
  if (d <= 0.0) return Eigen::Vector2d::Zero();  // no contact
  return {F_h_.Value(d), F_v_.Value(d)};
}

Eigen::Vector2d CushionCharacteristic::Slope(double d) const {
  if (d <= 0.0) return Eigen::Vector2d::Zero();
  return {F_h_.Slope(d), F_v_.Slope(d)};
}

double SeriesSpring::Solution::alpha_rad() const { return std::atan2(F_arm_N(0), F_arm_N(1)); }

SeriesSpring::SeriesSpring(std::optional<Eigen::Matrix2d> k1, CushionCharacteristic cushion)
    : k1_(std::move(k1)), cushion_(std::move(cushion)) {
  if (k1_) {
    const Eigen::Matrix2d& k = *k1_;
    if (!k.allFinite() || !(k(0, 0) > 0.0) || !(k(1, 1) > 0.0) || !(k.determinant() > 0.0)) {
      std::ostringstream s;
      s << "guide ring k1 = [" << k(0, 0) << ", " << k(0, 1) << "; " << k(1, 0) << ", " << k(1, 1)
        << "] N/m is not a stiffness (expected positive diagonal and determinant)";
      throw InputError(s.str());
    }
    compliance_ = k.inverse();
  }
}

SeriesSpring::SeriesSpring(const Eigen::Matrix2d& k1_N_per_m, CushionCharacteristic cushion)
    : SeriesSpring(std::optional<Eigen::Matrix2d>(k1_N_per_m), std::move(cushion)) {}

SeriesSpring SeriesSpring::WithRigidRing(CushionCharacteristic cushion) {
  return SeriesSpring(std::optional<Eigen::Matrix2d>(), std::move(cushion));
}

Eigen::Vector2d SeriesSpring::Residual(double D, const Eigen::Vector2d& u) const {
  const Eigen::Matrix2d k = k1_ ? *k1_ : Eigen::Matrix2d::Zero();
  return k * u + cushion_.Force(D + u(0));
}

Eigen::Matrix2d SeriesSpring::Jacobian(double D, const Eigen::Vector2d& u) const {
  Eigen::Matrix2d J = k1_ ? *k1_ : Eigen::Matrix2d::Zero();
  J.col(0) += cushion_.Slope(D + u(0));  // F'(d) e_r^T
  return J;
}

SeriesSpring::Solution SeriesSpring::AtRubberDepth(double d) const {
  Solution s;
  s.rubber_depth_m = d;
  s.F_arm_N = cushion_.Force(d);
  s.u_ring_m = -compliance_ * s.F_arm_N;
  s.arm_depth_m = d - s.u_ring_m(0);
  return s;
}

SeriesSpring SeriesSpring::WithSteelPastRubber() const {
  if (!k1_) throw InputError(cushion_.name() + ": a rigid ring has no steel stiffness to continue on past the rubber");
  SeriesSpring on_steel = *this;
  on_steel.steel_past_rubber_ = true;
  return on_steel;
}

SeriesSpring::Solution SeriesSpring::OnSteel(double D) const {
  Solution end = AtRubberDepth(cushion_.max_depth_m());
  const double F_end = end.F_arm_N.norm();
  if (!(F_end > 0.0)) throw InputError(cushion_.name() + ": no force at the rubber's deepest depth to continue on the steel");
  const Eigen::Vector2d e = end.F_arm_N / F_end;
  const double radial_compliance = (compliance_ * e)(0);  // (k1^-1 e)_r, m/N
  if (!(radial_compliance > 0.0)) {
    std::ostringstream m;
    m << cushion_.name() << ": the ring does not resist the end force direction (alpha " << end.alpha_rad()
      << " rad): (k1^-1 e)_r = " << radial_compliance << " m/N; expected > 0";
    throw InputError(m.str());
  }
  const double s = (D - end.arm_depth_m) / radial_compliance;  // force beyond the rubber's end, N
  end.F_arm_N += s * e;
  end.u_ring_m = -compliance_ * end.F_arm_N;
  end.arm_depth_m = D;
  end.on_steel = true;
  return end;
}

Eigen::Vector2d SeriesSpring::ArmStiffness(const Solution& s) const {
  if (s.on_steel) {
    const Eigen::Vector2d e = s.F_arm_N.normalized();
    return e / (compliance_ * e)(0);
  }
  const Eigen::Vector2d slope = cushion_.Slope(s.rubber_depth_m);
  if (!k1_) return slope;
  // R(u; D) = k1 u + F(D + u_r) = 0: J du/dD = -F', dF/dD = F' (1 + du_r/dD).
  const Eigen::Vector2d du = -Jacobian(s.arm_depth_m, s.u_ring_m).partialPivLu().solve(slope);
  return slope * (1.0 + du(0));
}

SeriesSpring::Solution SeriesSpring::Solve(double D, const Eigen::Vector2d& u_start,
                                           const SeriesSpringOptions& options) const {
  if (steel_past_rubber_ && D > max_arm_depth_m()) return OnSteel(D);
  Solution s;
  s.arm_depth_m = D;
  if (!k1_) {
    s.rubber_depth_m = D;
    s.F_arm_N = cushion_.Force(D);
  } else {
    Eigen::Vector2d u = u_start;
    Eigen::Vector2d R = Residual(D, u);
    bool converged = false;
    for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
      const Eigen::Matrix2d J = Jacobian(D, u);
      if (!(std::abs(J.determinant()) > 1e-12 * J.squaredNorm())) {
        throw SolverError("series spring: singular Jacobian at arm depth " + std::to_string(D) + " m");
      }
      const Eigen::Vector2d step = -J.partialPivLu().solve(R);
      // Backtracking on |R|: the cushion stiffens, a full step can overshoot.
      double t = 1.0;
      Eigen::Vector2d trial = u + step, R_trial = Residual(D, trial);
      for (int halving = 0; halving < 40 && R_trial.norm() > (1.0 - 1e-4 * t) * R.norm(); ++halving) {
        t *= 0.5;
        trial = u + t * step;
        R_trial = Residual(D, trial);
      }
      u = trial;
      R = R_trial;
      s.iterations = iteration;
      const double force_scale = cushion_.Force(D + u(0)).norm();
      if (R.norm() <= options.force_tolerance_N + 1e-12 * force_scale &&
          t * step.norm() <= options.displacement_tolerance_m + 1e-9 * u.norm()) {
        converged = true;
        break;
      }
    }
    if (!converged) {
      std::ostringstream m;
      m << "series spring: Newton did not converge at arm depth " << D << " m after " << options.max_iterations
        << " iterations (|R| = " << R.norm() << " N)";
      throw SolverError(m.str());
    }
    s.u_ring_m = u;
    s.rubber_depth_m = D + u(0);
    s.F_arm_N = cushion_.Force(s.rubber_depth_m);
  }
  if (s.rubber_depth_m > cushion_.max_depth_m() * (1.0 + 1e-12)) {
    std::ostringstream m;
    m << cushion_.name() << ": arm depth " << D << " m compresses the rubber by " << s.rubber_depth_m
      << " m, beyond the table's " << cushion_.max_depth_m() << " m";
    throw InputError(m.str());
  }
  return s;
}

}  // namespace simchair
