// Rigid-body mass properties of the carrier for one load case.
//
// Body 2 is hanger arm + chair + payload as one rigid body (paper: "Masses and
// Moments of Inertia"), origin C, body-2 axes. Seated passengers carry the
// installation's 80 kg passenger inertia scaled by mass; other payload items
// are point masses. Inertia tensors are combined by the parallel-axis theorem
// (Steiner): I_O = I_G + m (|r|^2 E - r r^T) with r = p_OG.
#pragma once

#include <Eigen/Core>

#include "core/installation.h"

namespace simchair {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d p_OG = Eigen::Vector3d::Zero();   // centre of mass from the body origin
  Eigen::Matrix3d I_G = Eigen::Matrix3d::Zero();    // about the centre of mass
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();    // about the body origin
};

// Inertia about O of a body with centre of mass at p_OG and inertia I_G about it.
Eigen::Matrix3d ShiftInertia(const Eigen::Matrix3d& I_G, double mass_kg, const Eigen::Vector3d& p_OG);

// Sum of bodies given about a common origin (p_OG and I_O used; I_G recomputed).
MassProperties Combine(const MassProperties& a, const MassProperties& b);

MassProperties GripMassProperties(const GripParameters& grip);  // origin A, body-1 axes
MassProperties GripMassProperties(const Installation& installation);
// Hanger and chair with the payload of a load case; origin C, body-2 axes.
MassProperties CarrierBody2MassProperties(const GripParameters& grip, const HangerChairParameters& hanger_chair,
                                          const SeatParameters& seats, const std::vector<PayloadItem>& payload);
MassProperties CarrierBody2MassProperties(const Installation& installation, const LoadCase& load_case);

// Static pose on the straight rope (no wheel, no restraint): chi puts body 2's
// centre of mass under C; phi puts the whole carrier's centre of mass under A.
struct StaticPose {
  double phi_rad = 0.0;
  double chi_rad = 0.0;
  Eigen::Vector3d p_AG_total = Eigen::Vector3d::Zero();  // whole carrier, at zero angles
  double total_mass_kg = 0.0;
};
StaticPose StaticPoseOnStraightRope(const GripParameters& grip, const HangerChairParameters& hanger_chair,
                                    const SeatParameters& seats, const std::vector<PayloadItem>& payload);
StaticPose StaticPoseOnStraightRope(const Installation& installation, const LoadCase& load_case);

}  // namespace simchair
