#include "core/mass_properties.h"

#include <cmath>

namespace simchair {

Eigen::Matrix3d ShiftInertia(const Eigen::Matrix3d& I_G, double mass_kg, const Eigen::Vector3d& p_OG) {
  return I_G + mass_kg * (p_OG.squaredNorm() * Eigen::Matrix3d::Identity() - p_OG * p_OG.transpose());
}

MassProperties Combine(const MassProperties& a, const MassProperties& b) {
  MassProperties sum;
  sum.mass_kg = a.mass_kg + b.mass_kg;
  sum.p_OG = (a.mass_kg * a.p_OG + b.mass_kg * b.p_OG) / sum.mass_kg;
  sum.I_O = a.I_O + b.I_O;
  // Steiner backwards: I_G = I_O - m (|r|^2 E - r r^T).
  sum.I_G = sum.I_O - (ShiftInertia(Eigen::Matrix3d::Zero(), sum.mass_kg, sum.p_OG));
  return sum;
}

namespace {
MassProperties Body(double mass_kg, const Eigen::Vector3d& p_OG, const Eigen::Matrix3d& I_G) {
  return {mass_kg, p_OG, I_G, ShiftInertia(I_G, mass_kg, p_OG)};
}
}  // namespace

MassProperties GripMassProperties(const GripParameters& grip) { return Body(grip.mass_kg, grip.p_AG1_1, grip.I_G1_1); }

MassProperties GripMassProperties(const Installation& installation) { return GripMassProperties(installation.grip); }

MassProperties CarrierBody2MassProperties(const Installation& installation, const LoadCase& load_case) {
  return CarrierBody2MassProperties(installation.grip, installation.hanger_chair, installation.seats,
                                    load_case.payload);
}

MassProperties CarrierBody2MassProperties(const GripParameters& grip, const HangerChairParameters& hc,
                                          const SeatParameters& seats, const std::vector<PayloadItem>& payload) {
  MassProperties body2 = Body(hc.mass_kg, hc.p_CG2_2, hc.I_G2_2);
  const Eigen::Vector3d& p_AC = grip.p_AC_1;  // body-1 = body-2 axes at zero angles
  for (const PayloadItem& item : payload) {
    const Eigen::Matrix3d I_own =
        item.IsPassenger()
            ? Eigen::Matrix3d(seats.passenger_inertia_kgm2 *
                              (item.mass_kg / SeatParameters::kReferencePassengerMass_kg))
            : Eigen::Matrix3d::Zero();
    body2 = Combine(body2, Body(item.mass_kg, item.p_AP - p_AC, I_own));
  }
  return body2;
}

StaticPose StaticPoseOnStraightRope(const Installation& installation, const LoadCase& load_case) {
  return StaticPoseOnStraightRope(installation.grip, installation.hanger_chair, installation.seats, load_case.payload);
}

StaticPose StaticPoseOnStraightRope(const GripParameters& grip_parameters, const HangerChairParameters& hanger_chair,
                                    const SeatParameters& seats, const std::vector<PayloadItem>& payload) {
  const MassProperties grip = GripMassProperties(grip_parameters);
  const MassProperties body2 = CarrierBody2MassProperties(grip_parameters, hanger_chair, seats, payload);
  StaticPose pose;
  // Moment about the pin axis x1 vanishes when body 2's centre of mass is in the
  // plane y1 = 0 below C: Rx(chi) p_CG2 has zero y, i.e. tan(chi) = y / z.
  const Eigen::Vector3d& r = body2.p_OG;
  pose.chi_rad = std::atan2(r.y(), -r.z()) * -1.0;
  const Eigen::Vector3d r_rotated(r.x(), std::cos(pose.chi_rad) * r.y() - std::sin(pose.chi_rad) * r.z(),
                                  std::sin(pose.chi_rad) * r.y() + std::cos(pose.chi_rad) * r.z());
  pose.total_mass_kg = grip.mass_kg + body2.mass_kg;
  pose.p_AG_total = (grip.mass_kg * grip.p_OG + body2.mass_kg * (grip_parameters.p_AC_1 + r)) / pose.total_mass_kg;
  const Eigen::Vector3d p_AG_posed =
      (grip.mass_kg * grip.p_OG + body2.mass_kg * (grip_parameters.p_AC_1 + r_rotated)) / pose.total_mass_kg;
  // Ry(phi) (x, z) has zero x when x cos(phi) + z sin(phi) = 0: phi = atan2(x, -z).
  pose.phi_rad = std::atan2(p_AG_posed.x(), -p_AG_posed.z());
  return pose;
}

}  // namespace simchair
