// The checks of the carrier's and its path's parameter types
// (core/parameter_checks.h): [rope], [bull_wheel] with its entry, [liner],
// [grip] with its section A-A, [hanger_chair], [seats]. The rubber and ring
// types are in parameter_checks.cpp.
#include <string>
#include <utility>
#include <vector>

#include "core/parameter_checks.h"
#include "core/parameter_problem_list.h"

namespace simchair {
using parameter_checks::ProblemList;
using parameter_checks::ValueText;

std::vector<ParameterProblem> Problems(const RopeParameters& rope) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("diameter", rope.diameter_m);
  c.Positive("tension", rope.tension_N);
  c.Positive("speed", rope.speed_m_per_s);
  const std::vector<double>& speeds = rope.speeds_m_per_s;
  if (speeds.empty()) c.Fail("speeds", "got 0 values, expected at least 1");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const std::string key = "speeds[" + std::to_string(i) + "]";
    if (!c.Positive(key, speeds[i])) continue;
    // Each speed is one passage folder (simulate/lcN_vV/): twice would be two
    // passages writing one folder.
    for (std::size_t j = 0; j < i; ++j)
      if (speeds[j] == speeds[i]) {
        c.Fail(key, "got " + ValueText(speeds[i]) + " m/s, also speeds[" + std::to_string(j) +
                        "]; expected each speed once");
        break;
      }
  }
  return out;
}

std::vector<ParameterProblem> Problems(const BullWheelParameters& wheel) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  const bool radius = c.Positive("rope_radius", wheel.rope_radius_m);
  c.NonNegative("straight_before", wheel.straight_before_m);
  c.NonNegative("straight_after", wheel.straight_after_m);
  c.NonNegative("entry.lift", wheel.entry_lift_m);
  const bool ramp = c.Positive("entry.ramp_length", wheel.entry_ramp_length_m);
  const double transition = wheel.entry_transition_length_m;
  const bool finite_transition = c.NonNegative("entry.transition_length", transition);
  if (finite_transition && wheel.entry_switch == BullWheelParameters::Switch::kPaper && transition > 0.0)
    c.Fail("entry.transition_length", "got " + ValueText(transition) +
                                          " m with switch = \"paper\": the paper's switch is sudden, expected 0 "
                                          "(or switch = \"momentum\" for a finite transition)");
  // The wrap angle's own range is the reader's (degrees); an arc needs one > 0.
  if (!radius || !(wheel.wrap_angle_rad > 0.0)) return out;
  const double arc_m = wheel.rope_radius_m * wheel.wrap_angle_rad;
  if (ramp && 2.0 * wheel.entry_ramp_length_m > arc_m)
    c.Fail("entry.ramp_length", "got " + ValueText(wheel.entry_ramp_length_m) +
                                    " m, expected at most half the arc on the wheel (" + ValueText(arc_m / 2) + " m)");
  if (finite_transition && transition > arc_m)
    c.Fail("entry.transition_length", "got " + ValueText(transition) + " m, expected at most the arc on the wheel (" +
                                          ValueText(arc_m) + " m)");
  return out;
}

std::vector<ParameterProblem> Problems(const LinerParameters& liner) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.NonNegative("torsion_stiffness", liner.torsion_stiffness_Nm_per_rad);
  c.NonNegative("torsion_damping", liner.torsion_damping_Nms_per_rad);
  c.NonNegative("rope_torsion_stiffness", liner.rope_torsion_stiffness_Nm_per_rad);
  c.NonNegative("rope_torsion_damping", liner.rope_torsion_damping_Nms_per_rad);
  c.NonNegative("swing_damping", liner.swing_damping_Nms_per_rad);
  return out;
}

std::vector<ParameterProblem> Problems(const GripSectionParameters& section) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  if (!section.described) return out;
  if (section.designation.empty()) {
    c.Positive("area", section.area_m2);
    c.Positive("W_x", section.W_x_m3);
    c.Positive("W_y", section.W_y_m3);
    c.Positive("W_t", section.W_t_m3);
    c.Positive("shear_area_x", section.shear_area_x_m2);
    c.Positive("shear_area_y", section.shear_area_y_m2);
    // 0: not given (optional, for the record); given, the reader asks for > 0.
    c.NonNegative("I_x", section.I_x_m4);
    c.NonNegative("I_y", section.I_y_m4);
  }
  for (const auto& [key, value] : {std::pair{"K_t_normal", section.K_t_normal}, std::pair{"K_t_shear", section.K_t_shear}})
    if (!(value >= 1.0)) c.Fail(key, "got " + ValueText(value) + ", expected a stress concentration factor >= 1 (default 1)");
  return out;
}

std::vector<ParameterProblem> Problems(const GripParameters& grip) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("mass", grip.mass_kg);
  c.PrincipalInertia("inertia", grip.I_G1_1);
  c.Nested("section_aa", Problems(grip.section_aa));
  return out;
}

std::vector<ParameterProblem> Problems(const HangerChairParameters& hanger_chair) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("mass", hanger_chair.mass_kg);
  c.PrincipalInertia("inertia", hanger_chair.I_G2_2);
  return out;
}

std::vector<ParameterProblem> Problems(const SeatParameters& seats) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  if (seats.lateral_m.empty()) c.Fail("lateral", "got 0 values, expected at least 1");
  for (std::size_t i = 0; i < seats.lateral_m.size(); ++i)
    c.Finite("lateral[" + std::to_string(i) + "]", seats.lateral_m[i]);
  c.Finite("height", seats.height_m);
  c.Finite("forward", seats.forward_m);
  c.PrincipalInertia("passenger_inertia", seats.passenger_inertia_kgm2);
  return out;
}

template void Validate(const RopeParameters&, const std::string&);
template void Validate(const BullWheelParameters&, const std::string&);
template void Validate(const LinerParameters&, const std::string&);
template void Validate(const GripSectionParameters&, const std::string&);
template void Validate(const GripParameters&, const std::string&);
template void Validate(const HangerChairParameters&, const std::string&);
template void Validate(const SeatParameters&, const std::string&);

}  // namespace simchair
