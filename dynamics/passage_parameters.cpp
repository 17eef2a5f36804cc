#include "dynamics/passage_parameters.h"

namespace simchair {

PassageParameters PassageParameters::From(const Installation& installation, int load_case_id) {
  return From(installation, installation.FindLoadCase(load_case_id));
}

PassageParameters PassageParameters::From(const Installation& installation, const LoadCase& lc) {
  const Installation& in = installation;
  PassageParameters s;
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
  s.source = in.source;
  return s;
}

}  // namespace simchair
