// The readers of the installation file's ring sections: [rubbers.*] (the
// rubber materials), [hold_down_ring] and [guide_ring] with their steel,
// cushion and rubber-model tables. The rings are placed on the wheel
// (core/ring_placement.h) and their contact angles derived, so a file that
// still gives one is refused. Called by core/installation.cpp's Read after
// the carrier's sections (installation_sections.cpp), whose wrap angle the
// hold-down ring's lead-in is checked against.
#include "core/installation_sections.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/parameter_checks.h"
#include "core/ring_placement.h"
#include "core/units.h"

namespace simchair::installation_toml {
namespace {

int AnyInteger(TableReader& reader, const std::string& key, int fallback) {
  return reader.IntegerOr(key, fallback, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
}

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
  rubber.c10_Pa = reader.Number("c10");
  if (rubber.model == RubberMaterial::Model::kMooneyRivlin) rubber.c01_Pa = reader.Number("c01");
  rubber.bulk_modulus_Pa = reader.Number("bulk_modulus");
  rubber.loss_factor = reader.NumberOr("loss_factor", 0.0);
  FailOnProblems(reader, Problems(rubber));
  reader.Finish();
  return rubber;
}

// Checked with the ring (Problems(HoldDownRingParameters), ...), after the
// thickness its defaults come from.
RubberModelControls ReadModelControls(std::optional<TableReader> reader, double thickness_m) {
  RubberModelControls controls;
  // Defaults from the rubber mesh study (docs/rubber-model.md): 0.15 % on the
  // insert force against a mesh twice as fine at the contact.
  controls.element_size_m = thickness_m / 4.0;
  controls.contact_element_size_m = thickness_m / 10.0;
  controls.max_depth_fraction = 0.4;
  controls.depth_increments = 10;
  if (!reader) return controls;
  controls.element_size_m = reader->NumberOr("element_size", controls.element_size_m);
  controls.contact_element_size_m = reader->NumberOr("contact_element_size", controls.contact_element_size_m);
  controls.max_depth_fraction = reader->NumberOr("max_depth_fraction", controls.max_depth_fraction);
  controls.depth_increments = AnyInteger(*reader, "depth_increments", controls.depth_increments);
  controls.dimension = AnyInteger(*reader, "dimension", controls.dimension);
  controls.segment_deg = reader->NumberOr("segment_deg", controls.segment_deg);
  if (reader->Has("sweep")) controls.sweep = reader->String("sweep");
  if (reader->Has("profile")) {
    const toml::array& points = reader->Array("profile");
    if (points.empty()) reader->Fail("profile", "got 0 points, expected a polygon of at least 3 [x, y] points (m)");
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

// A ring's lead_in_angle_deg: 0 .. half the wrap angle of wheel angle after the entry.
double ReadLeadInAngle_rad(TableReader& r, const Installation& inst) {
  const double lead_in_deg = r.NumberOr("lead_in_angle_deg", 0.0, Sign::kNonNegative);
  const double wrap_deg = inst.bull_wheel.wrap_angle_rad / kDegree;
  if (lead_in_deg > 0.5 * wrap_deg)
    r.Fail("lead_in_angle_deg", "got " + Format(lead_in_deg) + " deg, expected 0 .. half the wrap angle (" +
                                    Format(0.5 * wrap_deg) + " deg) of wheel angle after the entry");
  return lead_in_deg * kDegree;
}

// [hold_down_ring], placed on the wheel; its nominal contact angle derived (core/ring_placement.h).
void ReadHoldDownRing(TableReader r, const std::string& file_name, Installation* inst) {
  HoldDownRingParameters& h = inst->hold_down_ring;
  h.lever_m = r.Number("lever");
  RefuseContactAngle(r, "insert_radius, insert_height and insert_normal_deg (m from the wheel axis, m from the "
                        "rope's plane, deg below the horizontal)");
  h.insert_radius_m = r.Number("insert_radius");
  h.insert_height_m = r.Number("insert_height");
  const double normal_deg = r.Number("insert_normal_deg");
  CheckAngle(r, "insert_normal_deg", normal_deg, -90.0, 90.0);
  h.insert_normal_rad = normal_deg * kDegree;
  h.lead_in_angle_rad = ReadLeadInAngle_rad(r, *inst);
  h.head_radius_m = r.Number("head_radius");
  h.insert_thickness_m = r.Number("insert_thickness");
  h.insert_width_m = r.Number("insert_width");
  h.contact_length_m = r.Number("contact_length");
  h.friction = r.Number("friction");
  h.head_length_m = r.NumberOr("head_length", h.head_length_m);
  h.steel_stiffness_N_per_m = r.NumberOr("steel_stiffness", h.steel_stiffness_N_per_m);
  h.rubber = RubberNamed(r, "rubber", *inst);
  FailOnProblems(r, Problems(h), "model.");  // the thickness first: the model's defaults come from it
  h.model = ReadModelControls(r.OptionalSub("model"), h.insert_thickness_m);
  FailOnProblems(r, Problems(h));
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
  g.contact_height_m = r.Number("contact_height");
  RefuseContactAngle(r, "guide_ring.steel.radius and guide_ring.steel.height (m from the wheel axis, m from the "
                        "rope's plane)");
  g.lead_in_angle_rad = ReadLeadInAngle_rad(r, *inst);
  g.arm_radius_m = r.Number("arm_radius");
  g.friction = r.Number("friction");
  g.rubber = RubberNamed(r, "rubber", *inst);

  TableReader s = r.Sub("steel");
  GuideRingSteelParameters& steel = g.steel;
  steel.radius_m = s.Number("radius");
  steel.height_m = s.Number("height");
  steel.feet = s.Integer("feet", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  steel.foot_length_m = s.Number("foot_length");
  steel.ring_section = s.String("ring_section");
  steel.foot_section = s.String("foot_section");
  steel.youngs_modulus_Pa = s.Number("youngs_modulus");
  steel.shear_modulus_Pa = s.Number("shear_modulus");
  steel.load_points = s.Integer("load_points", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  steel.elements_per_segment = AnyInteger(s, "elements_per_segment", 24);
  steel.elements_per_foot = AnyInteger(s, "elements_per_foot", 4);
  const std::string support = s.Has("foot_support") ? s.String("foot_support") : "clamped";
  if (support == "clamped") steel.foot_support = GuideRingSteelParameters::FootSupport::kClamped;
  else if (support == "pinned") steel.foot_support = GuideRingSteelParameters::FootSupport::kPinned;
  else s.Fail("foot_support", "got \"" + support + "\", expected \"clamped\" or \"pinned\"");
  FailOnProblems(s, Problems(steel));  // before the load position from a foot, per feet
  s.Finish();

  const double half_segment_deg = 180.0 / steel.feet;
  const double position_deg = r.NumberOr("position_deg", half_segment_deg);
  if (position_deg < 0.0 || position_deg > half_segment_deg)
    r.Fail("position_deg", "got " + Format(position_deg) + " deg, expected a load position from a foot (0) to "
                           "mid-segment (180/feet = " + Format(half_segment_deg) + " deg)");
  g.position_rad = position_deg * kDegree;

  TableReader c = r.Sub("cushion");
  g.cushion_thickness_m = c.Number("thickness");
  // Default: one arm diameter.
  g.cushion_contact_length_m = c.NumberOr("contact_length", 2.0 * g.arm_radius_m);
  g.approach_offsets_m = c.Has("approach_offsets") ? c.Numbers("approach_offsets", Sign::kAny, 1)
                                                   : std::vector<double>{-0.02, 0.0, 0.02};
  FailOnProblems(r, Problems(g), "cushion.model.");  // the thickness first: the model's defaults come from it
  g.model = ReadModelControls(c.OptionalSub("model"), g.cushion_thickness_m);
  FailOnProblems(r, Problems(g));
  c.Finish();
  r.Finish();
}

}  // namespace simchair::installation_toml
