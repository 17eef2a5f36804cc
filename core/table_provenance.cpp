#include "core/table_provenance.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/content_hash.h"

namespace simchair {

namespace {

constexpr const char* kPrefix = "made_for.";

// Shortest text that reads back as the same double (a whole number without
// an exponent: 180000, not 1.8e+05).
std::string Exact(double value) {
  char buffer[32];
  if (std::floor(value) == value && std::abs(value) < 1e15) {
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);
    return buffer;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

// An angle back in the file's degrees, to 12 digits (so that 15 deg reads
// "15", not the radian round trip's 14.999999999999998).
std::string Degrees(double radians) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", radians * 180.0 / M_PI);
  return buffer;
}

}  // namespace

TableProvenance HoldDownTableProvenance(const Installation& installation) {
  // What simulate uses of hold_down_ring.csv is the insert's force-depth curve
  // (depth_m, force_N): the insert's own geometry, friction, rubber and FE
  // controls, each named so that a mismatch says which value differs. Its
  // placement on the wheel (insert_radius, ...) and the lead-in act in
  // simulate, not in the table; the nominal-state phi_rad, M_Nm columns beside
  // it are for the plots (their lever and angle are in "conversion").
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  ContentHash hash;
  hash.Add(installation.CanonicalSection("hold_down_ring.model"));
  // The FE is elastic: the rubber's loss factor acts in simulate, not in the curve.
  hash.Add(installation.CanonicalSectionExcept("rubbers." + hd.rubber.name, {"loss_factor"}));
  return {{"hold_down_ring.head_radius_m", Exact(hd.head_radius_m)},
          {"hold_down_ring.insert_thickness_m", Exact(hd.insert_thickness_m)},
          {"hold_down_ring.insert_width_m", Exact(hd.insert_width_m)},
          {"hold_down_ring.contact_length_m", Exact(hd.contact_length_m)},
          {"hold_down_ring.friction", Exact(hd.friction)},
          {"hold_down_ring.steel_stiffness_N_per_m", Exact(hd.steel_stiffness_N_per_m)},
          {"hold_down_ring.insert", hash.Hex()}};
}

TableProvenance GuideRingTableProvenance(const Installation& installation) {
  // The effective force over (offset, depth) is measured from the unloaded
  // cushion surface: it depends on the ring (steel: k1; the load position
  // between two feet; the cushion FE: arm, cushion, friction, rubber), not on
  // where the arm meets it (steel.height, contact_height: the placement acts
  // in simulate). steel.radius is both: it sizes the ring for k1.
  const GuideRingParameters& g = installation.guide_ring;
  ContentHash hash;
  hash.Add("guide_ring.cushion").Add(installation.CanonicalSection("guide_ring.cushion"));
  hash.Add("rubbers." + g.rubber.name).Add(installation.CanonicalSectionExcept("rubbers." + g.rubber.name, {"loss_factor"}));
  const GuideRingSteelParameters& st = g.steel;
  hash.Add(static_cast<double>(st.feet)).Add(st.foot_length_m).Add(st.ring_section).Add(st.foot_section);
  hash.Add(st.youngs_modulus_Pa).Add(st.shear_modulus_Pa).Add(static_cast<double>(st.load_points));
  hash.Add(static_cast<double>(st.elements_per_segment)).Add(static_cast<double>(st.elements_per_foot));
  hash.Add(static_cast<double>(st.foot_support == GuideRingSteelParameters::FootSupport::kPinned));
  return {{"guide_ring.steel.radius_m", Exact(st.radius_m)},
          {"guide_ring.position_deg", Degrees(g.position_rad)},
          {"guide_ring.arm_radius_m", Exact(g.arm_radius_m)},
          {"guide_ring.cushion_thickness_m", Exact(g.cushion_thickness_m)},
          {"guide_ring.friction", Exact(g.friction)},
          {"guide_ring.ring", hash.Hex()}};
}

TableProvenance LinerTableProvenance(const Installation& installation) {
  return LinerTableProvenance(installation.rope.tension_N, installation.liner.pulltest,
                              installation.liner.pulltest_geometry);
}

TableProvenance LinerTableProvenance(double rope_tension_N, const std::filesystem::path& pulltest,
                                     const std::filesystem::path& pulltest_geometry) {
  // fit-liner evaluates the fitted pull test at the installation's rope
  // tension (the liner's righting moment grows with it, paper Eq. 2).
  TableProvenance p = {{"rope.tension_N", Exact(rope_tension_N)}};
  std::error_code ec;
  if (std::filesystem::is_regular_file(pulltest, ec) && std::filesystem::is_regular_file(pulltest_geometry, ec))
    p.emplace_back("liner.pull_test", ContentHash().AddFile(pulltest).AddFile(pulltest_geometry).Hex());
  return p;
}

void AddProvenance(const TableProvenance& provenance, TableMetadata* metadata) {
  for (const auto& [key, value] : provenance) metadata->entries.emplace_back(kPrefix + key, value);
}

std::vector<std::string> ProvenanceMismatches(const TableMetadata& table, const TableProvenance& expected) {
  std::vector<std::string> mismatches;
  for (const auto& [key, value] : expected) {
    const std::string* claimed = table.Find(kPrefix + key);
    if (claimed == nullptr || *claimed == value) continue;
    const bool hash = key.ends_with(".insert") || key.ends_with(".ring") || key.ends_with(".pull_test");
    mismatches.push_back(std::string(kPrefix) + key + ": the table was made for " +
                         (hash ? "a design with content hash " : "") + *claimed + ", the installation has " +
                         (hash ? "content hash " : "") + value);
  }
  return mismatches;
}

}  // namespace simchair
