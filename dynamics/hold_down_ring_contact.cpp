#include "dynamics/hold_down_ring_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.h"

#include "core/ring_placement.h"
#include "dynamics/wheel_radial_position.h"

namespace simchair {

HoldDownInsert HoldDownInsertFrom(const PassageParameters::HoldDownRing& ring, const BullWheelParameters& wheel) {
  HoldDownInsert insert;
  insert.point_rz = {ring.insert_radius_m, ring.insert_height_m};  // core/ring_placement.h InsertPoint_rz
  insert.normal_rad = ring.insert_normal_rad;
  insert.lead_in_rad = ring.lead_in_angle_rad;
  insert.clearance_m = ring.insert_thickness_m;
  insert.rope_radius_m = wheel.rope_radius_m;
  insert.entry_s_m = wheel.straight_before_m;
  return insert;
}

RingLeadIn LeadInOf(const HoldDownInsert& insert) {
  return {insert.lead_in_rad, insert.clearance_m, insert.rope_radius_m, insert.entry_s_m, insert.speed_m_per_s};
}

double HoldDownDepthRate_m_per_s(const HoldDownInsert& insert, const HoldDownContact& contact,
                                 const Eigen::Vector3d& v_H_0, const AccompanyingFrameState& frame) {
  return -contact.normal_0.dot(v_H_0) - RetractionAt(LeadInOf(insert), frame.s_m).rate_m_per_s;
}

double LeadInRetraction_m(const HoldDownInsert& insert, double wheel_angle_rad) {
  if (!(insert.lead_in_rad > 0.0)) return 0.0;
  const double u = std::clamp(wheel_angle_rad / insert.lead_in_rad, 0.0, 1.0);
  return insert.clearance_m * (1.0 - QuinticSmoothstep(u).h);
}

HoldDownContact HoldDownInsertContact(const HoldDownInsert& insert, const Eigen::Vector3d& p_AH_0,
                                      const AccompanyingFrameState& frame) {
  const WheelRadialPosition w = RadialPositionOf(p_AH_0, WheelAxisFromA_0(frame));
  const double wheel_angle = insert.rope_radius_m > 0.0 ? (frame.s_m - insert.entry_s_m) / insert.rope_radius_m : 0.0;
  HoldDownContact c;
  c.depth_m = InsertDepth_m(insert.point_rz, insert.normal_rad, w.rz, LeadInRetraction_m(insert, wheel_angle));
  const Eigen::Vector2d n = HoldDownInsertNormal_rz(insert.normal_rad);
  c.normal_0 = n.x() * w.e_r_0 + n.y() * Eigen::Vector3d::UnitZ();
  return c;
}

SpringCharacteristic HoldDownInsertCurve(const SpringTable& table, const std::string& name, double lever_m) {
  Eigen::VectorXd depth, force;
  if (table.HasColumn("depth_m") && table.HasColumn("force_N")) {
    depth = table.Column("depth_m").reverse();  // rows run phi up, depth down
    force = table.Column("force_N").reverse();
  } else {
    const Eigen::VectorXd phi = table.Column("phi_rad").reverse(), M = table.Column("M_Nm").reverse();
    depth = lever_m * (phi(0) - phi.array());
    force = M / lever_m;
  }
  return SpringCharacteristic(depth, force, DeclaredOutOfRangePolicy(table, name), name + ": force_N(depth_m)");
}

double HoldDownSteelFromDepth_m(const SpringTable& table, const std::string& name) {
  const std::string* declared = table.metadata.Find("steel_from_depth_m");
  if (declared == nullptr) return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double d = std::strtod(declared->c_str(), &end);
  if (end == declared->c_str() || *end != '\0' || !(d >= 0.0) || !std::isfinite(d))
    throw InputError(name + ": metadata steel_from_depth_m = \"" + *declared + "\": expected a depth >= 0 in m");
  return d;
}

}  // namespace simchair
