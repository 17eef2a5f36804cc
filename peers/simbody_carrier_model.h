// The carrier passing around the bull wheel built a second time, in Simbody
// 3.7, as the outside peer of simchair's own equations of motion (paper
// "Equations of Motion", Eqs. 3-4) and joint forces (Eqs. 5-7), as CalculiX is
// the peer of the FE stages. Linked by tests only (tests/peers/), never by the
// product libraries; Simbody does not appear in this header.
//
// The multibody tree (frames and names as docs/conventions.md):
//   ground = the wheel frame W;
//   K0  on W  through a planar mobilizer (rotation psi about Z, A in the XY
//       plane) whose motion is prescribed (peers/k0_prescribed_motion.h);
//   grip (body 1, origin A) on K0 through a universal joint, its frames turned
//       so that R_0_1 = Ry(phi) Rz(beta) (Simbody's Rx(q0) Ry(q1) conjugated
//       by the cyclic permutation x->y, y->z, z->x);
//   body 2 (hanger arm + chair + payload, origin C) on the grip through a pin
//       about x1 at C (p_AC_1), R_1_2 = Rx(chi).
// Masses and inertias are simchair's CarrierModel's (BuildCarrierModel).
// Gravity is Simbody's. The liner (table moment about y0, swing damping), the
// torsion restraint about z1 and the two rings are one Force::Custom that
// evaluates the same SpringCharacteristic tables from Simbody's own body
// positions: body torques and point forces, never mobility forces (Simbody's
// reactions include applied mobility forces, Eqs. 5-7's joint forces do not).
// Contacts are not located as events: the ring forces switch on with the
// sign of the penetration inside the force (continuous, the tables start at
// zero) and the error-controlled integrator resolves the kink by small steps.
//
// Joint forces: calcMobilizerReactionForces gives, per mobilizer, the
// reaction of the parent on the child at the outboard frame's origin, in W;
// the pin's is C and M_C (body 1 on body 2 at C, Eq. 5), the universal's is A
// and M_A (the rope on the grip at A, Eqs. 6-7), turned into body-1 axes.
//
// Simbody itself sits behind peers/simbody/simbody_carrier_engine.h (one
// C++17 translation unit: Simbody 3.7's headers do not compile as C++20);
// this file builds the engine's input from simchair's CarrierModel and the
// peer's own K0 motion.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynamics/carrier_equations_of_motion.h"
#include "peers/k0_prescribed_motion.h"

namespace simchair::peers {

struct SimbodyPassageSettings {
  double accuracy = 1e-9;           // Simbody's (weighted RMS) local error bound
  double output_interval_s = 5e-3;  // samples at k * interval (exactly, no interpolation)
  double max_step_s = 5e-3;
};

struct SimbodyPassageSample {
  double t_s = 0.0;
  bool on_wheel = false;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  // phi, beta, chi
  Eigen::Vector3d q_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d C_1 = Eigen::Vector3d::Zero();  // body 1 on body 2 at C, body-1 axes
  Eigen::Vector3d MC_1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d A_1 = Eigen::Vector3d::Zero();  // rope on grip at A, body-1 axes
  Eigen::Vector3d MA_1 = Eigen::Vector3d::Zero();
};

struct SimbodyPassage {
  std::vector<SimbodyPassageSample> samples;
  long steps = 0;
  long realizations = 0;
  double compute_time_s = 0.0;
};

// Integrates the passage from (q0, q_dot0) at t = 0 with Simbody's
// Runge-Kutta-Merson integrator, one run per motion segment (the free
// mobilizers' q carried across, and their rates, or at a sudden switch their
// generalized momenta: path.sudden_switch). Throws SolverError when Simbody
// fails.
SimbodyPassage SimulatePassageWithSimbody(const CarrierModel& model, const RopePathParameters& path,
                                          const Eigen::Vector3d& q0, const Eigen::Vector3d& q_dot0,
                                          const SimbodyPassageSettings& settings);

}  // namespace simchair::peers
