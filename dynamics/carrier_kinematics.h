// Kinematics of the two-body carrier relative to the accompanying frame K0
// (paper Figs. 3, 17), written once and templated on the scalar, so that the
// global Jacobians and the local accelerations of Eqs. (5)-(7) come from
// automatic differentiation (ceres::Jet) instead of a hand derivation.
//
// Coordinates q = (phi, beta, chi) (docs/conventions.md, binding):
//   R_0_1 = Ry(phi) Rz(beta)   body 1 (grip, origin A) relative to K0,
//   R_0_2 = R_0_1 Rx(chi)      body 2 (hanger arm + chair + payload, origin C,
//                              pin axis x1 through C).
// Every vector here is in K0 axes and measured from A.
//
// For a point P of a body with p_AP_0(q):
//   J_P = d p_AP_0 / dq                      (Jet<double, 3>)
//   a*_rel = d^2/dtau^2 p_AP_0(q + q' tau)   (nested Jet: the part of the
//                                             relative acceleration without q'')
// and the inertial acceleration, K0 turning with w_0 and A accelerating with a_A,
//   a_P = J_P q'' + a*_P,
//   a*_P = a_A + alpha_0 x p + w_0 x (w_0 x p) + 2 w_0 x (J_P q') + a*_rel.
// For a body with R_0_i(q): J_R (columns vee(dR/dq_k R^T)), the relative angular
// velocity J_R q', and the local angular acceleration from the skew part of
// R'' R^T, giving w_i = w_0 + J_R q' and
//   alpha_i = J_R q'' + alpha*_i,  alpha*_i = alpha_0 + alpha*_rel + w_0 x (J_R q').
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "dynamics/bull_wheel_path.h"

namespace simchair {

// The body points the model needs, at all angles zero (body axes = K0 axes).
struct CarrierGeometry {
  Eigen::Vector3d p_AG1_1 = Eigen::Vector3d::Zero();  // grip centre of mass
  Eigen::Vector3d p_AC_1 = Eigen::Vector3d::Zero();   // hanger pin C (pin axis x1)
  Eigen::Vector3d p_AS_1 = Eigen::Vector3d::Zero();   // centre of cross-section A-A
  Eigen::Vector3d p_CG2_2 = Eigen::Vector3d::Zero();  // body-2 centre of mass
  Eigen::Vector3d p_CH_2 = Eigen::Vector3d::Zero();   // hanger head's contact point with the hold-down ring
  Eigen::Vector3d p_CP_2 = Eigen::Vector3d::Zero();   // hanger arm's contact point with the guide ring
};

// The points of body 2 a contact element (contact_element.h) pushes.
enum class CarrierContactPoint { kHangerHead /* H */, kHangerArm /* P */ };

// Which of the contact points H and P get their full motion (Jacobian,
// velocity, a*); the others their position only (no force acts there, and
// the AD passes are ~1/4 cheaper without them).
struct ContactPointMotion {
  bool hanger_head_H = true;
  bool hanger_arm_P = true;
  static constexpr ContactPointMotion Full() { return {true, true}; }
  static constexpr ContactPointMotion PositionsOnly() { return {false, false}; }
  bool& At(CarrierContactPoint point) { return point == CarrierContactPoint::kHangerHead ? hanger_head_H : hanger_arm_P; }
};

template <typename T>
using Vector3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3T = Eigen::Matrix<T, 3, 3>;

template <typename T>
struct CarrierConfiguration {
  Matrix3T<T> R_0_1, R_0_2;
  Vector3T<T> p_AG1_0, p_AC_0, p_AG2_0, p_AH_0, p_AP_0;
};

// A constant of scalar type T (double, Jet, or a Jet of Jets).
template <typename T>
struct ScalarConstant {
  static T Of(double x) { return T(x); }
};
template <typename U, int N>
struct ScalarConstant<ceres::Jet<U, N>> {
  static ceres::Jet<U, N> Of(double x) { return ceres::Jet<U, N>(ScalarConstant<U>::Of(x)); }
};

// R p for a constant vector p: columns scaled by doubles (cheaper than Jet
// products, and free of Eigen's product kernels, which construct Scalar(0)
// from an int that a Jet of Jets does not accept).
template <typename T>
struct InnerScalar {
  using type = T;
};
template <typename U, int N>
struct InnerScalar<ceres::Jet<U, N>> {
  using type = U;  // a Jet multiplies by its own value type (a Jet of Jets by a Jet)
};

template <typename T>
Vector3T<T> RotateConstant(const Matrix3T<T>& R, const Eigen::Vector3d& p) {
  using S = typename InnerScalar<T>::type;
  const S px = ScalarConstant<S>::Of(p.x()), py = ScalarConstant<S>::Of(p.y()), pz = ScalarConstant<S>::Of(p.z());
  Vector3T<T> r;
  for (int i = 0; i < 3; ++i) r(i) = R(i, 0) * px + R(i, 1) * py + R(i, 2) * pz;
  return r;
}

// The one place where the carrier's geometry is written down:
//   R_0_1 = Ry(phi) Rz(beta), R_0_2 = R_0_1 Rx(chi) (docs/conventions.md),
// multiplied out by hand (the zeros of the elementary rotations skipped).
// From the cosines and sines of (phi, beta, chi), so that the AD passes can
// build their trigonometric Jets from one sincos per angle.
// The contact points H and P may be skipped (left zero) where no ring acts.
template <typename T>
CarrierConfiguration<T> CarrierConfigurationFromTrig(const CarrierGeometry& geometry, const T& cp, const T& sp,
                                                     const T& cb, const T& sb, const T& cc, const T& sc,
                                                     ContactPointMotion points = ContactPointMotion::Full()) {
  CarrierConfiguration<T> c;
  // Ry(phi) = [cp 0 sp; 0 1 0; -sp 0 cp], Rz(beta) = [cb -sb 0; sb cb 0; 0 0 1].
  c.R_0_1(0, 0) = cp * cb;
  c.R_0_1(0, 1) = -(cp * sb);
  c.R_0_1(0, 2) = sp;
  c.R_0_1(1, 0) = sb;
  c.R_0_1(1, 1) = cb;
  c.R_0_1(1, 2) = ScalarConstant<T>::Of(0.0);
  c.R_0_1(2, 0) = -(sp * cb);
  c.R_0_1(2, 1) = sp * sb;
  c.R_0_1(2, 2) = cp;
  // R_0_2 = R_0_1 Rx(chi): x2 = x1, y2 = cc y1 + sc z1, z2 = -sc y1 + cc z1.
  for (int i = 0; i < 3; ++i) {
    c.R_0_2(i, 0) = c.R_0_1(i, 0);
    c.R_0_2(i, 1) = cc * c.R_0_1(i, 1) + sc * c.R_0_1(i, 2);
    c.R_0_2(i, 2) = cc * c.R_0_1(i, 2) - sc * c.R_0_1(i, 1);
  }
  c.p_AG1_0 = RotateConstant<T>(c.R_0_1, geometry.p_AG1_1);
  c.p_AC_0 = RotateConstant<T>(c.R_0_1, geometry.p_AC_1);
  c.p_AG2_0 = c.p_AC_0 + RotateConstant<T>(c.R_0_2, geometry.p_CG2_2);
  const T zero = ScalarConstant<T>::Of(0.0);
  c.p_AH_0 = points.hanger_head_H ? Vector3T<T>(c.p_AC_0 + RotateConstant<T>(c.R_0_2, geometry.p_CH_2)) : Vector3T<T>(zero, zero, zero);
  c.p_AP_0 = points.hanger_arm_P ? Vector3T<T>(c.p_AC_0 + RotateConstant<T>(c.R_0_2, geometry.p_CP_2)) : Vector3T<T>(zero, zero, zero);
  return c;
}

template <typename T>
CarrierConfiguration<T> CarrierConfigurationAt(const CarrierGeometry& geometry, const T& phi, const T& beta,
                                               const T& chi) {
  using std::cos;
  using std::sin;
  return CarrierConfigurationFromTrig<T>(geometry, cos(phi), sin(phi), cos(beta), sin(beta), cos(chi), sin(chi));
}

// Inertial motion of a body point; p from A, all in K0 axes.
struct PointKinematics {
  Eigen::Vector3d p_0 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d J_0 = Eigen::Matrix3d::Zero();      // dp/dq = d v / d q'
  Eigen::Vector3d v_0 = Eigen::Vector3d::Zero();      // inertial velocity
  Eigen::Vector3d a_star_0 = Eigen::Vector3d::Zero(); // inertial acceleration at q'' = 0
};

struct BodyKinematics {
  Eigen::Matrix3d R_0_i = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d J_0 = Eigen::Matrix3d::Zero();          // d w / d q'
  Eigen::Vector3d w_0 = Eigen::Vector3d::Zero();          // inertial angular velocity
  Eigen::Vector3d alpha_star_0 = Eigen::Vector3d::Zero(); // inertial angular acceleration at q'' = 0
};

struct CarrierKinematics {
  BodyKinematics body1, body2;
  PointKinematics G1, C, G2, H, P;
};

// Evaluates the configuration with Jets: Jacobians, velocities, local accelerations.
// The contact points H and P get their full kinematics only when asked (a
// ring acts there); otherwise only their positions (J, v, a* zero).
CarrierKinematics EvaluateCarrierKinematics(const CarrierGeometry& geometry, const Eigen::Vector3d& q,
                                            const Eigen::Vector3d& q_dot, const AccompanyingFrameState& frame,
                                            ContactPointMotion points = ContactPointMotion::Full());

// Positions only (double), for event functions and plots.
CarrierConfiguration<double> CarrierConfigurationAt(const CarrierGeometry& geometry, const Eigen::Vector3d& q);

// vee of the skew-symmetric part of a 3x3 matrix.
inline Eigen::Vector3d VeeOfSkewPart(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

}  // namespace simchair
