// What each stage reads of the installation, as a typed value cut from it
// (issue 28): the parameter sections and fields the stage's code takes,
// nothing else, each type with its field list (core/parameter_fields.h). A
// stage's input hash is the canonical text of this value
// (core/canonical_text.h) with its upstream tables and files, so the
// declaration is the code's input: a field the stage reads is in the value,
// and so in the hash; a field it does not read cannot be reached from the
// stage (the ring and rubber stages run on their inputs value alone).
// tests/pipeline/stage_key_map_test.cpp checks these values against the
// stages' key declarations (stages/stage_descriptor.h), key by key of the
// reference installation; tests/stages/stage_inputs_test.cpp changes every
// field of every value and checks that its stage's hash follows.
//
// The nested types carry the installation's own member names (an inputs
// value reads `inputs.guide_ring.steel.feet` as the installation does), and
// `source` -- the installation file, for messages -- is in none of the hashes.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/canonical_text.h"
#include "core/installation.h"
#include "core/parameter_fields.h"
#include "dynamics/passage_parameters.h"
#include "stages/stage_descriptor.h"

namespace simchair {

// `simchair ring`: [guide_ring.steel].
struct RingStageInputs {
  struct GuideRing {
    GuideRingSteelParameters steel;
  } guide_ring;
  std::filesystem::path source;
  static RingStageInputs From(const Installation& installation);
};

// A rubber's elastic constants (what the FE reads; the loss factor acts in simulate).
struct ElasticRubber {
  std::string name;
  RubberMaterial::Model model = RubberMaterial::Model::kNeoHookean;
  double c10_Pa = 0.0, c01_Pa = 0.0, bulk_modulus_Pa = 0.0;
  static ElasticRubber From(const RubberMaterial& rubber);
  operator RubberMaterial() const;  // loss factor 0: the FE is elastic
};

// `simchair rubber`: the insert's and the cushion's own geometry, friction,
// rubber and FE controls, the tube's size from the steel ring's section.
struct HoldDownInsertInputs {
  double head_radius_m = 0.0, insert_thickness_m = 0.0, insert_width_m = 0.0, contact_length_m = 0.0;
  double friction = 0.0;
  ElasticRubber rubber;
  RubberModelControls model;
  // The 3-D segment's (model.dimension = 3): the head's straight length and
  // the segment's arc at the insert's radius (0 for the 2-D model, whose
  // curve does not depend on where the insert sits).
  double head_length_m = 0.0, segment_arc_m = 0.0;
  // The 3-D segment swept along the ring's arc (model.sweep "arc"): the
  // contact point's radius from the wheel's axis and the insert's normal below
  // the horizontal (0 for a straight sweep and for the 2-D model).
  double arc_radius_m = 0.0, arc_normal_rad = 0.0;
  static HoldDownInsertInputs From(const HoldDownRingParameters& hold_down_ring);
};
struct GuideRingCushionInputs {
  double arm_radius_m = 0.0, friction = 0.0;
  ElasticRubber rubber;
  double cushion_thickness_m = 0.0, cushion_contact_length_m = 0.0;
  std::vector<double> approach_offsets_m;
  RubberModelControls model;
  struct Steel {
    std::string ring_section;
  } steel;
  static GuideRingCushionInputs From(const GuideRingParameters& guide_ring);
};
struct RubberStageInputs {
  HoldDownInsertInputs hold_down_ring;
  GuideRingCushionInputs guide_ring;
  std::filesystem::path source;
  static RubberStageInputs From(const Installation& installation);
};

// `simchair fit-liner`: the rope tension and the pull test (files by contents).
struct FitLinerStageInputs {
  double rope_tension_N = 0.0;
  std::filesystem::path pulltest, pulltest_geometry;
  std::filesystem::path source;
  static FitLinerStageInputs From(const Installation& installation);
};

// `simchair combine`: the load position between two feet and what places the
// hold-down insert on the path of A (core/ring_placement.h).
struct CombineStageInputs {
  double guide_ring_position_rad = 0.0;
  int guide_ring_feet = 0;
  double lever_m = 0.0, insert_radius_m = 0.0, insert_height_m = 0.0, insert_normal_rad = 0.0;
  double steel_stiffness_N_per_m = 0.0;
  Eigen::Vector3d p_AC_1 = Eigen::Vector3d::Zero();
  double rope_radius_m = 0.0, entry_lift_m = 0.0;
  // Not in the hash (not a field): the nominal contact angle the reader
  // derives from the fields above (core/ring_placement.h), and the file.
  double contact_angle_rad = 0.0;
  std::filesystem::path source;
  static CombineStageInputs From(const Installation& installation);
};

// `simulate` of one load case: what one passage reads of the installation
// (dynamics/passage_parameters.h), which the stage hands on as it is.
using SimulateStageInputs = PassageParameters;

// `fatigue`: [fatigue], and what section.html prints beside the numbers.
struct FatigueStageInputs {
  FatigueParameters fatigue;
  std::string section_designation;
  double section_K_t_normal = 1.0;
  std::vector<int> load_case_ids;                  // every load case's, in the file's order
  std::vector<std::string> load_case_descriptions;  // of the same
  std::string LoadCaseDescription(int load_case_id) const;  // InputError for an id not there
  static FatigueStageInputs From(const Installation& installation);
};

// The field lists (key names as in the installation file).
template <class P, class V> requires ParameterOf<P, RingStageInputs::GuideRing>
void VisitFields(P& p, V&& v) { v("steel", p.steel); }
template <class P, class V> requires ParameterOf<P, RingStageInputs>
void VisitFields(P& p, V&& v) { v("guide_ring", p.guide_ring); }

template <class P, class V> requires ParameterOf<P, ElasticRubber>
void VisitFields(P& p, V&& v) {
  v("name", p.name), v("model", p.model), v("c10", p.c10_Pa), v("c01", p.c01_Pa), v("bulk_modulus", p.bulk_modulus_Pa);
}
template <class P, class V> requires ParameterOf<P, HoldDownInsertInputs>
void VisitFields(P& p, V&& v) {
  v("head_radius", p.head_radius_m), v("insert_thickness", p.insert_thickness_m), v("insert_width", p.insert_width_m);
  v("contact_length", p.contact_length_m), v("friction", p.friction), v("rubber", p.rubber), v("model", p.model);
  v("head_length", p.head_length_m), v("segment_arc", p.segment_arc_m);
  v("insert_radius", p.arc_radius_m), v("insert_normal", p.arc_normal_rad);
}
template <class P, class V> requires ParameterOf<P, GuideRingCushionInputs>
void VisitFields(P& p, V&& v) {
  v("arm_radius", p.arm_radius_m), v("friction", p.friction), v("rubber", p.rubber);
  v("cushion.thickness", p.cushion_thickness_m), v("cushion.contact_length", p.cushion_contact_length_m);
  v("cushion.approach_offsets", p.approach_offsets_m), v("cushion.model", p.model);
  v("steel.ring_section", p.steel.ring_section);
}
template <class P, class V> requires ParameterOf<P, RubberStageInputs>
void VisitFields(P& p, V&& v) { v("hold_down_ring", p.hold_down_ring), v("guide_ring", p.guide_ring); }

template <class P, class V> requires ParameterOf<P, FitLinerStageInputs>
void VisitFields(P& p, V&& v) {
  v("rope.tension", p.rope_tension_N), v("liner.pulltest", p.pulltest);
  v("liner.pulltest_geometry", p.pulltest_geometry);
}

template <class P, class V> requires ParameterOf<P, CombineStageInputs>
void VisitFields(P& p, V&& v) {
  v("guide_ring.position", p.guide_ring_position_rad), v("guide_ring.steel.feet", p.guide_ring_feet);
  v("hold_down_ring.lever", p.lever_m), v("hold_down_ring.insert_radius", p.insert_radius_m);
  v("hold_down_ring.insert_height", p.insert_height_m), v("hold_down_ring.insert_normal", p.insert_normal_rad);
  v("hold_down_ring.steel_stiffness", p.steel_stiffness_N_per_m), v("grip.joint_c", p.p_AC_1);
  v("bull_wheel.rope_radius", p.rope_radius_m), v("bull_wheel.entry.lift", p.entry_lift_m);
}

template <class P, class V> requires ParameterOf<P, FatigueStageInputs>
void VisitFields(P& p, V&& v) {
  v("fatigue", p.fatigue), v("grip.section_aa.designation", p.section_designation);
  v("grip.section_aa.K_t_normal", p.section_K_t_normal), v("load_cases.id", p.load_case_ids);
  v("load_cases.description", p.load_case_descriptions);
}

// The stage's declaration with its inputs_text: the canonical text of
// Inputs::From(installation) (of the run's load case, for a stage run per load case).
template <class Inputs>
StageDescriptor WithInputs(StageDescriptor stage) {
  stage.inputs_text = [](const Installation& installation, const StageInputs& run) {
    if constexpr (requires { Inputs::From(installation, 0); }) {
      if (!run.load_case_id) throw std::logic_error("stage inputs: no load case given");
      return CanonicalText(Inputs::From(installation, *run.load_case_id));
    } else {
      return CanonicalText(Inputs::From(installation));
    }
  };
  return stage;
}

}  // namespace simchair
