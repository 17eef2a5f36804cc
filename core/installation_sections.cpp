// The readers of the installation file's sections for the carrier and its
// path: [installation], [rope], [bull_wheel], [liner], [grip] (with its
// section A-A), [hanger_chair], [seats]; and the angle check the other
// section groups share. core/installation.cpp's Read calls them in dependency
// order; each checks its own keys. The rings' sections are in
// installation_ring_sections.cpp, the simulation, load cases and fatigue in
// installation_case_sections.cpp.
#include "core/installation_sections.h"

#include <filesystem>
#include <utility>

#include "core/units.h"

namespace simchair::installation_toml {
namespace {

// Default [bull_wheel.entry] transition_length: the reference's grip jaw length.
constexpr double kDefaultTransitionLength_m = 0.30;

}  // namespace

void FailOnProblems(const TableReader& reader, const std::vector<ParameterProblem>& problems,
                    const std::string& not_yet_read) {
  for (const ParameterProblem& p : problems)
    if (not_yet_read.empty() || p.key.rfind(not_yet_read, 0) != 0) reader.Fail(p.key, p.message);
}

void CheckAngle(TableReader& reader, const std::string& key, double value_deg, double lo, double hi) {
  if (value_deg < lo || value_deg > hi)
    reader.Fail(key, "got " + Format(value_deg) + " deg, expected an angle in [" + Format(lo) + ", " +
                         Format(hi) + "] deg");
}

// [grip.section_aa] in its table form: the centre and the stress-carrying
// section (designation or explicit properties) with its notch factors.
GripSectionParameters ReadGripSection(TableReader& t, Eigen::Vector3d* centre) {
  GripSectionParameters s;
  s.described = true;
  s.where = t.file() + ": grip.section_aa";
  *centre = t.Vector3("centre");
  const char* explicit_keys[] = {"area", "I_x", "I_y", "W_x", "W_y", "W_t", "shear_area_x", "shear_area_y"};
  const char* given = nullptr;
  for (const char* key : explicit_keys)
    if (t.Has(key) && given == nullptr) given = key;
  const char* forms = "designation = \"ROUND D\", \"CHS DxT\" or \"RECT BxH\" (mm, B along x1, H along y1), "
                      "or the explicit properties area, W_x, W_y, W_t, shear_area_x, shear_area_y (m^2, m^3)";
  if (t.Has("designation") && given != nullptr)
    t.Fail(given, std::string("expected either a designation or explicit properties, not both: ") + forms);
  if (t.Has("designation")) {
    s.designation = t.String("designation");
  } else {
    if (given == nullptr) t.Fail("designation", std::string("missing; expected ") + forms);
    s.area_m2 = t.Number("area");
    s.W_x_m3 = t.Number("W_x");
    s.W_y_m3 = t.Number("W_y");
    s.W_t_m3 = t.Number("W_t");
    s.shear_area_x_m2 = t.Number("shear_area_x");
    s.shear_area_y_m2 = t.Number("shear_area_y");
    // 0 in the value is "not given", so a given 0 is the file's to refuse.
    s.I_x_m4 = t.NumberOr("I_x", 0.0, Sign::kPositive);
    s.I_y_m4 = t.NumberOr("I_y", 0.0, Sign::kPositive);
  }
  s.K_t_normal = t.NumberOr("K_t_normal", 1.0);
  s.K_t_shear = t.NumberOr("K_t_shear", 1.0);
  FailOnProblems(t, Problems(s));
  t.Finish();
  return s;
}

// [installation]
void ReadInstallationName(TableReader r, Installation* inst) {
  inst->name = r.String("name");
  r.Finish();
}

// [rope]; a speed outside the usual band is a warning, not an error.
void ReadRope(TableReader r, const std::string& file_name, Installation* inst) {
  inst->rope.diameter_m = r.Number("diameter");
  inst->rope.tension_N = r.Number("tension");
  inst->rope.speed_m_per_s = r.Number("speed");
  inst->rope.speeds_m_per_s = r.Numbers("speeds", Sign::kAny, 1);
  FailOnProblems(r, Problems(inst->rope));
  auto check_speed = [&](const std::string& key, double v) {
    if (std::string warning = CheckRopeSpeed(v, file_name + ": " + r.KeyPath(key)); !warning.empty())
      inst->warnings.push_back(std::move(warning));
  };
  check_speed("speed", inst->rope.speed_m_per_s);
  const std::vector<double>& speeds = inst->rope.speeds_m_per_s;
  for (std::size_t i = 0; i < speeds.size(); ++i) check_speed("speeds[" + std::to_string(i) + "]", speeds[i]);
  r.Finish();
}

// [bull_wheel] and [bull_wheel.entry] (docs/dynamics.md "Entry and exit").
void ReadBullWheel(TableReader r, Installation* inst) {
  inst->bull_wheel.rope_radius_m = r.Number("rope_radius");
  const double wrap_deg = r.Number("wrap_angle_deg", Sign::kPositive);
  CheckAngle(r, "wrap_angle_deg", wrap_deg, 1.0, 360.0);
  inst->bull_wheel.wrap_angle_rad = wrap_deg * kDegree;
  inst->bull_wheel.straight_before_m = r.Number("straight_before");
  inst->bull_wheel.straight_after_m = r.Number("straight_after");
  TableReader entry = r.Sub("entry");
  inst->bull_wheel.entry_lift_m = entry.Number("lift");
  inst->bull_wheel.entry_ramp_length_m = entry.Number("ramp_length");
  const std::string switch_name = entry.Has("switch") ? entry.String("switch") : "momentum";
  if (switch_name == "momentum") inst->bull_wheel.entry_switch = BullWheelParameters::Switch::kMomentum;
  else if (switch_name == "paper") inst->bull_wheel.entry_switch = BullWheelParameters::Switch::kPaper;
  else entry.Fail("switch", "got \"" + switch_name + "\", expected \"momentum\" or \"paper\"");
  // The paper's switch is sudden by definition: without the key its transition is 0.
  const bool paper = inst->bull_wheel.entry_switch == BullWheelParameters::Switch::kPaper;
  inst->bull_wheel.entry_transition_length_m = entry.NumberOr("transition_length", paper ? 0.0 : kDefaultTransitionLength_m);
  FailOnProblems(r, Problems(inst->bull_wheel));
  entry.Finish();
  r.Finish();
}

// [liner]: the pull test's files relative to the installation file.
void ReadLiner(TableReader r, const std::filesystem::path& base, Installation* inst) {
  inst->liner.pulltest = std::filesystem::absolute(base / r.String("pulltest")).lexically_normal();
  inst->liner.pulltest_geometry = std::filesystem::absolute(base / r.String("pulltest_geometry")).lexically_normal();
  for (const auto& [key, path] : {std::pair{"pulltest", inst->liner.pulltest},
                                  std::pair{"pulltest_geometry", inst->liner.pulltest_geometry}}) {
    if (!std::filesystem::is_regular_file(path))
      r.Fail(key, "the file " + path.string() + " does not exist (paths are relative to the installation file)");
  }
  inst->liner.torsion_stiffness_Nm_per_rad = r.Number("torsion_stiffness");
  inst->liner.torsion_damping_Nms_per_rad = r.Number("torsion_damping");
  inst->liner.rope_torsion_stiffness_Nm_per_rad = r.Number("rope_torsion_stiffness");
  inst->liner.rope_torsion_damping_Nms_per_rad = r.Number("rope_torsion_damping");
  inst->liner.swing_damping_Nms_per_rad = r.Number("swing_damping");
  FailOnProblems(r, Problems(inst->liner));
  r.Finish();
}

// [grip] (body 1) and its section A-A.
void ReadGrip(TableReader r, const std::string& file_name, Installation* inst) {
  inst->grip.mass_kg = r.Number("mass");
  inst->grip.p_AG1_1 = r.Vector3("centre_of_mass");
  inst->grip.I_G1_1 = r.Vector3("inertia").asDiagonal();
  inst->grip.p_AC_1 = r.Vector3("joint_c");
  // section_aa: the centre [x, y, z] alone (the original form), or a table
  // with the centre and the section's shape for the stresses.
  if (const toml::node& aa = r.Node("section_aa"); aa.is_table()) {
    TableReader t(*aa.as_table(), "grip.section_aa", file_name);
    inst->grip.section_aa = ReadGripSection(t, &inst->grip.p_AS_1);
  } else {
    inst->grip.p_AS_1 = r.Vector3("section_aa");
  }
  // The section's problems are ReadGripSection's, with its table's path.
  FailOnProblems(r, Problems(inst->grip));
  r.Finish();
}

// [hanger_chair] (body 2 without payload).
void ReadHangerChair(TableReader r, Installation* inst) {
  inst->hanger_chair.mass_kg = r.Number("mass");
  inst->hanger_chair.p_CG2_2 = r.Vector3("centre_of_mass");
  inst->hanger_chair.I_G2_2 = r.Vector3("inertia").asDiagonal();
  FailOnProblems(r, Problems(inst->hanger_chair));
  r.Finish();
}

// [seats].
void ReadSeats(TableReader r, Installation* inst) {
  inst->seats.lateral_m = r.Numbers("lateral", Sign::kAny, 1);
  inst->seats.height_m = r.Number("height");
  inst->seats.forward_m = r.Number("forward");
  inst->seats.passenger_inertia_kgm2 = r.Vector3("passenger_inertia").asDiagonal();
  FailOnProblems(r, Problems(inst->seats));
  r.Finish();
}

}  // namespace simchair::installation_toml
