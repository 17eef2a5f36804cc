// Contact of the rubber surface with a rigid indenter (rigid_indenter.h):
// normal contact by the augmented Lagrangian method, Coulomb friction with
// stick and slip by a penalty-regularised return mapping (paper: "contact with
// friction" of the hold-down ring, Fig. 8, and of the guide ring, Fig. 14).
//
// Integrated at 4 Gauss points per quadratic boundary edge of the reference
// surface (segment-to-analytic-surface), each with its own history:
//   gap       g = phi(x)                          (< 0: penetration)
//   pressure  p = < lambda - eps_N g >            (lambda: AL multiplier, fixed in a solve)
//   slip      dg_T = t . [x - (c + R(theta - theta_n)(x_n - c_n))]
//             (relative to the indenter's surface point that was at x_n in the
//             last converged state: for a translating indenter (x - x_n) - (c - c_n))
//   trial     tau* = tau_n - eps_T dg_T
//   stick     |tau*| <= mu p: tau = tau*;  slip: tau = mu p sign(tau*)
// The traction on the rubber is p n + tau t (t = n rotated by +90 deg) and the
// force on the indenter is minus its integral. Frictionless contact is the
// gradient of a potential (symmetric tangent); slip makes the tangent
// unsymmetric. The tangent is the exact derivative (ceres::Jet over the six
// edge DOFs).
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "fe/large_strain_element.h"
#include "fe/rigid_indenter.h"

namespace simchair {

inline constexpr int kContactPointsPerEdge = 4;

inline double ScalarValue(double v) { return v; }
template <int N>
double ScalarValue(const ceres::Jet<double, N>& v) {
  return v.a;
}

struct ContactParameters {
  double normal_penalty_Pa_per_m = 0.0;       // eps_N
  double tangential_penalty_Pa_per_m = 0.0;   // eps_T
  double friction = 0.0;                      // Coulomb mu
  double smoothing_Pa = 0.0;                  // softplus width of the pressure (0: exact <.>)
};

// One contact Gauss point: reference data and history.
struct ContactPoint {
  std::array<int, 3> nodes;                   // edge nodes (end, mid, end)
  std::array<double, 3> N;                    // edge shape functions at the point
  double weight = 0.0;                        // reference length (2 pi R dS for axisym)
  // History of the last converged state:
  double multiplier_Pa = 0.0;                 // lambda
  double tangential_traction_Pa = 0.0;        // tau_n
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();   // x_n
  Eigen::Vector2d indenter_centre_m = Eigen::Vector2d::Zero();  // c_n
  double indenter_angle_rad = 0.0;                              // theta_n
  bool slipping = false;                      // in the converged state (for output)
};

struct ContactPointState {
  double gap_m = 0.0;
  double pressure_Pa = 0.0;
  double tangential_traction_Pa = 0.0;
  bool slipping = false;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d traction_Pa = Eigen::Vector2d::Zero();  // on the rubber
};

// Gauss points of the edges (nodes into `nodes_m`), history initialised at
// the reference state.
std::vector<ContactPoint> MakeContactPoints(const std::vector<std::array<int, 3>>& edges,
                                            const std::vector<Eigen::Vector2d>& nodes_m,
                                            PlanarKinematics kinematics, const Eigen::Vector2d& indenter_centre_m);

// Traction on the rubber at a point with current position x (templated).
template <typename T>
Eigen::Matrix<T, 2, 1> ContactTraction(const ContactPoint& cp, const RigidIndenter& indenter,
                                       const IndenterPose& pose, const ContactParameters& par,
                                       const Eigen::Matrix<T, 2, 1>& x, ContactPointState* state) {
  using std::abs;
  using std::exp;
  using std::log;
  Eigen::Matrix<T, 2, 1> n;
  const Eigen::Vector2d& centre = pose.centre_m;
  const T g = indenter.SignedDistance(x, centre, &n);
  const T p_lin = T(cp.multiplier_Pa) - T(par.normal_penalty_Pa_per_m) * g;
  // p = <p_lin> smoothed by a softplus of width w (C-infinity, so Newton keeps
  // its quadratic rate when a point enters or leaves contact; with w a 1e-4
  // of the shear modulus the smoothing is invisible in the forces).
  T p = T(0.0);
  const double w = par.smoothing_Pa;
  if (w <= 0.0) {
    p = p_lin > T(0.0) ? p_lin : T(0.0);
  } else {
    const T z = p_lin / T(w);
    if (z > T(40.0)) p = p_lin;
    else if (z > T(-40.0)) p = T(w) * log(T(1.0) + exp(z));
  }
  Eigen::Matrix<T, 2, 1> q = Eigen::Matrix<T, 2, 1>::Zero();
  T tau = T(0.0);
  bool slipping = false;
  if (p > T(0.0)) {
    const Eigen::Matrix<T, 2, 1> t(-n.y(), n.x());
    if (par.friction > 0.0) {
      Eigen::Matrix<T, 2, 1> dg = (x - cp.position_m.cast<T>()) - (centre - cp.indenter_centre_m).cast<T>();
      if (pose.angle_rad != cp.indenter_angle_rad) {   // the turn carries the surface point: (R - I)(x_n - c_n)
        const Eigen::Vector2d d_n = cp.position_m - cp.indenter_centre_m;
        dg -= (Eigen::Rotation2Dd(pose.angle_rad - cp.indenter_angle_rad) * d_n - d_n).cast<T>();
      }
      const T trial = T(cp.tangential_traction_Pa) - T(par.tangential_penalty_Pa_per_m) * t.dot(dg);
      const T limit = T(par.friction) * p;
      if (abs(trial) <= limit) {
        tau = trial;
      } else {
        tau = trial > T(0.0) ? limit : -limit;
        slipping = true;
      }
    }
    q = p * n + tau * t;
  }
  if (state) {
    state->gap_m = ScalarValue(g);
    state->pressure_Pa = ScalarValue(p);
    state->tangential_traction_Pa = ScalarValue(tau);
    state->slipping = slipping;
    state->position_m = Eigen::Vector2d(ScalarValue(x.x()), ScalarValue(x.y()));
    state->traction_Pa = Eigen::Vector2d(ScalarValue(q.x()), ScalarValue(q.y()));
  }
  return q;
}

// Contribution of one point to the residual (internal minus external, so the
// contact force enters with minus sign) and its 6x6 tangent over the edge DOFs.
void ContactPointResidualAndTangent(const ContactPoint& cp, const RigidIndenter& indenter,
                                    const IndenterPose& pose, const ContactParameters& par,
                                    const Eigen::Matrix<double, 3, 2>& x_edge, Eigen::Matrix<double, 6, 1>* r,
                                    Eigen::Matrix<double, 6, 6>* K, ContactPointState* state);

}  // namespace simchair
