// One reader per section of the installation file (core/installation.cpp's
// Read calls them in dependency order); each checks its own keys.
#include "core/installation_sections.h"

#include <filesystem>
#include <numbers>

#include "core/ring_placement.h"
#include "core/units.h"

namespace simchair::installation_toml {
namespace {

// Default [bull_wheel.entry] transition_length: the reference's grip jaw length.
constexpr double kDefaultTransitionLength_m = 0.30;

}  // namespace

RubberMaterial ReadRubber(TableReader reader, const std::string& name) {
  RubberMaterial rubber;
  rubber.name = name;
  const std::string model = reader.String("model");
  if (model == "neo-hookean") {
    rubber.model = RubberMaterial::Model::kNeoHookean;
  } else if (model == "mooney-rivlin") {
    rubber.model = RubberMaterial::Model::kMooneyRivlin;
  } else {
    reader.Fail("model", "got \"" + model + "\", expected \"neo-hookean\" or \"mooney-rivlin\"");
  }
  rubber.c10_Pa = reader.Number("c10", Sign::kPositive);
  if (rubber.model == RubberMaterial::Model::kMooneyRivlin) {
    rubber.c01_Pa = reader.Number("c01", Sign::kNonNegative);
  }
  rubber.bulk_modulus_Pa = reader.Number("bulk_modulus", Sign::kPositive);
  if (rubber.bulk_modulus_Pa < kMinimumBulkToShearModulus * rubber.ShearModulus_Pa())
    reader.Fail("bulk_modulus", "got " + Format(rubber.bulk_modulus_Pa) +
                                    " Pa, expected a nearly incompressible rubber: at least 10 x the shear "
                                    "modulus 2 (c10 + c01) = " + Format(rubber.ShearModulus_Pa()) + " Pa");
  reader.Finish();
  return rubber;
}

RubberModelControls ReadModelControls(std::optional<TableReader> reader, double thickness_m) {
  RubberModelControls controls;
  // Defaults from the rubber mesh study (docs/rubber-model.md): 0.15 % on the
  // insert force against a mesh twice as fine at the contact.
  controls.element_size_m = thickness_m / 4.0;
  controls.contact_element_size_m = thickness_m / 10.0;
  controls.max_depth_fraction = 0.4;
  controls.depth_increments = 10;
  if (!reader) return controls;
  controls.element_size_m = reader->NumberOr("element_size", controls.element_size_m, Sign::kPositive);
  controls.contact_element_size_m =
      reader->NumberOr("contact_element_size", controls.contact_element_size_m, Sign::kPositive);
  controls.max_depth_fraction = reader->NumberOr("max_depth_fraction", controls.max_depth_fraction, Sign::kPositive);
  if (controls.max_depth_fraction >= 0.9)
    reader->Fail("max_depth_fraction", "got " + Format(controls.max_depth_fraction) +
                                           ", expected a fraction of the rubber thickness below 0.9");
  controls.depth_increments = reader->IntegerOr("depth_increments", controls.depth_increments,
                                                RubberModelControls::kMinimumDepthIncrements,
                                                RubberModelControls::kMaximumDepthIncrements);
  if (reader->Has("profile")) {
    const toml::array& points = reader->Array("profile");
    if (points.size() < 3) reader->Fail("profile", "got " + std::to_string(points.size()) +
                                                       " points, expected a polygon of at least 3 [x, y] points (m)");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string key = "profile[" + std::to_string(i) + "]";
      const toml::array* xy = points[i].as_array();
      if (xy == nullptr || xy->size() != 2)
        reader->Fail(key, "got " + Describe(points[i]) + ", expected a point [x, y] (m)");
      controls.profile_m.emplace_back(reader->CheckedNumber((*xy)[0], key + "[0]", Sign::kAny),
                                      reader->CheckedNumber((*xy)[1], key + "[1]", Sign::kAny));
    }
  }
  reader->Finish();
  return controls;
}

// The rings are placed by their position on the wheel (core/ring_placement.h);
// the contact angles are derived from it, so a file must not give them too.
void RefuseContactAngle(TableReader& reader, const std::string& placed_by) {
  if (!reader.Has("contact_angle_deg")) return;
  reader.Fail("contact_angle_deg", "no longer an input (value " + Describe(reader.Node("contact_angle_deg")) +
                                       "): the ring is placed on the wheel by " + placed_by +
                                       ", and its contact angle is derived from that (`simchair check` prints it)");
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
    s.area_m2 = t.Number("area", Sign::kPositive);
    s.W_x_m3 = t.Number("W_x", Sign::kPositive);
    s.W_y_m3 = t.Number("W_y", Sign::kPositive);
    s.W_t_m3 = t.Number("W_t", Sign::kPositive);
    s.shear_area_x_m2 = t.Number("shear_area_x", Sign::kPositive);
    s.shear_area_y_m2 = t.Number("shear_area_y", Sign::kPositive);
    s.I_x_m4 = t.NumberOr("I_x", 0.0, Sign::kPositive);
    s.I_y_m4 = t.NumberOr("I_y", 0.0, Sign::kPositive);
  }
  for (const auto& [key, value] : {std::pair{"K_t_normal", &s.K_t_normal}, std::pair{"K_t_shear", &s.K_t_shear}}) {
    *value = t.NumberOr(key, 1.0);
    if (!(*value >= 1.0))
      t.Fail(key, "got " + Format(*value) + ", expected a stress concentration factor >= 1 (default 1)");
  }
  t.Finish();
  return s;
}

// [fatigue]: S-N curve, partial factors and the load spectrum (after the
// load cases, which the spectrum names).
FatigueParameters ReadFatigue(TableReader r, const Installation& inst) {
  FatigueParameters f;
  f.present = true;
  f.where = r.file() + ": fatigue";
  if (!inst.grip.section_aa.described)
    r.Fail("spectrum", "a fatigue assessment needs the section: write grip.section_aa as a table "
                       "([grip.section_aa] with centre and a designation or explicit properties)");
  if (r.Has("delta_sigma_c") == r.Has("sn_points"))
    r.Fail("delta_sigma_c", "expected exactly one of delta_sigma_c (Pa at 2e6 cycles, EN 1993-1-9 detail "
                            "category) and sn_points ([[cycles, range_Pa], ...])");
  if (r.Has("delta_sigma_c")) {
    f.delta_sigma_C_Pa = r.Number("delta_sigma_c", Sign::kPositive);
    f.m1 = r.NumberOr("m1", 3.0, Sign::kPositive);
    f.m2 = r.NumberOr("m2", 5.0, Sign::kPositive);
    f.knee_cycles = r.NumberOr("knee_cycles", 5e6, Sign::kPositive);
    f.cutoff_cycles = r.NumberOr("cutoff_cycles", 1e8, Sign::kPositive);
    if (!(f.knee_cycles >= 2e6))
      r.Fail("knee_cycles", "got " + Format(f.knee_cycles) + ", expected at least 2e6 (EN 1993-1-9: 5e6)");
    if (!(f.cutoff_cycles > f.knee_cycles))
      r.Fail("cutoff_cycles", "got " + Format(f.cutoff_cycles) + ", expected more than knee_cycles = " +
                                  Format(f.knee_cycles) + " (EN 1993-1-9: 1e8)");
  } else {
    const toml::array& points = r.Array("sn_points");
    if (points.size() < 2)
      r.Fail("sn_points", "got " + std::to_string(points.size()) + " points, expected at least 2 [cycles, range_Pa]");
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string key = "sn_points[" + std::to_string(i) + "]";
      const toml::array* pair = points[i].as_array();
      if (pair == nullptr || pair->size() != 2)
        r.Fail(key, "got " + Describe(points[i]) + ", expected [cycles, range_Pa]");
      const double n = r.CheckedNumber((*pair)[0], key + "[0]", Sign::kPositive);
      const double range = r.CheckedNumber((*pair)[1], key + "[1]", Sign::kPositive);
      if (i > 0 && !(n > f.sn_points.back().first && range < f.sn_points.back().second))
        r.Fail(key, "got [" + Format(n) + ", " + Format(range) + "], expected more cycles and a smaller range "
                    "than the point before (a falling S-N curve)");
      f.sn_points.emplace_back(n, range);
    }
  }
  f.partial_factor = r.NumberOr("partial_factor", 1.0, Sign::kPositive);
  f.load_factor = r.NumberOr("load_factor", 1.0, Sign::kPositive);
  f.passages_per_hour = r.Number("passages_per_hour", Sign::kPositive);
  f.hours_per_year = r.Number("hours_per_year", Sign::kPositive);
  if (f.hours_per_year > 8784.0)
    r.Fail("hours_per_year", "got " + Format(f.hours_per_year) + ", expected at most 8784 (a leap year)");
  f.design_life_years = r.NumberOr("design_life_years", 40.0, Sign::kPositive);
  const toml::array& spectrum = r.Array("spectrum");
  if (spectrum.empty()) r.Fail("spectrum", "got an empty array, expected { load_case, speed, share } items");
  double sum = 0.0;
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const std::string path = "fatigue.spectrum[" + std::to_string(i) + "]";
    if (!spectrum[i].is_table())
      r.Fail("spectrum[" + std::to_string(i) + "]", "got " + Describe(spectrum[i]) +
                                                    ", expected { load_case = id, speed = m/s, share = 0..1 }");
    TableReader e(*spectrum[i].as_table(), path, r.file());
    FatigueSpectrumEntry entry;
    entry.load_case_id = e.Integer("load_case", 0, 1000000);
    bool known = false;
    std::string ids;
    for (const LoadCase& lc : inst.load_cases) {
      known = known || lc.id == entry.load_case_id;
      ids += (ids.empty() ? "" : ", ") + std::to_string(lc.id);
    }
    if (!known) e.Fail("load_case", "got " + std::to_string(entry.load_case_id) + ", expected a load case id (" + ids + ")");
    // Not checked against rope.speeds here: a sweep or `run --speeds` may
    // simulate other speeds; `simchair run` skips the fatigue stage with a
    // warning naming the entry when its passage was not simulated.
    entry.speed_m_per_s = e.Number("speed", Sign::kPositive);
    entry.share = e.Number("share", Sign::kNonNegative);
    if (entry.share > 1.0) e.Fail("share", "got " + Format(entry.share) + ", expected a share of passages 0..1");
    for (const FatigueSpectrumEntry& other : f.spectrum)
      if (other.load_case_id == entry.load_case_id && other.speed_m_per_s == entry.speed_m_per_s)
        e.Fail("load_case", "load case " + std::to_string(entry.load_case_id) + " at " + Format(entry.speed_m_per_s) +
                                " m/s is in the spectrum twice; expected each load case and speed once");
    e.Finish();
    sum += entry.share;
    f.spectrum.push_back(entry);
  }
  if (std::abs(sum - 1.0) > 1e-6)
    r.Fail("spectrum", "the shares sum to " + Format(sum) + ", expected 1 (within 1e-6): every passage has one "
                       "load case and speed");
  r.Finish();
  return f;
}

// [installation]
void ReadInstallationName(TableReader r, Installation* inst) {
  inst->name = r.String("name");
  r.Finish();
}

// [rope]; a speed outside the usual band is a warning, not an error.
void ReadRope(TableReader r, const std::string& file_name, Installation* inst) {
  inst->rope.diameter_m = r.Number("diameter", Sign::kPositive);
  inst->rope.tension_N = r.Number("tension", Sign::kPositive);
  inst->rope.speed_m_per_s = r.Number("speed", Sign::kPositive);
  inst->rope.speeds_m_per_s = r.Numbers("speeds", Sign::kPositive, 1);
  auto check_speed = [&](const std::string& key, double v) {
    if (std::string warning = CheckRopeSpeed(v, file_name + ": " + r.KeyPath(key)); !warning.empty())
      inst->warnings.push_back(std::move(warning));
  };
  check_speed("speed", inst->rope.speed_m_per_s);
  for (std::size_t i = 0; i < inst->rope.speeds_m_per_s.size(); ++i)
    check_speed("speeds[" + std::to_string(i) + "]", inst->rope.speeds_m_per_s[i]);
  r.Finish();
}

// [bull_wheel] and [bull_wheel.entry] (docs/dynamics.md "Entry and exit").
void ReadBullWheel(TableReader r, Installation* inst) {
  inst->bull_wheel.rope_radius_m = r.Number("rope_radius", Sign::kPositive);
  const double wrap_deg = r.Number("wrap_angle_deg", Sign::kPositive);
  CheckAngle(r, "wrap_angle_deg", wrap_deg, 1.0, 360.0);
  inst->bull_wheel.wrap_angle_rad = wrap_deg * kDegree;
  inst->bull_wheel.straight_before_m = r.Number("straight_before", Sign::kNonNegative);
  inst->bull_wheel.straight_after_m = r.Number("straight_after", Sign::kNonNegative);
  TableReader entry = r.Sub("entry");
  inst->bull_wheel.entry_lift_m = entry.Number("lift", Sign::kNonNegative);
  inst->bull_wheel.entry_ramp_length_m = entry.Number("ramp_length", Sign::kPositive);
  const std::string switch_name = entry.Has("switch") ? entry.String("switch") : "momentum";
  if (switch_name == "momentum") inst->bull_wheel.entry_switch = BullWheelParameters::Switch::kMomentum;
  else if (switch_name == "paper") inst->bull_wheel.entry_switch = BullWheelParameters::Switch::kPaper;
  else entry.Fail("switch", "got \"" + switch_name + "\", expected \"momentum\" or \"paper\"");
  // The paper's switch is sudden by definition: without the key its transition is 0.
  const bool paper = inst->bull_wheel.entry_switch == BullWheelParameters::Switch::kPaper;
  inst->bull_wheel.entry_transition_length_m =
      entry.NumberOr("transition_length", paper ? 0.0 : kDefaultTransitionLength_m, Sign::kNonNegative);
  if (paper && inst->bull_wheel.entry_transition_length_m > 0.0)
    entry.Fail("transition_length", "got " + Format(inst->bull_wheel.entry_transition_length_m) +
                                        " m with switch = \"paper\": the paper's switch is sudden, expected 0 "
                                        "(or switch = \"momentum\" for a finite transition)");
  const double arc_m = inst->bull_wheel.rope_radius_m * inst->bull_wheel.wrap_angle_rad;
  if (2.0 * inst->bull_wheel.entry_ramp_length_m > arc_m)
    entry.Fail("ramp_length", "got " + Format(inst->bull_wheel.entry_ramp_length_m) +
                                  " m, expected at most half the arc on the wheel (" + Format(arc_m / 2) + " m)");
  if (inst->bull_wheel.entry_transition_length_m > arc_m)
    entry.Fail("transition_length", "got " + Format(inst->bull_wheel.entry_transition_length_m) +
                                        " m, expected at most the arc on the wheel (" + Format(arc_m) + " m)");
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
  inst->liner.torsion_stiffness_Nm_per_rad = r.Number("torsion_stiffness", Sign::kNonNegative);
  inst->liner.torsion_damping_Nms_per_rad = r.Number("torsion_damping", Sign::kNonNegative);
  inst->liner.rope_torsion_stiffness_Nm_per_rad = r.Number("rope_torsion_stiffness", Sign::kNonNegative);
  inst->liner.rope_torsion_damping_Nms_per_rad = r.Number("rope_torsion_damping", Sign::kNonNegative);
  inst->liner.swing_damping_Nms_per_rad = r.Number("swing_damping", Sign::kNonNegative);
  r.Finish();
}

// [grip] (body 1) and its section A-A.
void ReadGrip(TableReader r, const std::string& file_name, Installation* inst) {
  inst->grip.mass_kg = r.Number("mass", Sign::kPositive);
  inst->grip.p_AG1_1 = r.Vector3("centre_of_mass");
  inst->grip.I_G1_1 = r.PrincipalInertia("inertia");
  inst->grip.p_AC_1 = r.Vector3("joint_c");
  // section_aa: the centre [x, y, z] alone (the original form), or a table
  // with the centre and the section's shape for the stresses.
  if (const toml::node& aa = r.Node("section_aa"); aa.is_table()) {
    TableReader t(*aa.as_table(), "grip.section_aa", file_name);
    inst->grip.section_aa = ReadGripSection(t, &inst->grip.p_AS_1);
  } else {
    inst->grip.p_AS_1 = r.Vector3("section_aa");
  }
  r.Finish();
}

// [hanger_chair] (body 2 without payload).
void ReadHangerChair(TableReader r, Installation* inst) {
  inst->hanger_chair.mass_kg = r.Number("mass", Sign::kPositive);
  inst->hanger_chair.p_CG2_2 = r.Vector3("centre_of_mass");
  inst->hanger_chair.I_G2_2 = r.PrincipalInertia("inertia");
  r.Finish();
}

// [seats].
void ReadSeats(TableReader r, Installation* inst) {
  inst->seats.lateral_m = r.Numbers("lateral", Sign::kAny, 1);
  inst->seats.height_m = r.Number("height");
  inst->seats.forward_m = r.Number("forward");
  inst->seats.passenger_inertia_kgm2 = r.PrincipalInertia("passenger_inertia");
  r.Finish();
}

// [rubbers.*], by name.
void ReadRubbers(TableReader r, const toml::table& root, Installation* inst) {
  for (const auto& [key, node] : root["rubbers"].ref<toml::table>()) {
    const std::string name(key.str());
    inst->rubbers[name] = ReadRubber(r.Sub(name), name);
  }
  r.Finish();
}

// The [rubbers.*] table a ring's `key` names.
RubberMaterial RubberNamed(TableReader& r, const std::string& key, const Installation& inst) {
  const std::string name = r.String(key);
  const auto it = inst.rubbers.find(name);
  if (it == inst.rubbers.end()) {
    std::string known;
    for (const auto& [n, _] : inst.rubbers) known += (known.empty() ? "" : ", ") + n;
    r.Fail(key, "got \"" + name + "\", expected the name of a [rubbers.*] table (" + known + ")");
  }
  return it->second;
}

// [hold_down_ring], placed on the wheel; its nominal contact angle derived (core/ring_placement.h).
void ReadHoldDownRing(TableReader r, const std::string& file_name, Installation* inst) {
  HoldDownRingParameters& h = inst->hold_down_ring;
  h.lever_m = r.Number("lever", Sign::kPositive);
  RefuseContactAngle(r, "insert_radius, insert_height and insert_normal_deg (m from the wheel axis, m from the "
                        "rope's plane, deg below the horizontal)");
  h.insert_radius_m = r.Number("insert_radius", Sign::kPositive);
  h.insert_height_m = r.Number("insert_height");
  const double normal_deg = r.Number("insert_normal_deg");
  CheckAngle(r, "insert_normal_deg", normal_deg, -90.0, 90.0);
  h.insert_normal_rad = normal_deg * kDegree;
  const double lead_in_deg = r.NumberOr("lead_in_angle_deg", 0.0, Sign::kNonNegative);
  const double wrap_deg = inst->bull_wheel.wrap_angle_rad / kDegree;
  if (lead_in_deg > 0.5 * wrap_deg)
    r.Fail("lead_in_angle_deg", "got " + Format(lead_in_deg) + " deg, expected 0 .. half the wrap angle (" +
                                    Format(0.5 * wrap_deg) + " deg) of wheel angle after the entry");
  h.lead_in_angle_rad = lead_in_deg * kDegree;
  h.head_radius_m = r.Number("head_radius", Sign::kPositive);
  h.insert_thickness_m = r.Number("insert_thickness", Sign::kPositive);
  h.insert_width_m = r.Number("insert_width", Sign::kPositive);
  h.contact_length_m = r.Number("contact_length", Sign::kPositive);
  h.friction = r.Number("friction", Sign::kNonNegative);
  h.rubber = RubberNamed(r, "rubber", *inst);
  h.model = ReadModelControls(r.OptionalSub("model"), h.insert_thickness_m);
  r.Finish();
  try {
    h.contact_angle_rad = NominalHoldDownContactAngle_rad(*inst);
  } catch (const InputError& e) {
    throw InputError(file_name + ": " + e.what());
  }
}

// [guide_ring], [guide_ring.steel], [guide_ring.cushion].
void ReadGuideRing(TableReader r, Installation* inst) {
  GuideRingParameters& g = inst->guide_ring;
  g.contact_height_m = r.Number("contact_height", Sign::kNegative);
  RefuseContactAngle(r, "guide_ring.steel.radius and guide_ring.steel.height (m from the wheel axis, m from the "
                        "rope's plane)");
  g.arm_radius_m = r.Number("arm_radius", Sign::kPositive);
  g.friction = r.Number("friction", Sign::kNonNegative);
  g.rubber = RubberNamed(r, "rubber", *inst);

  TableReader s = r.Sub("steel");
  GuideRingSteelParameters& steel = g.steel;
  steel.radius_m = s.Number("radius", Sign::kPositive);
  steel.height_m = s.Number("height");
  steel.feet = s.Integer("feet", 3, 360);
  steel.foot_length_m = s.Number("foot_length", Sign::kPositive);
  steel.ring_section = s.String("ring_section");
  steel.foot_section = s.String("foot_section");
  steel.youngs_modulus_Pa = s.Number("youngs_modulus", Sign::kPositive);
  steel.shear_modulus_Pa = s.Number("shear_modulus", Sign::kPositive);
  steel.load_points = s.Integer("load_points", 2, 10000);
  steel.elements_per_segment = s.IntegerOr("elements_per_segment", 24, 2, 100000);
  steel.elements_per_foot = s.IntegerOr("elements_per_foot", 4, 1, 100000);
  const std::string support = s.Has("foot_support") ? s.String("foot_support") : "clamped";
  if (support == "clamped") steel.foot_support = GuideRingSteelParameters::FootSupport::kClamped;
  else if (support == "pinned") steel.foot_support = GuideRingSteelParameters::FootSupport::kPinned;
  else s.Fail("foot_support", "got \"" + support + "\", expected \"clamped\" or \"pinned\"");
  s.Finish();

  const double half_segment_deg = 180.0 / steel.feet;
  const double position_deg = r.NumberOr("position_deg", half_segment_deg);
  if (position_deg < 0.0 || position_deg > half_segment_deg)
    r.Fail("position_deg", "got " + Format(position_deg) + " deg, expected a load position from a foot (0) to "
                           "mid-segment (180/feet = " + Format(half_segment_deg) + " deg)");
  g.position_rad = position_deg * kDegree;

  TableReader c = r.Sub("cushion");
  g.cushion_thickness_m = c.Number("thickness", Sign::kPositive);
  g.cushion_contact_length_m = 2.0 * g.arm_radius_m;  // default: one arm diameter
  if (c.Has("contact_length")) {
    g.cushion_contact_length_m = c.Number("contact_length");
    if (!(g.cushion_contact_length_m > 0.0))
      c.Fail("contact_length", "got " + Format(g.cushion_contact_length_m) +
                                   " m, expected a positive length in m along the ring (default 2 x arm_radius = " +
                                   Format(2.0 * g.arm_radius_m) + " m)");
  }
  g.approach_offsets_m = c.Has("approach_offsets") ? c.Numbers("approach_offsets", Sign::kAny, 1)
                                                   : std::vector<double>{-0.02, 0.0, 0.02};
  g.model = ReadModelControls(c.OptionalSub("model"), g.cushion_thickness_m);
  c.Finish();
  r.Finish();
}

// [simulation] (optional; defaults from the tolerance study, docs/dynamics.md).
void ReadSimulation(TableReader& top, Installation* inst) {
  SimulationControls& sim = inst->simulation;
  sim.relative_tolerance = 1e-7;  // tolerance study, docs/dynamics.md: joint moments to ~1e-7 of peak
  sim.absolute_tolerance = 1e-10;
  sim.output_interval_s = 1e-3;
  if (auto r = top.OptionalSub("simulation")) {
    sim.relative_tolerance = r->NumberOr("relative_tolerance", sim.relative_tolerance, Sign::kPositive);
    sim.absolute_tolerance = r->NumberOr("absolute_tolerance", sim.absolute_tolerance, Sign::kPositive);
    sim.output_interval_s = r->NumberOr("output_interval", sim.output_interval_s, Sign::kPositive);
    if (r->Has("initial_state")) {
      const std::string state = r->String("initial_state");
      if (state == "entry") sim.initial_state = SimulationControls::InitialState::kEntry;
      else if (state == "start") sim.initial_state = SimulationControls::InitialState::kStart;
      else r->Fail("initial_state", "got \"" + state + "\", expected \"entry\" or \"start\"");
    }
    sim.entry_swing_phases =
        r->IntegerOr("entry_swing_phases", 0, 0, SimulationControls::kMaxEntrySwingPhases);
    r->Finish();
  }
}

// [[load_cases]]: Table 1; each total mass checked against its parts.
void ReadLoadCases(TableReader& top, const std::string& file_name, Installation* inst) {
  const toml::array& cases = top.Array("load_cases");
  if (cases.empty()) top.Fail("load_cases", "got an empty array, expected at least one [[load_cases]]");
  std::set<int> ids;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = "load_cases[" + std::to_string(i) + "]";
    if (!cases[i].is_table()) top.Fail(path, "got " + Describe(cases[i]) + ", expected a table");
    TableReader r(*cases[i].as_table(), path, file_name);
    LoadCase lc;
    lc.id = r.Integer("id", 0, 1000000);
    if (!ids.insert(lc.id).second) r.Fail("id", "got " + std::to_string(lc.id) + ", expected a unique id");
    lc.description = r.String("description");
    lc.total_mass_kg = r.Number("total_mass", Sign::kPositive);
    const double phi0_deg = r.Number("phi0_deg");
    CheckAngle(r, "phi0_deg", phi0_deg, -kMaximumPhi0_deg, kMaximumPhi0_deg);
    lc.phi0_rad = phi0_deg * kDegree;
    const toml::array& payload = r.Array("payload");
    double mass_sum = inst->grip.mass_kg + inst->hanger_chair.mass_kg;
    for (std::size_t j = 0; j < payload.size(); ++j) {
      const std::string item_path = path + ".payload[" + std::to_string(j) + "]";
      if (!payload[j].is_table()) r.Fail("payload[" + std::to_string(j) + "]",
                                         "got " + Describe(payload[j]) + ", expected { mass = .., seat = .. } "
                                         "or { mass = .., at = [x, y, z] }");
      TableReader p(*payload[j].as_table(), item_path, file_name);
      PayloadItem item;
      item.mass_kg = p.Number("mass", Sign::kPositive);
      if (p.Has("seat") == p.Has("at"))
        p.Fail("seat", "expected exactly one of 'seat' (index into seats.lateral) and 'at' ([x, y, z] m from A)");
      if (p.Has("seat")) {
        const toml::node& node = p.Node("seat");
        const auto seat = node.value_exact<int64_t>();
        const int seats = static_cast<int>(inst->seats.lateral_m.size());
        if (!seat || *seat < 0 || *seat >= seats)
          p.Fail("seat", "got " + Describe(node) + ", expected a seat index 0.." + std::to_string(seats - 1) +
                             " (seats.lateral has " + std::to_string(seats) + " seats)");
        item.seat = static_cast<int>(*seat);
        item.p_AP = {inst->seats.lateral_m[*item.seat], inst->seats.forward_m, inst->seats.height_m};
      } else {
        item.p_AP = p.Vector3("at");
      }
      p.Finish();
      mass_sum += item.mass_kg;
      lc.payload.push_back(item);
    }
    if (std::abs(mass_sum - lc.total_mass_kg) > 0.01)
      r.Fail("total_mass", "load case " + std::to_string(lc.id) + " (" + lc.description + "): total_mass = " +
                               Format(lc.total_mass_kg) + " kg but grip + hanger_chair + payload = " +
                               Format(mass_sum) + " kg; expected equal within 0.01 kg");
    r.Finish();
    inst->load_cases.push_back(std::move(lc));
  }
}

}  // namespace simchair::installation_toml
