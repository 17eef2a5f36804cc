#include "dynamics/carrier_kinematics.h"

namespace simchair {

namespace {

using Jet3 = ceres::Jet<double, 3>;
using Jet1 = ceres::Jet<double, 1>;
using Taylor2 = ceres::Jet<Jet1, 1>;  // second-order Taylor coefficients along tau

// d/dtau and d^2/dtau^2 of a nested-Jet scalar x(tau) = a + (eps1 + eps2) x' + eps1 eps2 x''.
inline double First(const Taylor2& x) { return x.a.v[0]; }
inline double Second(const Taylor2& x) { return x.v[0].v[0]; }

void FillPoint(const Vector3T<Jet3>& p_jet, const Vector3T<Taylor2>& p_tau, const Eigen::Vector3d& q_dot,
               const AccompanyingFrameState& frame, PointKinematics* point) {
  Eigen::Vector3d v_rel, a_rel;
  for (int i = 0; i < 3; ++i) {
    point->p_0(i) = p_jet(i).a;
    point->J_0.row(i) = p_jet(i).v.transpose();
    v_rel(i) = First(p_tau(i));
    a_rel(i) = Second(p_tau(i));
  }
  (void)q_dot;  // v_rel = J q' (checked in the tests); taken from the Taylor pass
  const Eigen::Vector3d& w = frame.w_0;
  const Eigen::Vector3d& p = point->p_0;
  point->v_0 = frame.v_A_0 + w.cross(p) + v_rel;
  point->a_star_0 = frame.a_A_0 + frame.alpha_0.cross(p) + w.cross(w.cross(p)) + 2.0 * w.cross(v_rel) + a_rel;
}

// vee(skew(A R^T)) from the six off-diagonal entries of A R^T only.
inline Eigen::Vector3d VeeOfSkewPartOfProductWithTranspose(const Eigen::Matrix3d& A, const Eigen::Matrix3d& R) {
  auto entry = [&](int i, int j) { return A.row(i).dot(R.row(j)); };
  return 0.5 * Eigen::Vector3d(entry(2, 1) - entry(1, 2), entry(0, 2) - entry(2, 0), entry(1, 0) - entry(0, 1));
}

void FillBody(const Matrix3T<Jet3>& R_jet, const Matrix3T<Taylor2>& R_tau, const AccompanyingFrameState& frame,
              BodyKinematics* body) {
  Eigen::Matrix3d R, R_dot, R_ddot;
  Eigen::Matrix<double, 3, 3> dR[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      R(i, j) = R_jet(i, j).a;
      for (int k = 0; k < 3; ++k) dR[k](i, j) = R_jet(i, j).v[k];
      R_dot(i, j) = First(R_tau(i, j));
      R_ddot(i, j) = Second(R_tau(i, j));
    }
  }
  body->R_0_i = R;
  for (int k = 0; k < 3; ++k) body->J_0.col(k) = VeeOfSkewPartOfProductWithTranspose(dR[k], R);
  const Eigen::Vector3d w_rel = VeeOfSkewPartOfProductWithTranspose(R_dot, R);
  // d/dt (R' R^T) = R'' R^T + R' R'^T; the second term is symmetric.
  const Eigen::Vector3d alpha_rel = VeeOfSkewPartOfProductWithTranspose(R_ddot, R);
  body->w_0 = frame.w_0 + w_rel;
  body->alpha_star_0 = frame.alpha_0 + alpha_rel + frame.w_0.cross(w_rel);
}

}  // namespace

CarrierConfiguration<double> CarrierConfigurationAt(const CarrierGeometry& geometry, const Eigen::Vector3d& q) {
  return CarrierConfigurationAt<double>(geometry, q(0), q(1), q(2));
}

CarrierKinematics EvaluateCarrierKinematics(const CarrierGeometry& geometry, const Eigen::Vector3d& q,
                                            const Eigen::Vector3d& q_dot, const AccompanyingFrameState& frame,
                                            ContactPointMotion points) {
  // One sincos per angle; the Jets of cos and sin are built from it.
  double c[3], s[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = std::cos(q(i));
    s[i] = std::sin(q(i));
  }
  // Pass 1: Jacobians d/dq (cos q_i = c_i - s_i dq_i, sin q_i = s_i + c_i dq_i).
  Jet3 cos_jet[3], sin_jet[3];
  for (int i = 0; i < 3; ++i) {
    cos_jet[i] = Jet3(c[i]);
    sin_jet[i] = Jet3(s[i]);
    cos_jet[i].v[i] = -s[i];
    sin_jet[i].v[i] = c[i];
  }
  const CarrierConfiguration<Jet3> c_jet = CarrierConfigurationFromTrig<Jet3>(
      geometry, cos_jet[0], sin_jet[0], cos_jet[1], sin_jet[1], cos_jet[2], sin_jet[2], points);
  // Pass 2: along the trajectory q(tau) = q + q' tau (q'' = 0), second-order
  // Taylor coefficients: sin = s + c w tau - s w^2 tau^2 / 2, cos = c - s w tau - c w^2 tau^2 / 2.
  Taylor2 cos_tau[3], sin_tau[3];
  for (int i = 0; i < 3; ++i) {
    const double w = q_dot(i);
    auto make = [w](double value, double first, double second) {
      Taylor2 x;
      x.a = Jet1(value);
      x.a.v[0] = first * w;
      x.v[0] = Jet1(first * w);
      x.v[0].v[0] = second * w * w;
      return x;
    };
    cos_tau[i] = make(c[i], -s[i], -c[i]);
    sin_tau[i] = make(s[i], c[i], -s[i]);
  }
  const CarrierConfiguration<Taylor2> c_tau = CarrierConfigurationFromTrig<Taylor2>(
      geometry, cos_tau[0], sin_tau[0], cos_tau[1], sin_tau[1], cos_tau[2], sin_tau[2], points);

  CarrierKinematics k;
  FillBody(c_jet.R_0_1, c_tau.R_0_1, frame, &k.body1);
  FillBody(c_jet.R_0_2, c_tau.R_0_2, frame, &k.body2);
  FillPoint(c_jet.p_AG1_0, c_tau.p_AG1_0, q_dot, frame, &k.G1);
  FillPoint(c_jet.p_AC_0, c_tau.p_AC_0, q_dot, frame, &k.C);
  FillPoint(c_jet.p_AG2_0, c_tau.p_AG2_0, q_dot, frame, &k.G2);
  // Positions of H and P always (event functions, guide-ring depth, joint forces).
  auto position_only = [&](const Eigen::Vector3d& p_C_2, PointKinematics* point) {
    point->p_0 = k.C.p_0 + k.body2.R_0_i * p_C_2;
  };
  if (points.hanger_head_H) FillPoint(c_jet.p_AH_0, c_tau.p_AH_0, q_dot, frame, &k.H); else position_only(geometry.p_CH_2, &k.H);
  if (points.hanger_arm_P) FillPoint(c_jet.p_AP_0, c_tau.p_AP_0, q_dot, frame, &k.P); else position_only(geometry.p_CP_2, &k.P);
  return k;
}

}  // namespace simchair
