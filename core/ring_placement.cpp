#include "core/ring_placement.h"

#include <cmath>
#include <functional>
#include <sstream>

#include "core/error.h"
#include "core/units.h"

namespace simchair {

Eigen::Vector3d HangerHeadPoint_1(const GripParameters& grip, double lever_m) {
  const Eigen::Vector3d& p_AC_1 = grip.p_AC_1;
  const double distance_AC = p_AC_1.norm();
  if (!(distance_AC > 0.0)) throw InputError("grip.joint_c: the hanger pin C must not coincide with A");
  return lever_m / distance_AC * p_AC_1;
}

Eigen::Vector3d HangerArmPoint_1(const GripParameters& grip, double contact_height_m) {
  return {grip.p_AC_1.x(), 0.0, contact_height_m};
}

Eigen::Vector3d HangerHeadPoint_1(const GripParameters& grip, const HoldDownRingParameters& ring) {
  return HangerHeadPoint_1(grip, ring.lever_m);
}

Eigen::Vector3d HangerArmPoint_1(const GripParameters& grip, const GuideRingParameters& ring) {
  return HangerArmPoint_1(grip, ring.contact_height_m);
}

Eigen::Vector3d HangerHeadPoint_1(const Installation& installation) {
  return HangerHeadPoint_1(installation.grip, installation.hold_down_ring);
}

Eigen::Vector3d HangerArmPoint_1(const Installation& installation) {
  return HangerArmPoint_1(installation.grip, installation.guide_ring);
}

Eigen::Vector2d HoldDownInsertNormal_rz(double insert_normal_rad) {
  return {-std::cos(insert_normal_rad), -std::sin(insert_normal_rad)};
}

double InsertDepth_m(const Eigen::Vector2d& S_rz, double insert_normal_rad, const Eigen::Vector2d& rz,
                     double retraction_m) {
  return HoldDownInsertNormal_rz(insert_normal_rad).dot(S_rz - rz) - retraction_m;
}

Eigen::Vector2d InsertPoint_rz(const HoldDownRingParameters& ring) { return {ring.insert_radius_m, ring.insert_height_m}; }

CushionApproach CushionApproachAt(const Eigen::Vector2d& tube_rz, double reach_m, const Eigen::Vector2d& rz) {
  CushionApproach a;
  a.offset_m = rz.y() - tube_rz.y();
  const double touch = std::abs(a.offset_m) < reach_m ? std::sqrt(reach_m * reach_m - a.offset_m * a.offset_m) : 0.0;
  a.depth_m = touch - (rz.x() - tube_rz.x());
  return a;
}

Eigen::Vector2d TubeCentre_rz(const GuideRingParameters& ring) { return {ring.steel.radius_m, ring.steel.height_m}; }

double CushionReach_m(const GuideRingParameters& ring, double tube_outer_radius_m) {
  return CushionReach_m(tube_outer_radius_m, ring.cushion_thickness_m, ring.arm_radius_m);
}

double CushionReach_m(double tube_outer_radius_m, double cushion_thickness_m, double arm_radius_m) {
  return tube_outer_radius_m + cushion_thickness_m + arm_radius_m;
}

Eigen::Vector2d NominalPosition_rz(const Installation& installation, const Eigen::Vector3d& p_AX_1, double phi_rad) {
  // Ry(phi) on (x, z); A at r = R + lift, z = 0.
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  const double x = c * p_AX_1.x() + s * p_AX_1.z();
  const double z = -s * p_AX_1.x() + c * p_AX_1.z();
  return {installation.bull_wheel.rope_radius_m + installation.bull_wheel.entry_lift_m + x, z};
}

namespace {

constexpr double kSearchLimit_rad = 60.0 * kDegree;

// The first phi from 0 in direction `sign` at which depth(phi) turns positive.
double FirstContact_rad(const std::function<double(double)>& depth, double sign, const std::string& what) {
  std::ostringstream where;
  if (depth(0.0) > 0.0) {
    where << what << ": the ring is pressed already at phi = 0 in the nominal state (depth " << depth(0.0) * 1e3
          << " mm); expected it clear of the chair hanging straight";
    throw InputError(where.str());
  }
  constexpr int kSteps = 600;  // 0.1 deg
  double lo = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    const double hi = sign * kSearchLimit_rad * i / kSteps;
    if (depth(hi) > 0.0) {
      double a = lo, b = hi;  // depth(a) <= 0 < depth(b)
      for (int k = 0; k < 200 && std::abs(b - a) > 1e-14; ++k) {
        const double m = 0.5 * (a + b);
        (depth(m) > 0.0 ? b : a) = m;
      }
      return b;
    }
    lo = hi;
  }
  where << what << ": the chair does not reach the ring for phi from 0 to " << sign * 60.0
        << " deg in the nominal state (A at the nominal lift, beta = chi = 0); expected a contact in that range";
  throw InputError(where.str());
}

// The keys that place a ring, with their values, for the messages.
std::string Keys(const char* k1, double v1, const char* k2, double v2, const char* k3 = nullptr, double v3 = 0.0) {
  std::ostringstream s;
  s << k1 << " = " << v1 << ", " << k2 << " = " << v2;
  if (k3 != nullptr) s << ", " << k3 << " = " << v3;
  return s.str();
}

}  // namespace

double NominalHoldDownContactAngle_rad(const Installation& installation) {
  const Eigen::Vector3d p_AH_1 = HangerHeadPoint_1(installation);
  const HoldDownRingParameters& ring = installation.hold_down_ring;
  return FirstContact_rad(
      [&](double phi) {
        return InsertDepth_m(InsertPoint_rz(ring), ring.insert_normal_rad, NominalPosition_rz(installation, p_AH_1, phi));
      },
      -1.0, Keys("hold_down_ring.insert_radius", ring.insert_radius_m, "insert_height", ring.insert_height_m,
                 "insert_normal_deg", ring.insert_normal_rad / kDegree));
}

double NominalGuideRingContactAngle_rad(const Installation& installation, double tube_outer_radius_m) {
  const Eigen::Vector3d p_AP_1 = HangerArmPoint_1(installation);
  const GuideRingParameters& ring = installation.guide_ring;
  return FirstContact_rad(
      [&](double phi) {
        return CushionApproachAt(TubeCentre_rz(ring), CushionReach_m(ring, tube_outer_radius_m),
                                 NominalPosition_rz(installation, p_AP_1, phi))
            .depth_m;
      },
      1.0, Keys("guide_ring.steel.radius", ring.steel.radius_m, "guide_ring.steel.height", ring.steel.height_m));
}

namespace {

// Ry(phi) p in the plane y = 0: (x, z).
Eigen::Vector2d SwungXZ(const Eigen::Vector3d& p, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * p.x() + s * p.z(), -s * p.x() + c * p.z()};
}

}  // namespace

InsertPlacement InsertPlacementAt(const Eigen::Vector3d& p_AH_1, double A_radius_m, double contact_angle_rad) {
  const Eigen::Vector2d h = SwungXZ(p_AH_1, contact_angle_rad);
  // The head's path dH/dphi = (z, -x): n along it, n = -(cos a, sin a).
  return {Eigen::Vector2d(A_radius_m + h.x(), h.y()), std::atan2(h.x(), -h.y())};
}

Eigen::Vector2d TubeCentreAt(const Eigen::Vector3d& p_AP_1, double A_radius_m, double reach_m,
                             double contact_angle_rad) {
  const Eigen::Vector2d p = SwungXZ(p_AP_1, contact_angle_rad);
  return {A_radius_m + p.x() - reach_m, p.y()};
}

void PlaceHoldDownInsertAt(Installation* installation, double contact_angle_rad) {
  const InsertPlacement placement =
      InsertPlacementAt(HangerHeadPoint_1(*installation),
                        installation->bull_wheel.rope_radius_m + installation->bull_wheel.entry_lift_m,
                        contact_angle_rad);
  HoldDownRingParameters& ring = installation->hold_down_ring;
  ring.insert_radius_m = placement.point_rz.x();
  ring.insert_height_m = placement.point_rz.y();
  ring.insert_normal_rad = placement.normal_rad;
  ring.contact_angle_rad = NominalHoldDownContactAngle_rad(*installation);
}

void PlaceGuideRingAt(Installation* installation, double contact_angle_rad, double tube_outer_radius_m) {
  GuideRingParameters& ring = installation->guide_ring;
  const Eigen::Vector2d tube =
      TubeCentreAt(HangerArmPoint_1(*installation),
                   installation->bull_wheel.rope_radius_m + installation->bull_wheel.entry_lift_m,
                   CushionReach_m(ring, tube_outer_radius_m), contact_angle_rad);
  ring.steel.radius_m = tube.x();
  ring.steel.height_m = tube.y();
}

}  // namespace simchair
