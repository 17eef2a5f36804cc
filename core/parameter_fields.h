// Every field of the installation's parameter types with its key name, in one
// place (issue 28): `VisitFields(value, v)` calls v("key", field) for each
// field of a parameter struct of core/installation_parameters.h, in the
// file's key names (units and _deg suffixes aside: the value is SI, angles in
// rad). What needs "every field" -- a stage's input hash
// (core/canonical_text.h), the perturbation test of the stages' inputs, a
// Python setter -- walks these lists instead of keeping a list of its own, so
// a field added to a struct and to its list is in all of them at once.
//
// Fields that are not values of the design are left out: `where` (the file
// and key, for messages) and `contact_angle_rad` (derived by the reader from
// listed fields). `described` and `present` are listed: whether section A-A's
// stresses are computed and whether the fatigue stage runs follow them.
#pragma once

#include <concepts>
#include <type_traits>

#include "core/installation_parameters.h"

namespace simchair {

// P is T or const T: one overload serves reading and setting.
template <class P, class T>
concept ParameterOf = std::same_as<std::remove_const_t<P>, T>;

template <class P, class V>
  requires ParameterOf<P, RopeParameters>
void VisitFields(P& p, V&& v) {
  v("diameter", p.diameter_m);
  v("tension", p.tension_N);
  v("speed", p.speed_m_per_s);
  v("speeds", p.speeds_m_per_s);
}

template <class P, class V>
  requires ParameterOf<P, BullWheelParameters>
void VisitFields(P& p, V&& v) {
  v("rope_radius", p.rope_radius_m);
  v("wrap_angle", p.wrap_angle_rad);
  v("straight_before", p.straight_before_m);
  v("straight_after", p.straight_after_m);
  v("entry.lift", p.entry_lift_m);
  v("entry.ramp_length", p.entry_ramp_length_m);
  v("entry.transition_length", p.entry_transition_length_m);
  v("entry.switch", p.entry_switch);
}

template <class P, class V>
  requires ParameterOf<P, LinerParameters>
void VisitFields(P& p, V&& v) {
  v("pulltest", p.pulltest);
  v("pulltest_geometry", p.pulltest_geometry);
  v("torsion_stiffness", p.torsion_stiffness_Nm_per_rad);
  v("torsion_damping", p.torsion_damping_Nms_per_rad);
  v("rope_torsion_stiffness", p.rope_torsion_stiffness_Nm_per_rad);
  v("rope_torsion_damping", p.rope_torsion_damping_Nms_per_rad);
  v("swing_damping", p.swing_damping_Nms_per_rad);
}

template <class P, class V>
  requires ParameterOf<P, GripSectionParameters>
void VisitFields(P& p, V&& v) {
  v("described", p.described);
  v("designation", p.designation);
  v("area", p.area_m2);
  v("I_x", p.I_x_m4);
  v("I_y", p.I_y_m4);
  v("W_x", p.W_x_m3);
  v("W_y", p.W_y_m3);
  v("W_t", p.W_t_m3);
  v("shear_area_x", p.shear_area_x_m2);
  v("shear_area_y", p.shear_area_y_m2);
  v("K_t_normal", p.K_t_normal);
  v("K_t_shear", p.K_t_shear);
}

template <class P, class V>
  requires ParameterOf<P, FatigueSpectrumEntry>
void VisitFields(P& p, V&& v) {
  v("load_case", p.load_case_id);
  v("speed", p.speed_m_per_s);
  v("share", p.share);
}

template <class P, class V>
  requires ParameterOf<P, FatigueParameters>
void VisitFields(P& p, V&& v) {
  v("present", p.present);
  v("delta_sigma_c", p.delta_sigma_C_Pa);
  v("m1", p.m1);
  v("m2", p.m2);
  v("knee_cycles", p.knee_cycles);
  v("cutoff_cycles", p.cutoff_cycles);
  v("sn_points", p.sn_points);
  v("partial_factor", p.partial_factor);
  v("load_factor", p.load_factor);
  v("passages_per_hour", p.passages_per_hour);
  v("hours_per_year", p.hours_per_year);
  v("design_life_years", p.design_life_years);
  v("spectrum", p.spectrum);
}

template <class P, class V>
  requires ParameterOf<P, GripParameters>
void VisitFields(P& p, V&& v) {
  v("mass", p.mass_kg);
  v("centre_of_mass", p.p_AG1_1);
  v("inertia", p.I_G1_1);
  v("joint_c", p.p_AC_1);
  v("section_aa.centre", p.p_AS_1);
  v("section_aa", p.section_aa);
}

template <class P, class V>
  requires ParameterOf<P, HangerChairParameters>
void VisitFields(P& p, V&& v) {
  v("mass", p.mass_kg);
  v("centre_of_mass", p.p_CG2_2);
  v("inertia", p.I_G2_2);
}

template <class P, class V>
  requires ParameterOf<P, SeatParameters>
void VisitFields(P& p, V&& v) {
  v("lateral", p.lateral_m);
  v("height", p.height_m);
  v("forward", p.forward_m);
  v("passenger_inertia", p.passenger_inertia_kgm2);
}

template <class P, class V>
  requires ParameterOf<P, RubberMaterial>
void VisitFields(P& p, V&& v) {
  v("name", p.name);
  v("model", p.model);
  v("c10", p.c10_Pa);
  v("c01", p.c01_Pa);
  v("bulk_modulus", p.bulk_modulus_Pa);
  v("loss_factor", p.loss_factor);
}

template <class P, class V>
  requires ParameterOf<P, RubberModelControls>
void VisitFields(P& p, V&& v) {
  v("element_size", p.element_size_m);
  v("contact_element_size", p.contact_element_size_m);
  v("max_depth_fraction", p.max_depth_fraction);
  v("depth_increments", p.depth_increments);
  v("dimension", p.dimension);
  v("segment_deg", p.segment_deg);
  v("sweep", p.sweep);
  v("profile", p.profile_m);
}

template <class P, class V>
  requires ParameterOf<P, HoldDownRingParameters>
void VisitFields(P& p, V&& v) {
  v("lever", p.lever_m);
  v("insert_radius", p.insert_radius_m);
  v("insert_height", p.insert_height_m);
  v("insert_normal", p.insert_normal_rad);
  v("lead_in_angle", p.lead_in_angle_rad);
  v("head_radius", p.head_radius_m);
  v("insert_thickness", p.insert_thickness_m);
  v("insert_width", p.insert_width_m);
  v("contact_length", p.contact_length_m);
  v("friction", p.friction);
  v("head_length", p.head_length_m);
  v("steel_stiffness", p.steel_stiffness_N_per_m);
  v("rubber", p.rubber);
  v("model", p.model);
}

template <class P, class V>
  requires ParameterOf<P, GuideRingSteelParameters>
void VisitFields(P& p, V&& v) {
  v("radius", p.radius_m);
  v("height", p.height_m);
  v("feet", p.feet);
  v("foot_length", p.foot_length_m);
  v("ring_section", p.ring_section);
  v("foot_section", p.foot_section);
  v("youngs_modulus", p.youngs_modulus_Pa);
  v("shear_modulus", p.shear_modulus_Pa);
  v("load_points", p.load_points);
  v("elements_per_segment", p.elements_per_segment);
  v("elements_per_foot", p.elements_per_foot);
  v("foot_support", p.foot_support);
}

template <class P, class V>
  requires ParameterOf<P, GuideRingParameters>
void VisitFields(P& p, V&& v) {
  v("contact_height", p.contact_height_m);
  v("lead_in_angle", p.lead_in_angle_rad);
  v("arm_radius", p.arm_radius_m);
  v("friction", p.friction);
  v("position", p.position_rad);
  v("rubber", p.rubber);
  v("steel", p.steel);
  v("cushion.thickness", p.cushion_thickness_m);
  v("cushion.contact_length", p.cushion_contact_length_m);
  v("cushion.approach_offsets", p.approach_offsets_m);
  v("cushion.model", p.model);
}

template <class P, class V>
  requires ParameterOf<P, PayloadItem>
void VisitFields(P& p, V&& v) {
  v("mass", p.mass_kg);
  v("seat", p.seat);
  v("at", p.p_AP);
}

template <class P, class V>
  requires ParameterOf<P, LoadCase>
void VisitFields(P& p, V&& v) {
  v("id", p.id);
  v("description", p.description);
  v("total_mass", p.total_mass_kg);
  v("phi0", p.phi0_rad);
  v("payload", p.payload);
}

template <class P, class V>
  requires ParameterOf<P, SimulationControls>
void VisitFields(P& p, V&& v) {
  v("relative_tolerance", p.relative_tolerance);
  v("absolute_tolerance", p.absolute_tolerance);
  v("output_interval", p.output_interval_s);
  v("initial_state", p.initial_state);
  v("entry_swing_phases", p.entry_swing_phases);
}

// The names the file gives an enum's values.
inline const char* EnumName(BullWheelParameters::Switch s) {
  return s == BullWheelParameters::Switch::kMomentum ? "momentum" : "paper";
}
inline const char* EnumName(RubberMaterial::Model m) {
  return m == RubberMaterial::Model::kNeoHookean ? "neo-hookean" : "mooney-rivlin";
}
inline const char* EnumName(GuideRingSteelParameters::FootSupport f) {
  return f == GuideRingSteelParameters::FootSupport::kClamped ? "clamped" : "pinned";
}
inline const char* EnumName(SimulationControls::InitialState s) {
  return s == SimulationControls::InitialState::kEntry ? "entry" : "start";
}

// A type with a field list (found by argument-dependent lookup, so a stage's
// inputs type declares its VisitFields beside itself).
template <class T>
concept HasFields = requires(T& t) { VisitFields(t, [](const char*, auto&) {}); };

}  // namespace simchair
