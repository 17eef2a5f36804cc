#include "stages/stage_inputs.h"

#include <numbers>

#include "core/error.h"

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
  const bool arc = solid && hd.model.sweep == RubberModelControls::kArcSweep;
  return {hd.head_radius_m, hd.insert_thickness_m,         hd.insert_width_m, hd.contact_length_m,
          hd.friction,      ElasticRubber::From(hd.rubber), hd.model,
          hd.head_length_m, solid ? hd.insert_radius_m * hd.model.segment_deg * std::numbers::pi / 180.0 : 0.0,
          arc ? hd.insert_radius_m : 0.0, arc ? hd.insert_normal_rad : 0.0};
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
  c.contact_angle_rad = hd.contact_angle_rad;
  c.source = installation.source;
  return c;
}

FatigueStageInputs FatigueStageInputs::From(const Installation& installation) {
  FatigueStageInputs f;
  f.fatigue = installation.fatigue;
  f.section_designation = installation.grip.section_aa.designation;
  f.section_K_t_normal = installation.grip.section_aa.K_t_normal;
  for (const LoadCase& lc : installation.load_cases) {
    f.load_case_ids.push_back(lc.id);
    f.load_case_descriptions.push_back(lc.description);
  }
  return f;
}

std::string FatigueStageInputs::LoadCaseDescription(int load_case_id) const {
  for (std::size_t i = 0; i < load_case_ids.size(); ++i)
    if (load_case_ids[i] == load_case_id) return load_case_descriptions[i];
  throw InputError("fatigue: load case " + std::to_string(load_case_id) + " is not among the installation's");
}

}  // namespace simchair
