#include "stages/stage_inputs.h"

#include <numbers>

namespace simchair {

RingStageInputs RingStageInputs::From(const Installation& installation) {
  return {{installation.guide_ring.steel}, installation.source};
}

ElasticRubber ElasticRubber::From(const RubberMaterial& rubber) {
  return {rubber.name, rubber.model, rubber.c10_Pa, rubber.c01_Pa, rubber.bulk_modulus_Pa};
}

ElasticRubber::operator RubberMaterial() const {
  RubberMaterial rubber;
  rubber.name = name;
  rubber.model = model;
  rubber.c10_Pa = c10_Pa;
  rubber.c01_Pa = c01_Pa;
  rubber.bulk_modulus_Pa = bulk_modulus_Pa;
  return rubber;
}

HoldDownInsertInputs HoldDownInsertInputs::From(const HoldDownRingParameters& hd) {
  const bool solid = hd.model.dimension == RubberModelControls::kSolidDimension;
  return {hd.head_radius_m, hd.insert_thickness_m,         hd.insert_width_m, hd.contact_length_m,
          hd.friction,      ElasticRubber::From(hd.rubber), hd.model,
          hd.head_length_m, solid ? hd.insert_radius_m * hd.model.segment_deg * std::numbers::pi / 180.0 : 0.0};
}

GuideRingCushionInputs GuideRingCushionInputs::From(const GuideRingParameters& gr) {
  return {gr.arm_radius_m,        gr.friction,
          ElasticRubber::From(gr.rubber), gr.cushion_thickness_m,
          gr.cushion_contact_length_m,    gr.approach_offsets_m,
          gr.model,                       {gr.steel.ring_section}};
}

RubberStageInputs RubberStageInputs::From(const Installation& installation) {
  return {HoldDownInsertInputs::From(installation.hold_down_ring),
          GuideRingCushionInputs::From(installation.guide_ring), installation.source};
}

FitLinerStageInputs FitLinerStageInputs::From(const Installation& installation) {
  return {installation.rope.tension_N, installation.liner.pulltest, installation.liner.pulltest_geometry,
          installation.source};
}

CombineStageInputs CombineStageInputs::From(const Installation& installation) {
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  CombineStageInputs c;
  c.guide_ring_position_rad = installation.guide_ring.position_rad;
  c.guide_ring_feet = installation.guide_ring.steel.feet;
  c.lever_m = hd.lever_m;
  c.insert_radius_m = hd.insert_radius_m;
  c.insert_height_m = hd.insert_height_m;
  c.insert_normal_rad = hd.insert_normal_rad;
  c.steel_stiffness_N_per_m = hd.steel_stiffness_N_per_m;
  c.p_AC_1 = installation.grip.p_AC_1;
  c.rope_radius_m = installation.bull_wheel.rope_radius_m;
  c.entry_lift_m = installation.bull_wheel.entry_lift_m;
  return c;
}

SimulateStageInputs SimulateStageInputs::From(const Installation& installation, int load_case_id) {
  const Installation& in = installation;
  const LoadCase& lc = in.FindLoadCase(load_case_id);  // InputError naming the load cases there are
  SimulateStageInputs s;
  s.bull_wheel = in.bull_wheel;
  s.liner = {in.liner.torsion_stiffness_Nm_per_rad, in.liner.torsion_damping_Nms_per_rad,
             in.liner.rope_torsion_stiffness_Nm_per_rad, in.liner.rope_torsion_damping_Nms_per_rad,
             in.liner.swing_damping_Nms_per_rad};
  s.grip = in.grip;
  s.hanger_chair = in.hanger_chair;
  s.seats = in.seats;
  const HoldDownRingParameters& hd = in.hold_down_ring;
  s.hold_down_ring = {hd.lever_m,           hd.insert_radius_m,    hd.insert_height_m, hd.insert_normal_rad,
                      hd.lead_in_angle_rad, hd.insert_thickness_m, {hd.rubber.name, hd.rubber.loss_factor}};
  const GuideRingParameters& gr = in.guide_ring;
  s.guide_ring = {gr.contact_height_m, gr.lead_in_angle_rad, gr.arm_radius_m,        gr.cushion_thickness_m,
                  gr.steel.radius_m,   gr.steel.height_m,    gr.steel.ring_section, {gr.rubber.name, gr.rubber.loss_factor}};
  s.load_case = {lc.id, lc.total_mass_kg, lc.phi0_rad, lc.payload};
  s.simulation = in.simulation;
  return s;
}

FatigueStageInputs FatigueStageInputs::From(const Installation& installation) {
  FatigueStageInputs f;
  f.fatigue = installation.fatigue;
  f.section_designation = installation.grip.section_aa.designation;
  f.section_K_t_normal = installation.grip.section_aa.K_t_normal;
  for (const LoadCase& lc : installation.load_cases) f.load_case_descriptions.push_back(lc.description);
  return f;
}

}  // namespace simchair
