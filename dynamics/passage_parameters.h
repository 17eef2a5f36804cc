// What one passage reads of the installation (paper Eqs. 3-7, Figs. 3-4):
// the carrier's bodies and seats, the path around the bull wheel, the liner's
// restraints, where the rings sit, how deep and how lossy their rubber is
// (the curves come in the tables), the load case run, the section A-A and
// the integrator's controls -- cut from the installation, nothing else. The
// passage (dynamics/passage_simulation.h) is built from this value alone, so
// that it is also the simulate stage's inputs value and the content of its
// input hash (stages/stage_inputs.h): a field the passage reads is in the
// value and so in the hash. Field lists with the installation's key names
// (core/parameter_fields.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/parameter_fields.h"

namespace simchair {

struct PassageParameters {
  BullWheelParameters bull_wheel;
  struct Liner {
    double torsion_stiffness_Nm_per_rad = 0.0, torsion_damping_Nms_per_rad = 0.0;
    double rope_torsion_stiffness_Nm_per_rad = 0.0, rope_torsion_damping_Nms_per_rad = 0.0;
    double swing_damping_Nms_per_rad = 0.0;
  } liner;
  GripParameters grip;
  HangerChairParameters hanger_chair;
  SeatParameters seats;
  struct LossyRubber {
    std::string name;
    double loss_factor = 0.0;
  };
  struct HoldDownRing {
    double lever_m = 0.0, insert_radius_m = 0.0, insert_height_m = 0.0, insert_normal_rad = 0.0;
    double lead_in_angle_rad = 0.0, insert_thickness_m = 0.0;
    LossyRubber rubber;
  } hold_down_ring;
  struct GuideRing {
    double contact_height_m = 0.0, lead_in_angle_rad = 0.0, arm_radius_m = 0.0, cushion_thickness_m = 0.0;
    double steel_radius_m = 0.0, steel_height_m = 0.0;
    std::string steel_ring_section;
    LossyRubber rubber;
  } guide_ring;
  struct Case {  // the load case run, without its description
    int id = 0;
    double total_mass_kg = 0.0, phi0_rad = 0.0;
    std::vector<PayloadItem> payload;
  } load_case;
  SimulationControls simulation;
  std::filesystem::path source;  // the installation file, for messages; in no hash
  // InputError naming the load cases there are when the id is not one.
  static PassageParameters From(const Installation& installation, int load_case_id);
  static PassageParameters From(const Installation& installation, const LoadCase& load_case);
};

template <class P, class V> requires ParameterOf<P, PassageParameters::Liner>
void VisitFields(P& p, V&& v) {
  v("torsion_stiffness", p.torsion_stiffness_Nm_per_rad), v("torsion_damping", p.torsion_damping_Nms_per_rad);
  v("rope_torsion_stiffness", p.rope_torsion_stiffness_Nm_per_rad);
  v("rope_torsion_damping", p.rope_torsion_damping_Nms_per_rad), v("swing_damping", p.swing_damping_Nms_per_rad);
}
template <class P, class V> requires ParameterOf<P, PassageParameters::LossyRubber>
void VisitFields(P& p, V&& v) { v("name", p.name), v("loss_factor", p.loss_factor); }
template <class P, class V> requires ParameterOf<P, PassageParameters::HoldDownRing>
void VisitFields(P& p, V&& v) {
  v("lever", p.lever_m), v("insert_radius", p.insert_radius_m), v("insert_height", p.insert_height_m);
  v("insert_normal", p.insert_normal_rad), v("lead_in_angle", p.lead_in_angle_rad);
  v("insert_thickness", p.insert_thickness_m), v("rubber", p.rubber);
}
template <class P, class V> requires ParameterOf<P, PassageParameters::GuideRing>
void VisitFields(P& p, V&& v) {
  v("contact_height", p.contact_height_m), v("lead_in_angle", p.lead_in_angle_rad), v("arm_radius", p.arm_radius_m);
  v("cushion.thickness", p.cushion_thickness_m), v("steel.radius", p.steel_radius_m);
  v("steel.height", p.steel_height_m), v("steel.ring_section", p.steel_ring_section), v("rubber", p.rubber);
}
template <class P, class V> requires ParameterOf<P, PassageParameters::Case>
void VisitFields(P& p, V&& v) {
  v("id", p.id), v("total_mass", p.total_mass_kg), v("phi0", p.phi0_rad), v("payload", p.payload);
}
template <class P, class V> requires ParameterOf<P, PassageParameters>
void VisitFields(P& p, V&& v) {
  v("bull_wheel", p.bull_wheel), v("liner", p.liner), v("grip", p.grip), v("hanger_chair", p.hanger_chair);
  v("seats", p.seats), v("hold_down_ring", p.hold_down_ring), v("guide_ring", p.guide_ring);
  v("load_case", p.load_case), v("simulation", p.simulation);
}

}  // namespace simchair
