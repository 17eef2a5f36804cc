#include "peers/simbody_carrier_model.h"

#include <chrono>
#include <stdexcept>

#include "core/error.h"
#include "peers/simbody/simbody_carrier_engine.h"

namespace simchair::peers {

namespace {

// The applied loads of docs/dynamics.md "Forces" from the same tables and
// parameters as simchair's CarrierForceModel, written again here on the
// positions Simbody computes (K0 axes, A the origin).
engine::Loads CarrierLoadsAt(const CarrierForceModel& f, bool on_wheel, const engine::LoadState& s) {
  const Eigen::Vector3d x0 = Eigen::Vector3d::UnitX(), y0 = Eigen::Vector3d::UnitY(), z0 = Eigen::Vector3d::UnitZ();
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
  // Hold-down ring below its contact angle: the table's moment M about y0 as
  // the force M (y0 x r) / |r|^2 at H, r = A->H normal to y0.
  if (f.hold_down && phi < f.hold_down_contact_angle_rad) {
    const Eigen::Vector3d r_perp = s.p_AH_0 - s.p_AH_0.dot(y0) * y0;
    loads.F_H_0 = f.hold_down->Value(phi) * y0.cross(r_perp) / r_perp.squaredNorm();
  }
  // Guide ring: P's depth behind the unloaded cushion plane x0 = surface_x.
  const double depth = f.guide_ring_surface_x_m - s.p_AP_0.x();
  if (f.guide_ring_h && depth > 0.0) {
    const double f_v = f.guide_ring_v ? f.guide_ring_v->Value(depth) : 0.0;
    loads.F_P_0 = f.guide_ring_h->Value(depth) * x0 + f_v * z0;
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
    return CarrierLoadsAt(model.forces, segments[static_cast<size_t>(i)].on_wheel(), s);
  };

  engine::Result run;
  try {
    const engine::SwitchContinuity at_switch = path.sudden_switch == SuddenSwitch::kMomentum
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
