// 3-D contact of the insert segment's free surface with the rigid head
// (rigid_head.h) and the steel beside it: the 2-D contact of
// frictional_contact.h on surfaces (paper: "3-D friction contact", Fig. 8).
// Integrated at 4 x 3 Gauss points of each 8-node quad face of the
// reference surface, 4 along the section's edge (the 2-D contact's rule, so
// that a z-invariant state gives the 2-D forces to round-off) and 3 along
// the sweep: points against an analytic surface (the corner nodes of a
// serendipity quad carry negative consistent areas, so lumping to the nodes
// would pull them). Each point has its own history:
//   gap       g = phi(x)                              (< 0: penetration)
//   pressure  p = < lambda - eps_N g >, softplus-smoothed  (lambda: AL multiplier)
//   slip      dg = x - (c + R_Z(theta - theta_n)(x_n - c_n)),  dg_T = (I - n n^T) dg
//             (the head's surface point that was at x_n; (x - x_n) - (c - c_n) for a head that only translates)
//   trial     tau* = (I - n n^T) tau_n - eps_T dg_T        (a vector in the tangent plane)
//   stick     |tau*| <= mu p: tau = tau*;   slip: tau = mu p tau* / |tau*|
// Traction on the rubber q = p n + tau; force on the head minus its integral.
// The tangent is the exact derivative (ceres::Jet over the face's 24 DOFs).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "fe/frictional_contact.h"
#include "fe/rigid_head.h"

namespace simchair {

inline constexpr int kSurfacePointsPerFace = 12;

struct SurfacePoint {
  std::array<int, 8> nodes;                    // the face's: corners 0-3, mid-sides 01 12 23 30
  std::array<double, 8> N;                     // its shape functions at the point
  double weight = 0.0;                         // reference area
  // History of the last converged state:
  double multiplier_Pa = 0.0;
  Eigen::Vector3d tangential_traction_Pa = Eigen::Vector3d::Zero();   // tau_n
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();               // x_n
  Eigen::Vector3d head_centre_m = Eigen::Vector3d::Zero();            // c_n
  double head_angle_rad = 0.0;                                        // theta_n (HeadPose)
  bool slipping = false;
};

struct SurfacePointState {
  double gap_m = 0.0;
  double pressure_Pa = 0.0;
  Eigen::Vector3d tangential_traction_Pa = Eigen::Vector3d::Zero();
  bool slipping = false;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d traction_Pa = Eigen::Vector3d::Zero();   // on the rubber
};

// The serendipity quad's shape functions at (r, s) in [-1, 1]^2.
void Quad8ShapeFunctions(double r, double s, std::array<double, 8>* N, std::array<std::array<double, 2>, 8>* dN);

// Gauss points of the 8-node faces (nodes into nodes_m), history at the reference state.
std::vector<SurfacePoint> MakeSurfacePoints(const std::vector<std::array<int, 8>>& faces,
                                            const std::vector<Eigen::Vector3d>& nodes_m,
                                            const Eigen::Vector3d& head_centre_m);

template <typename T>
Eigen::Matrix<T, 3, 1> SurfaceTraction(const SurfacePoint& sp, const RigidHead& head, const HeadPose& pose,
                                       const ContactParameters& par, const Eigen::Matrix<T, 3, 1>& x,
                                       SurfacePointState* state) {
  using std::exp;
  using std::log;
  using std::sqrt;
  Eigen::Matrix<T, 3, 1> n;
  const Eigen::Vector3d& centre = pose.centre_m;
  const T g = head.SignedDistance(x, centre, &n);
  const T p_lin = T(sp.multiplier_Pa) - T(par.normal_penalty_Pa_per_m) * g;
  T p = T(0.0);   // softplus of width w, as frictional_contact.h's ContactTraction
  const double w = par.smoothing_Pa;
  if (w <= 0.0) {
    p = p_lin > T(0.0) ? p_lin : T(0.0);
  } else {
    const T z = p_lin / T(w);
    if (z > T(40.0)) p = p_lin;
    else if (z > T(-40.0)) p = T(w) * log(T(1.0) + exp(z));
  }
  Eigen::Matrix<T, 3, 1> tau = Eigen::Matrix<T, 3, 1>::Zero();
  bool slipping = false;
  if (p > T(0.0) && par.friction > 0.0) {
    Eigen::Matrix<T, 3, 1> dg = (x - sp.position_m.cast<T>()) - (centre - sp.head_centre_m).cast<T>();
    if (pose.angle_rad != sp.head_angle_rad) {   // the turn carries the surface point: (R - I)(x_n - c_n)
      const Eigen::Vector3d d_n = sp.position_m - sp.head_centre_m;
      dg -= (Eigen::AngleAxisd(pose.angle_rad - sp.head_angle_rad, Eigen::Vector3d::UnitZ()) * d_n - d_n).cast<T>();
    }
    const Eigen::Matrix<T, 3, 1> tau_n = sp.tangential_traction_Pa.cast<T>();
    const Eigen::Matrix<T, 3, 1> trial =
        (tau_n - n * n.dot(tau_n)) - T(par.tangential_penalty_Pa_per_m) * (dg - n * n.dot(dg));
    const T norm2 = trial.squaredNorm(), limit = T(par.friction) * p;
    if (norm2 <= limit * limit) {
      tau = trial;
    } else {
      tau = (limit / sqrt(norm2)) * trial;
      slipping = true;
    }
  }
  const Eigen::Matrix<T, 3, 1> q = p * n + tau;
  if (state) {
    state->gap_m = ScalarValue(g);
    state->pressure_Pa = ScalarValue(p);
    for (int i = 0; i < 3; ++i) {
      state->tangential_traction_Pa(i) = ScalarValue(tau(i));
      state->position_m(i) = ScalarValue(x(i));
      state->traction_Pa(i) = ScalarValue(q(i));
    }
    state->slipping = slipping;
  }
  return q;
}

// One point's residual -w N_a q (internal minus external) over the face's
// 24 DOFs and its tangent. x_face: the face nodes' current positions (rows).
void SurfacePointResidualAndTangent(const SurfacePoint& sp, const RigidHead& head, const HeadPose& pose,
                                    const ContactParameters& par, const Eigen::Matrix<double, 8, 3>& x_face,
                                    Eigen::Matrix<double, 24, 1>* r, Eigen::Matrix<double, 24, 24>* K,
                                    SurfacePointState* state);

}  // namespace simchair
