#include "core/table_provenance.h"

#include <cmath>
#include <cstdio>

#include "core/content_hash.h"

namespace simchair {

namespace {

constexpr const char* kPrefix = "made_for.";

// Shortest text that reads back as the same double.
std::string Exact(double value) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string SectionHash(const Installation& installation, const std::vector<std::string>& sections) {
  ContentHash hash;
  for (const std::string& s : sections) hash.Add(s).Add(installation.CanonicalSection(s));
  return hash.Hex();
}

}  // namespace

namespace {

// An angle back in the file's degrees, to 12 digits (so that -11 deg reads
// "-11", not the radian round trip's -10.999999999999998).
std::string Degrees(double radians) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", radians * 180.0 / M_PI);
  return buffer;
}

}  // namespace

TableProvenance HoldDownTableProvenance(const Installation& installation) {
  const HoldDownRingParameters& hd = installation.hold_down_ring;
  return {{"hold_down_ring.contact_angle_deg", Degrees(hd.contact_angle_rad)},
          {"hold_down_ring.lever_m", Exact(hd.lever_m)},
          {"hold_down_ring.insert", SectionHash(installation, {"hold_down_ring", "rubbers." + hd.rubber.name})}};
}

TableProvenance GuideRingTableProvenance(const Installation& installation) {
  const GuideRingParameters& g = installation.guide_ring;
  return {{"guide_ring.contact_angle_deg", Degrees(g.contact_angle_rad)},
          {"guide_ring.contact_height_m", Exact(g.contact_height_m)},
          {"guide_ring.ring", SectionHash(installation, {"guide_ring", "rubbers." + g.rubber.name})}};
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
