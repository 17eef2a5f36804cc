#include "core/parameter_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/parameter_problem_list.h"

namespace simchair {
using parameter_checks::ProblemList;
using parameter_checks::ValueText;

std::vector<ParameterProblem> Problems(const RubberMaterial& rubber) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  const bool c10 = c.Positive("c10", rubber.c10_Pa);
  const bool c01 = c.NonNegative("c01", rubber.c01_Pa);
  const bool bulk = c.Positive("bulk_modulus", rubber.bulk_modulus_Pa);
  if (c.NonNegative("loss_factor", rubber.loss_factor) && rubber.loss_factor > RubberMaterial::kMaximumLossFactor)
    c.Fail("loss_factor", "got " + ValueText(rubber.loss_factor) +
                              ", expected a dimensionless loss factor 0 .. 1 (0.05 .. 0.2 for such compounds)");
  if (c10 && c01 && bulk && rubber.bulk_modulus_Pa < kMinimumBulkToShearModulus * rubber.ShearModulus_Pa())
    c.Fail("bulk_modulus", "got " + ValueText(rubber.bulk_modulus_Pa) +
                               " Pa, expected a nearly incompressible rubber: at least 10 x the shear "
                               "modulus 2 (c10 + c01) = " + ValueText(rubber.ShearModulus_Pa()) + " Pa");
  return out;
}

std::vector<ParameterProblem> Problems(const RubberModelControls& controls) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("element_size", controls.element_size_m);
  c.Positive("contact_element_size", controls.contact_element_size_m);
  if (c.Positive("max_depth_fraction", controls.max_depth_fraction) && controls.max_depth_fraction >= 0.9)
    c.Fail("max_depth_fraction", "got " + ValueText(controls.max_depth_fraction) +
                                     ", expected a fraction of the rubber thickness below 0.9");
  c.IntegerIn("depth_increments", controls.depth_increments, RubberModelControls::kMinimumDepthIncrements,
              RubberModelControls::kMaximumDepthIncrements);
  if (controls.dimension != RubberModelControls::kPlanarDimension &&
      controls.dimension != RubberModelControls::kSolidDimension)
    c.Fail("dimension", "got " + std::to_string(controls.dimension) +
                            ", expected 2 (the 2-D plane-strain section model) or 3 (the hold-down insert's 3-D "
                            "segment)");
  if (c.Positive("segment_deg", controls.segment_deg) && controls.segment_deg > RubberModelControls::kMaximumSegmentDeg)
    c.Fail("segment_deg", "got " + ValueText(controls.segment_deg) +
                              " deg, expected the 3-D insert's segment of the ring, above 0 and at most 30 deg");
  if (controls.sweep != RubberModelControls::kArcSweep && controls.sweep != RubberModelControls::kStraightSweep)
    c.Fail("sweep", "got \"" + controls.sweep +
                        "\", expected \"arc\" (the 3-D insert's section swept along the ring's arc, the whole "
                        "section) or \"straight\" (a straight prism of the half section)");
  if (!controls.profile_m.empty() && controls.profile_m.size() < 3)
    c.Fail("profile", "got " + std::to_string(controls.profile_m.size()) +
                          " points, expected a polygon of at least 3 [x, y] points (m)");
  for (std::size_t i = 0; i < controls.profile_m.size(); ++i)
    for (int j = 0; j < 2; ++j)
      c.Finite("profile[" + std::to_string(i) + "][" + std::to_string(j) + "]", controls.profile_m[i](j));
  return out;
}

std::vector<ParameterProblem> Problems(const HoldDownRingParameters& ring) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("lever", ring.lever_m);
  c.Positive("insert_radius", ring.insert_radius_m);
  c.Finite("insert_height", ring.insert_height_m);
  c.Positive("head_radius", ring.head_radius_m);
  c.Positive("insert_thickness", ring.insert_thickness_m);
  c.Positive("insert_width", ring.insert_width_m);
  c.Positive("contact_length", ring.contact_length_m);
  c.NonNegative("friction", ring.friction);
  const double k = ring.steel_stiffness_N_per_m;
  if (c.Positive("steel_stiffness", k) && !(k >= HoldDownRingParameters::kMinimumSteelStiffness_N_per_m &&
                                            k <= HoldDownRingParameters::kMaximumSteelStiffness_N_per_m))
    c.Fail("steel_stiffness", "got " + ValueText(k) + " N/m, expected the ring's steel behind "
           "the insert, 1e6 .. 1e11 N/m (reference 4e7 N/m, data/reference/SOURCE.md)");
  c.Nested("model", Problems(ring.model));
  // The head's straight part fits on the segment: its arc at the insert's radius.
  const double arc_m = ring.insert_radius_m * ring.model.segment_deg * std::numbers::pi / 180.0;
  if (c.Finite("head_length", ring.head_length_m) && !(ring.head_length_m >= 0.0 && ring.head_length_m <= arc_m))
    c.Fail("head_length", "got " + ValueText(ring.head_length_m) + " m, expected the head's straight length along "
           "the ring, 0 (a sphere) up to the segment's arc insert_radius x segment_deg = " + ValueText(arc_m) + " m");
  return out;
}

std::vector<ParameterProblem> Problems(const GuideRingSteelParameters& steel) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Positive("radius", steel.radius_m);
  c.Finite("height", steel.height_m);
  c.IntegerIn("feet", steel.feet, 3, 360);
  c.Positive("foot_length", steel.foot_length_m);
  c.Positive("youngs_modulus", steel.youngs_modulus_Pa);
  c.Positive("shear_modulus", steel.shear_modulus_Pa);
  c.IntegerIn("load_points", steel.load_points, 2, 10000);
  c.IntegerIn("elements_per_segment", steel.elements_per_segment, 2, 100000);
  c.IntegerIn("elements_per_foot", steel.elements_per_foot, 1, 100000);
  return out;
}

std::vector<ParameterProblem> Problems(const GuideRingParameters& ring) {
  std::vector<ParameterProblem> out;
  ProblemList c(&out);
  c.Negative("contact_height", ring.contact_height_m);
  const bool arm = c.Positive("arm_radius", ring.arm_radius_m);
  c.NonNegative("friction", ring.friction);
  c.Nested("steel", Problems(ring.steel));
  c.Positive("cushion.thickness", ring.cushion_thickness_m);
  const double length = ring.cushion_contact_length_m;
  if (c.Finite("cushion.contact_length", length) && !(length > 0.0))
    c.Fail("cushion.contact_length", "got " + ValueText(length) + " m, expected a positive length in m along the ring" +
                                         (arm ? " (default 2 x arm_radius = " + ValueText(2.0 * ring.arm_radius_m) + " m)"
                                              : std::string()));
  const std::vector<double>& offsets = ring.approach_offsets_m;
  if (offsets.empty()) c.Fail("cushion.approach_offsets", "got 0 values, expected at least 1");
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    if (!c.Finite("cushion.approach_offsets[" + std::to_string(i) + "]", offsets[i])) continue;
    if (std::find(offsets.begin(), offsets.begin() + static_cast<std::ptrdiff_t>(i), offsets[i]) !=
        offsets.begin() + static_cast<std::ptrdiff_t>(i))
      c.Fail("cushion.approach_offsets", "offset " + ValueText(offsets[i]) + " m given twice");
  }
  c.Nested("cushion.model", Problems(ring.model));
  if (ring.model.dimension == RubberModelControls::kSolidDimension)
    c.Fail("cushion.model.dimension", "got 3, expected 2 (the cushion is a 2-D section; the 3-D model is the "
                                      "hold-down insert's)");
  return out;
}

template void Validate(const RubberMaterial&, const std::string&);
template void Validate(const RubberModelControls&, const std::string&);
template void Validate(const HoldDownRingParameters&, const std::string&);
template void Validate(const GuideRingSteelParameters&, const std::string&);
template void Validate(const GuideRingParameters&, const std::string&);

}  // namespace simchair
