// The Simbody side of the peer (peers/simbody_carrier_model.h): the multibody
// tree W -> K0 -> grip -> body 2, its integration segment by segment and the
// joint reactions. Simbody 3.7's headers do not compile as C++20 (their index
// types' comparisons become ambiguous under C++20's reversed operator==), so
// this one translation unit is C++17 and this header is all the rest sees:
// plain data and two callbacks, no Simbody type, nothing of simchair.
//
// The tree (frames as docs/conventions.md):
//   K0 on the ground W (the wheel frame) through a planar mobilizer, q =
//      (psi about Z, X_A, Y_A), prescribed at position level by `motion`;
//   grip (body 1, origin A) on K0 through a universal joint whose frames are
//      turned by the cyclic permutation x->y, y->z, z->x, so that Simbody's
//      Rx(q0) Ry(q1) becomes R_0_1 = Ry(phi) Rz(beta);
//   body 2 (origin C) on the grip through a pin at p_AC_1 whose frames are
//      turned the same way, so that Simbody's Rz(q) becomes R_1_2 = Rx(chi).
// Gravity is Simbody's (-Z). The other loads come from `loads`, evaluated on
// the positions Simbody computes, and are applied as a body torque on the grip
// and point forces at H and P on body 2 (never as mobility forces: Simbody's
// reactions include applied mobility forces, the joint forces of the paper's
// Eqs. 5-7 do not).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <vector>

namespace simchair::peers::engine {

struct RigidBody {
  double mass_kg = 0.0;
  Eigen::Vector3d p_OG = Eigen::Vector3d::Zero();  // centre of mass from the body origin, body axes
  Eigen::Matrix3d I_G = Eigen::Matrix3d::Zero();   // about the centre of mass, body axes
};

struct CarrierTree {
  RigidBody grip, body2;                             // origins A and C
  Eigen::Vector3d p_AC_1 = Eigen::Vector3d::Zero();  // hanger pin C on the grip
  Eigen::Vector3d p_CH_2 = Eigen::Vector3d::Zero();  // hold-down contact point H on body 2
  Eigen::Vector3d p_CP_2 = Eigen::Vector3d::Zero();  // guide-ring contact point P on body 2
  double gravity_m_per_s2 = 9.81;
};

// K0's planar mobilizer: q = (psi, X_A, Y_A) and its time derivatives.
struct K0Motion {
  Eigen::Vector3d q = Eigen::Vector3d::Zero(), q_dot = Eigen::Vector3d::Zero(), q_ddot = Eigen::Vector3d::Zero();
};

// What the loads depend on, from Simbody's state (vectors in K0 axes).
struct LoadState {
  double t_s = 0.0;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // phi, beta, chi
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d z1_0 = Eigen::Vector3d::Zero();    // the grip's z axis
  Eigen::Vector3d p_AH_0 = Eigen::Vector3d::Zero();  // A -> H
  Eigen::Vector3d p_AP_0 = Eigen::Vector3d::Zero();  // A -> P
};

// Applied loads, K0 axes: a couple on the grip, forces on body 2 at H and P.
struct Loads {
  Eigen::Vector3d M_1_0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d F_H_0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d F_P_0 = Eigen::Vector3d::Zero();
};

struct Segment {
  double t_begin_s = 0.0, t_end_s = 0.0;
};

// What stays continuous where K0's prescribed velocity jumps (a sudden
// switch of Omega, transition length 0): the free mobilizers' rates (the
// paper's convention) or their generalized momenta dT/du_f (kinetic energy in
// the ground frame; issue 13's "momentum": M_ff du_f = -M_fp du_p at fixed q,
// the limit of a finite transition).
enum class SwitchContinuity { kRates, kMomenta };

struct Settings {
  double accuracy = 1e-9;
  double output_interval_s = 5e-3;
  double max_step_s = 5e-3;
  SwitchContinuity at_switch = SwitchContinuity::kRates;
};

struct Sample {
  double t_s = 0.0;
  int segment = 0;
  Eigen::Vector3d q = Eigen::Vector3d::Zero(), q_dot = Eigen::Vector3d::Zero();
  // Mobilizer reactions (parent on child at the child's mobilizer frame
  // origin), body-1 axes: the pin's at C, the universal joint's at A.
  Eigen::Vector3d C_1 = Eigen::Vector3d::Zero(), MC_1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d A_1 = Eigen::Vector3d::Zero(), MA_1 = Eigen::Vector3d::Zero();
};

struct Result {
  std::vector<Sample> samples;  // at k * output_interval_s; a sample on a breakpoint belongs to the earlier segment
  long steps = 0;
  long realizations = 0;
};

// Runge-Kutta-Merson (Simbody's default explicit integrator, error
// controlled), restarted at every segment boundary with the free mobilizers'
// q and u (= q' for both the universal joint and the pin) carried over (or
// their momenta, settings.at_switch) and K0's q, q' prescribed from the new
// segment's formulas. Throws
// std::runtime_error with Simbody's message when it fails.
Result Integrate(const CarrierTree& tree, const std::vector<Segment>& segments,
                 const std::function<K0Motion(int segment, double t)>& motion,
                 const std::function<Loads(int segment, const LoadState&)>& loads, const Eigen::Vector3d& q0,
                 const Eigen::Vector3d& q_dot0, const Settings& settings);

}  // namespace simchair::peers::engine
