// The forces on the carrier (docs/conventions.md "Forces on the bodies"; paper
// "Simulation Model", Figs. 3, 6, 9, 13): gravity; the liner on the wheel
// (righting moment about y0 from the fitted pull-test table, swing damping,
// torsion spring and damper about z1); the weaker rope torsion restraint on the
// straights; the hold-down ring (the insert's force along its normal at the
// hanger head); the guide ring (the effective cushion force at the hanger
// arm's contact point). All vectors in K0 axes.
//
// Modelling choices (docs/dynamics.md "Rings"):
// - The rings are fixed to the wheel (core/ring_placement.h): their contact is
//   decided by where the hanger head H and the hanger arm's point P really are
//   (lift of A, phi, beta, chi), against the ring's real shape: the insert a
//   cone, the cushion a torus about the wheel axis.
// - The hold-down insert pushes H along its normal with the insert's
//   force-depth curve (hold_down_ring_contact.h); the cushion pushes P with
//   (F_h, F_v) of the effective table over offset and depth
//   (guide_ring_contact.h, cushion_force_table.h). A ring only pushes: its
//   force is zero when clear and starts from zero at first touch. With a
//   rubber loss factor the force is Hunt-Crossley's F_el(d) max(0, 1 + c d')
//   (ring_contact_damping.h), the cushion's (F_h, F_v) scaled alike.
// - H is on the line A-C at `lever` from A; P on the hanger arm taken vertical
//   below C at contact_height (core HangerHeadPoint_1, HangerArmPoint_1).
// - The rings act as contact elements (contact_elements.h,
//   ring_contact_elements.h): this model holds their data, the elements
//   their event functions, forces, table checks and columns.
#pragma once

#include <Eigen/Core>
#include <bitset>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>

#include "core/installation_parameters.h"
#include "core/interpolation.h"
#include "core/spring_table.h"
#include "dynamics/cushion_force_table.h"
#include "dynamics/guide_ring_contact.h"
#include "dynamics/hold_down_ring_contact.h"
#include "dynamics/spring_characteristic.h"
#include "dynamics/bull_wheel_path.h"
#include "dynamics/carrier_kinematics.h"

namespace simchair {

inline constexpr double kGravity_m_per_s2 = 9.81;

struct CarrierRestraints {
  double torsion_stiffness_Nm_per_rad = 0.0;        // about z1 on the wheel
  double torsion_damping_Nms_per_rad = 0.0;
  double rope_torsion_stiffness_Nm_per_rad = 0.0;   // about z1 on the straights
  double rope_torsion_damping_Nms_per_rad = 0.0;
  double swing_damping_Nms_per_rad = 0.0;           // about y0 in the liner
};

struct CarrierForceModel {
  double gravity_m_per_s2 = kGravity_m_per_s2;
  double grip_mass_kg = 0.0;
  double body2_mass_kg = 0.0;
  CarrierRestraints restraints;
  std::optional<SpringCharacteristic> liner;         // M_Nm(phi_rad) about +y0 on the grip; none = zero
  std::optional<SpringCharacteristic> hold_down;     // insert force_N(depth_m) along its normal; none = ring off
  HoldDownInsert hold_down_insert;                   // where the insert is (fixed to the wheel)
  // Insert depth past which hold_down's force is the ring's steel (combine's
  // steel_from_depth_m; infinity: none declared).
  double hold_down_steel_from_depth_m = std::numeric_limits<double>::infinity();
  std::optional<CushionForceTable> guide_ring;       // (F_h, F_v)(offset, depth) on the arm; none = ring off
  GuideRingCushion guide_ring_cushion;               // where the cushion is (fixed to the wheel)
  // Hunt-Crossley c of each ring's rubber (ring_contact_damping.h), s/m: the
  // ring force is F_el(d) max(0, 1 + c d'); 0 = elastic (as before issue 27).
  double hold_down_damping_s_per_m = 0.0;
  double guide_ring_damping_s_per_m = 0.0;
};

// The carrier's contact elements by their index in its list
// (contact_element.h ContactElements): the two rings.
inline constexpr int kHoldDownRingElement = 0;
inline constexpr int kGuideRingElement = 1;
inline constexpr int kMaxContactElements = 8;

// Which contact elements are in contact on the current piece of integration,
// by index (frozen over a step; switched only at located events).
class ContactState {
 public:
  ContactState() = default;
  static ContactState With(std::initializer_list<int> in_contact) {
    ContactState state;
    for (int element : in_contact) state.Set(element, true);
    return state;
  }
  bool operator[](int element) const { return bits_[static_cast<std::size_t>(element)]; }
  void Set(int element, bool in_contact) { bits_[static_cast<std::size_t>(element)] = in_contact; }
  bool operator==(const ContactState&) const = default;

 private:
  std::bitset<kMaxContactElements> bits_;
};

struct AppliedLoads {
  Eigen::Vector3d F_G1_0 = Eigen::Vector3d::Zero();  // on body 1 at G1 (gravity)
  Eigen::Vector3d M_1_0 = Eigen::Vector3d::Zero();   // couple on body 1 (liner, torsion, rope)
  Eigen::Vector3d F_G2_0 = Eigen::Vector3d::Zero();  // on body 2 at G2 (gravity)
  // On body 2 at its contact points, from the contact element acting there.
  Eigen::Vector3d F_H_0 = Eigen::Vector3d::Zero();   // at H (the hold-down ring)
  Eigen::Vector3d F_P_0 = Eigen::Vector3d::Zero();   // at P (the guide ring)
  // Diagnostics.
  double liner_moment_Nm = 0.0;       // table part, about +y0
  double swing_damping_moment_Nm = 0.0;
  double torsion_moment_Nm = 0.0;     // spring + damper about z1
  double hold_down_moment_Nm = 0.0;   // of F_H about A's y0 axis (the old table's moment)
  double hold_down_depth_m = 0.0;     // signed (negative: clear of the insert)
  double hold_down_force_N = 0.0;     // along the insert's normal (with the rubber's damping)
  double guide_ring_depth_m = 0.0;    // signed (negative: clear of the cushion)
  double guide_ring_offset_m = 0.0;   // height of P over the tube centre
  double guide_ring_F_h_N = 0.0;
  double guide_ring_F_v_N = 0.0;
};

class ContactElements;

// Gravity, the liner and the restraints, and on the wheel each active contact
// element's force (contact_elements.h; made from `model` when not given).
AppliedLoads EvaluateAppliedLoads(const CarrierForceModel& model, const ContactElements& elements,
                                  const AccompanyingFrameState& frame, const ContactState& contact,
                                  const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const CarrierKinematics& kinematics);
AppliedLoads EvaluateAppliedLoads(const CarrierForceModel& model, const AccompanyingFrameState& frame,
                                  const ContactState& contact,
                                  const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot,
                                  const CarrierKinematics& kinematics);

// Generalized applied forces q_e = sum J_T^T F + J_R^T M.
Eigen::Vector3d GeneralizedAppliedForces(const AppliedLoads& loads, const CarrierKinematics& kinematics);

// Geometry of the contact points (core HangerHeadPoint_1, HangerArmPoint_1).
CarrierGeometry CarrierGeometryFrom(const GripParameters& grip, double hold_down_lever_m,
                                    double guide_ring_contact_height_m, const Eigen::Vector3d& p_CG2_2);

}  // namespace simchair
