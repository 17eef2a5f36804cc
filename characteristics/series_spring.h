// The guide ring as "a series connection between two springs" (paper Fig. 10):
// the steel ring with stiffness matrix k1 (2x2 in the ring's radial-vertical
// plane at the load point, from the 3-D beam model, Figs. 11-12) in series
// with the nonlinear rubber cushion (Fig. 13).
//
// Coordinates (r, z): r radial, positive outward (away from the wheel axis),
// z vertical, positive up. The hanger arm swings inside and meets the cushion
// moving inward; its displacement into the unloaded cushion surface is the arm
// depth D >= 0, along the approach direction -r (approach offset 0). The
// cushion pushes the arm with F(d) = (F_h(d), F_v(d)) at rubber depth d, its
// direction that of the table's angle alpha from the vertical
// (F_h = F_res sin alpha, F_v = F_res cos alpha). The ring carries -F and moves
// by u = k1^-1 (-F); the rubber is compressed by what the ring does not take
// up along the approach, d = D + u_r. So the arm's displacement is
//   D (-e_r) = k1^-1 F ... + u_rubber(F), i.e. in terms of u:
//   R(u) = k1 u + F(D + u_r) = 0,   dR/du = k1 + F'(d) e_r^T,
// solved by Newton with backtracking. The vertical relative movement of arm
// and ring (-u_z) is taken as sliding that does not change the cushion's
// force (the cushion table is for offset 0); it is reported, not fed back.
//
// Closed forms that the tests use: a linear rubber (k2, horizontal) on a
// diagonal k1 gives 1/k = 1/k1_rr + 1/k2; a coupled k1 gives the radial
// compliance (k1^-1)_rr = k_zz / det k1 > 1/k_rr; a rigid ring gives the rubber
// curve. Every solution is also reachable explicitly from the rubber depth:
// u = -k1^-1 F(d), D = d - u_r (AtRubberDepth).
//
// On the steel (issue 26, docs/characteristics.md "Where the steel takes
// over"): past the cushion's deepest computed depth d_e the rubber left
// between arm and tube cannot be squeezed further (it does not go to zero
// thickness); it is taken as locked, so the force keeps the end direction e
// and rises with the ring alone:
//   F = F(d_e) + s e,  D = d_e + (k1^-1 F)_r  =>  dF/dD = e / (k1^-1 e)_r,
// i.e. k1 alone along the approach (for e = e_r: 1 / (k1^-1)_rr, the ring's
// radial stiffness with its vertical free). Only a spring made
// WithSteelPastRubber() continues there; the others refuse such depths.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/interpolation.h"

namespace simchair {

// Force of the cushion on the arm against rubber depth, from a table whose
// direction comes from alpha; zero for d <= 0, continued with the end slope
// beyond the table (only Newton iterates go there; solutions are checked).
class CushionCharacteristic {
 public:
  // depth_m strictly increasing, >= 0; F_res_N >= 0; alpha_rad from the vertical.
  // A table that does not start at depth 0 gets the unloaded point (0, 0) added.
  CushionCharacteristic(const Eigen::VectorXd& depth_m, const Eigen::VectorXd& F_res_N,
                        const Eigen::VectorXd& alpha_rad, std::string name);
  Eigen::Vector2d Force(double depth_m) const;  // (F_h, F_v) on the arm, N
  Eigen::Vector2d Slope(double depth_m) const;  // dF/dd, N/m
  double max_depth_m() const { return F_h_.x_max(); }
  const std::string& name() const { return F_h_.name(); }

 private:
  TabulatedCurve F_h_, F_v_;
};

struct SeriesSpringOptions {
  int max_iterations = 50;
  double force_tolerance_N = 1e-9;        // plus 1e-12 of |F|
  double displacement_tolerance_m = 1e-15;
};

class SeriesSpring {
 public:
  // k1 = [k_rr k_rz; k_zr k_zz] in N/m: force on the ring = k1 * its displacement.
  SeriesSpring(const Eigen::Matrix2d& k1_N_per_m, CushionCharacteristic cushion);
  // The steel taken as rigid: the effective characteristic is the cushion's.
  static SeriesSpring WithRigidRing(CushionCharacteristic cushion);

  struct Solution {
    double arm_depth_m = 0.0;
    double rubber_depth_m = 0.0;
    Eigen::Vector2d u_ring_m = Eigen::Vector2d::Zero();  // ring displacement (r, z)
    Eigen::Vector2d F_arm_N = Eigen::Vector2d::Zero();   // (F_h, F_v) on the arm
    int iterations = 0;
    bool on_steel = false;  // past the rubber's deepest computed depth (locked rubber, k1 alone)
    double F_res_N() const { return F_arm_N.norm(); }
    double alpha_rad() const;  // angle of F from the vertical, atan2(F_h, F_v)
  };

  Eigen::Vector2d Residual(double arm_depth_m, const Eigen::Vector2d& u_ring_m) const;
  Eigen::Matrix2d Jacobian(double arm_depth_m, const Eigen::Vector2d& u_ring_m) const;

  // Newton on R(u) = 0 from `u_start`; SolverError when it does not converge,
  // InputError when the arm depth needs more rubber depth than the table has.
  Solution Solve(double arm_depth_m, const Eigen::Vector2d& u_start = Eigen::Vector2d::Zero(),
                 const SeriesSpringOptions& options = {}) const;
  // The explicit solution at a given rubber depth.
  Solution AtRubberDepth(double rubber_depth_m) const;
  // Largest arm depth the cushion table covers (where the steel takes over).
  double max_arm_depth_m() const { return AtRubberDepth(cushion_.max_depth_m()).arm_depth_m; }

  // The same spring continued on the steel past the rubber (see the header
  // comment); InputError for a rigid ring (no steel stiffness to continue with).
  SeriesSpring WithSteelPastRubber() const;
  bool steel_past_rubber() const { return steel_past_rubber_; }
  // The explicit solution at an arm depth past max_arm_depth_m(), on the steel.
  Solution OnSteel(double arm_depth_m) const;
  // dF/dD of the solution at arm depth D (N/m, (F_h, F_v)): implicit
  // differentiation of R(u; D) = 0 on the rubber, e / (k1^-1 e)_r on the steel.
  Eigen::Vector2d ArmStiffness(const Solution& s) const;

  const CushionCharacteristic& cushion() const { return cushion_; }
  bool rigid_ring() const { return !k1_.has_value(); }

 private:
  SeriesSpring(std::optional<Eigen::Matrix2d> k1, CushionCharacteristic cushion);
  std::optional<Eigen::Matrix2d> k1_;
  Eigen::Matrix2d compliance_ = Eigen::Matrix2d::Zero();  // k1^-1 (zero when rigid)
  CushionCharacteristic cushion_;
  bool steel_past_rubber_ = false;
};

}  // namespace simchair
