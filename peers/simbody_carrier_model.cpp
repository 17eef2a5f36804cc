#include "peers/simbody_carrier_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <stdexcept>

#include "core/error.h"
#include "peers/simbody/simbody_carrier_engine.h"

namespace simchair::peers {

namespace {

// Where K0 is (the peer's own prescribed motion): heading psi, A in W, travel s.
struct FramePlace {
  double psi_rad = 0.0;
  Eigen::Vector2d A_W = Eigen::Vector2d::Zero();
  double s_m = 0.0;
};

// (r, z) of a point p_AX_0 (K0 axes, from A) about the wheel axis (W's Z
// axis), and the outward horizontal unit vector there in K0 axes: written in W
// here, independently of dynamics/wheel_radial_position.
std::pair<Eigen::Vector2d, Eigen::Vector3d> RadialPlace(const FramePlace& k0, const Eigen::Vector3d& p_AX_0) {
  const double c = std::cos(k0.psi_rad), sn = std::sin(k0.psi_rad);
  const Eigen::Vector2d X_W = k0.A_W + Eigen::Vector2d(c * p_AX_0.x() - sn * p_AX_0.y(), sn * p_AX_0.x() + c * p_AX_0.y());
  const double r = X_W.norm();
  const Eigen::Vector2d e_W = X_W / r;
  return {Eigen::Vector2d(r, p_AX_0.z()), Eigen::Vector3d(c * e_W.x() + sn * e_W.y(), -sn * e_W.x() + c * e_W.y(), 0.0)};
}

// The applied loads of docs/dynamics.md "Forces" from the same tables and
// parameters as simchair's CarrierForceModel, written again here on the
// positions Simbody computes (K0 axes, A the origin).
engine::Loads CarrierLoadsAt(const CarrierForceModel& f, bool on_wheel, const FramePlace& k0,
                             const engine::LoadState& s) {
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitY(), z0 = Eigen::Vector3d::UnitZ();
  const CarrierRestraints& r = f.restraints;
  const double phi = s.q(0), beta = s.q(1), phi_dot = s.q_dot(0), beta_dot = s.q_dot(1);
  engine::Loads loads;
  if (!on_wheel) {
    // Straights: the rope's torsion restraint about z1, phi free.
    loads.M_1_0 =
        (-r.rope_torsion_stiffness_Nm_per_rad * beta - r.rope_torsion_damping_Nms_per_rad * beta_dot) * s.z1_0;
    return loads;
  }
  // Liner: table moment about +y0 and swing damping; torsion spring and damper about z1.
  const double liner = f.liner ? f.liner->Value(phi) : 0.0;
  loads.M_1_0 = (liner - r.swing_damping_Nms_per_rad * phi_dot) * y0 +
                (-r.torsion_stiffness_Nm_per_rad * beta - r.torsion_damping_Nms_per_rad * beta_dot) * s.z1_0;
  // Hold-down insert (a cone about the wheel axis): depth n . (S - (r, z)) minus
  // the lead-in's retraction; the insert's force along n at H.
  if (f.hold_down) {
    const HoldDownInsert& ins = f.hold_down_insert;
    const auto [rz, e_r] = RadialPlace(k0, s.p_AH_0);
    const Eigen::Vector2d n(-std::cos(ins.normal_rad), -std::sin(ins.normal_rad));
    double retraction = 0.0;
    if (ins.lead_in_rad > 0.0) {
      const double u = std::clamp((k0.s_m - ins.entry_s_m) / ins.rope_radius_m / ins.lead_in_rad, 0.0, 1.0);
      retraction = ins.clearance_m * (1.0 - u * u * u * (10.0 - 15.0 * u + 6.0 * u * u));
    }
    const double depth = n.dot(ins.point_rz - rz) - retraction;
    if (depth > 0.0) loads.F_H_0 = f.hold_down->Value(depth) * (n.x() * e_r + n.y() * z0);
  }
  // Guide-ring cushion (a torus): offset o = z - z_tube, depth sqrt(reach^2 - o^2) - (r - r_tube).
  if (f.guide_ring) {
    const GuideRingCushion& g = f.guide_ring_cushion;
    const auto [rz, e_r] = RadialPlace(k0, s.p_AP_0);
    const double o = rz.y() - g.tube_rz.y();
    const double depth = (std::abs(o) < g.reach_m ? std::sqrt(g.reach_m * g.reach_m - o * o) : 0.0) -
                         (rz.x() - g.tube_rz.x());
    if (depth > 0.0) {
      const CushionForceTable::Force F = f.guide_ring->At(o, depth);
      loads.F_P_0 = F.F_h_N * e_r + F.F_v_N * z0;
    }
  }
  return loads;
}

}  // namespace

SimbodyPassage SimulatePassageWithSimbody(const CarrierModel& model, const RopePathParameters& path,
                                          const Eigen::Vector3d& q0, const Eigen::Vector3d& q_dot0,
                                          const SimbodyPassageSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  if (!(settings.accuracy > 0.0) || !(settings.output_interval_s > 0.0) || !(settings.max_step_s > 0.0)) {
    throw InputError("Simbody peer: accuracy, output interval and maximum step must be positive");
  }
  const K0PrescribedMotion motion(path);
  const std::vector<MotionSegment>& segments = motion.segments();
  if (segments.empty()) throw InputError("Simbody peer: the path has no length");

  engine::CarrierTree tree;
  tree.grip = {model.mass.grip_mass_kg, model.geometry.p_AG1_1, model.mass.I_G1_1};
  tree.body2 = {model.mass.body2_mass_kg, model.geometry.p_CG2_2, model.mass.I_G2_2};
  tree.p_AC_1 = model.geometry.p_AC_1;
  tree.p_CH_2 = model.geometry.p_CH_2;
  tree.p_CP_2 = model.geometry.p_CP_2;
  tree.gravity_m_per_s2 = model.forces.gravity_m_per_s2;
  std::vector<engine::Segment> engine_segments;
  for (const MotionSegment& s : segments) engine_segments.push_back({s.t_begin_s, s.t_end_s});
  const auto k0 = [&](int i, double t) {
    const PlanarMotion m = motion.At(segments[static_cast<size_t>(i)], t);
    return engine::K0Motion{m.q, m.q_dot, m.q_ddot};
  };
  const auto loads = [&](int i, const engine::LoadState& s) {
    const PlanarMotion m = motion.At(segments[static_cast<size_t>(i)], s.t_s);
    const FramePlace k0{m.q(0), Eigen::Vector2d(m.q(1), m.q(2)), path.wheel.speed_m_per_s * s.t_s};
    return CarrierLoadsAt(model.forces, segments[static_cast<size_t>(i)].on_wheel(), k0, s);
  };

  engine::Result run;
  try {
    const engine::SwitchContinuity at_switch = path.sudden_switch == BullWheelParameters::Switch::kMomentum
                                                   ? engine::SwitchContinuity::kMomenta
                                                   : engine::SwitchContinuity::kRates;
    run = engine::Integrate(tree, engine_segments, k0, loads, q0, q_dot0,
                            {settings.accuracy, settings.output_interval_s, settings.max_step_s, at_switch});
  } catch (const std::runtime_error& e) {
    throw SolverError(std::string("Simbody peer failed: ") + e.what());
  }
  SimbodyPassage result;
  result.samples.reserve(run.samples.size());
  for (const engine::Sample& s : run.samples) {
    result.samples.push_back(
        {s.t_s, segments[static_cast<size_t>(s.segment)].on_wheel(), s.q, s.q_dot, s.C_1, s.MC_1, s.A_1, s.MA_1});
  }
  result.steps = run.steps;
  result.realizations = run.realizations;
  result.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace simchair::peers
