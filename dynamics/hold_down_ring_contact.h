// The hold-down ring's insert against the hanger head (paper Figs. 7-9), the
// ring fixed to the wheel (core/ring_placement.h has the insert's shape: a
// cone about the wheel axis through S = (insert_radius, insert_height) with
// unit normal n = -(cos a, sin a) in the radial-vertical half-plane).
//
// The head's contact point H is where it really is: p_AH_0 from the carrier's
// kinematics (phi, beta, chi), A where the path puts it (the lift), the wheel
// axis at p_AO_0 (wheel_radial_position.h). With (r, z) of H and e_r_0 the
// horizontal unit vector from the axis through H,
//   depth d = n . (S - (r, z)) - retraction(wheel angle)   (> 0 in contact),
//   normal  n_0 = n_r e_r_0 + n_z z0                        (K0 axes),
// n_0 = -grad_H d: the insert's force F(d) n_0 (F the insert's force-depth
// curve from `simchair rubber`, >= 0, F(0) = 0) does the work -F dd, and it
// is zero when clear (the integrator switches the contact at d = 0).
//
// Lead-in (paper "Results", LC5: "the geometrical configuration on entry into
// the bull wheel was not taken into account in the modeling of the hold-down
// ring"): over the wheel angle theta_L after the entry the insert rises from
// clear -- retracted along its normal by the clearance (the insert's
// thickness) -- to its full position,
//   retraction = clearance (1 - h(theta / theta_L)),  h(u) = 10u^3 - 15u^4 + 6u^5,
// the quintic smoothstep of the lift ramp (bull_wheel_path.h): the surface's
// position, velocity and acceleration are continuous, so the force has no
// kink there and the lead-in's end needs no segment boundary. theta_L = 0: the
// insert is in its full position from the entry instant (the paper's model).
#pragma once

#include <Eigen/Core>

#include "core/installation_parameters.h"
#include "core/spring_table.h"
#include "dynamics/bull_wheel_path.h"
#include "dynamics/passage_parameters.h"
#include "dynamics/ring_lead_in.h"
#include "dynamics/spring_characteristic.h"

namespace simchair {

struct HoldDownInsert {
  Eigen::Vector2d point_rz = Eigen::Vector2d::Zero();  // S
  double normal_rad = 0.0;                              // a, below the horizontal towards the axis
  double lead_in_rad = 0.0;                             // theta_L; 0 = no lead-in
  double clearance_m = 0.0;                             // retraction at the entry instant with a lead-in
  double rope_radius_m = 0.0;                           // R: wheel angle = (s - s_entry) / R
  double entry_s_m = 0.0;                               // s at the entry (straight_before)
  double speed_m_per_s = 0.0;                           // s', for the lead-in's rate
};

HoldDownInsert HoldDownInsertFrom(const PassageParameters::HoldDownRing& ring, const BullWheelParameters& wheel);

// The insert's retraction along its normal at wheel angle theta after entry.
double LeadInRetraction_m(const HoldDownInsert& insert, double wheel_angle_rad);
RingLeadIn LeadInOf(const HoldDownInsert& insert);

struct HoldDownContact {
  double depth_m = 0.0;                              // signed: negative clear of the insert
  Eigen::Vector3d normal_0 = Eigen::Vector3d::Zero();  // unit, the direction the insert pushes the head
};

HoldDownContact HoldDownInsertContact(const HoldDownInsert& insert, const Eigen::Vector3d& p_AH_0,
                                      const AccompanyingFrameState& frame);

// d' = -n_0 . v_H - retraction' (v_H the head's inertial velocity, K0 axes:
// the insert is a cone about the wheel axis, so only r' = e_r . v_H and z' count).
double HoldDownDepthRate_m_per_s(const HoldDownInsert& insert, const HoldDownContact& contact,
                                 const Eigen::Vector3d& v_H_0, const AccompanyingFrameState& frame);

// The insert's force-depth curve from hold_down_ring.csv (combine: columns
// depth_m, force_N beside the nominal-state phi_rad, M_Nm), depth increasing.
// A hand-made table of phi_rad, M_Nm alone is read as the old moment law
// about its last row phi_c: depth = lever (phi_c - phi), force = M / lever.
SpringCharacteristic HoldDownInsertCurve(const SpringTable& table, const std::string& name, double lever_m);

// The insert depth past which the table's force is the ring's steel, not the
// rubber (combine's metadata steel_from_depth_m, issue 26); infinity for a
// table without it. InputError naming `name` for a value that is not a depth.
double HoldDownSteelFromDepth_m(const SpringTable& table, const std::string& name);

}  // namespace simchair
