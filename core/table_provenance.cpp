#include "core/table_provenance.h"

#include <cmath>
#include <cstdio>

#include "core/content_hash.h"

namespace simchair {

namespace {

constexpr const char* kPrefix = "made_for.";

std::string SectionHash(const Installation& installation, const std::vector<std::string>& sections) {
  ContentHash hash;
  for (const std::string& s : sections) hash.Add(s).Add(installation.CanonicalSection(s));
  return hash.Hex();
}

}  // namespace

TableProvenance HoldDownTableProvenance(const Installation& installation) {
  // What simulate uses of hold_down_ring.csv is the insert's force-depth curve
  // (depth_m, force_N): the insert's own geometry, friction, rubber and FE
  // controls. Its placement on the wheel (insert_radius, ...) and the lead-in
  // act in simulate, not in the table; the nominal-state phi_rad, M_Nm columns
  // beside it are for the plots (their lever and angle are in "conversion").
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  ContentHash hash;
  hash.Add(hd.head_radius_m).Add(hd.insert_thickness_m).Add(hd.insert_width_m).Add(hd.contact_length_m);
  hash.Add(hd.friction).Add(installation.CanonicalSection("hold_down_ring.model"));
  hash.Add(installation.CanonicalSection("rubbers." + hd.rubber.name));
  return {{"hold_down_ring.insert", hash.Hex()}};
}

TableProvenance GuideRingTableProvenance(const Installation& installation) {
  // The effective force over (offset, depth) is measured from the unloaded
  // cushion surface: it depends on the ring (steel, cushion, rubber), not on
  // where the arm meets it (the placement acts in simulate).
  const GuideRingParameters& g = installation.guide_ring;
  return {{"guide_ring.ring", SectionHash(installation, {"guide_ring", "guide_ring.steel", "guide_ring.cushion",
                                                         "rubbers." + g.rubber.name})}};
}

void AddProvenance(const TableProvenance& provenance, TableMetadata* metadata) {
  for (const auto& [key, value] : provenance) metadata->entries.emplace_back(kPrefix + key, value);
}

std::vector<std::string> ProvenanceMismatches(const TableMetadata& table, const TableProvenance& expected) {
  std::vector<std::string> mismatches;
  for (const auto& [key, value] : expected) {
    const std::string* claimed = table.Find(kPrefix + key);
    if (claimed == nullptr || *claimed == value) continue;
    const bool hash = key.ends_with(".insert") || key.ends_with(".ring");
    mismatches.push_back(std::string(kPrefix) + key + ": the table was made for " +
                         (hash ? "a design with content hash " : "") + *claimed + ", the installation has " +
                         (hash ? "content hash " : "") + value);
  }
  return mismatches;
}

}  // namespace simchair
