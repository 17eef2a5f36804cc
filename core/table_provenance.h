// The installation values a spring table was made for (issue 14,
// "consistency between stages"). fit-liner and combine write them into the
// liner's, the hold-down ring's and the guide ring's tables as
// "# made_for.<key>: value" metadata, each value that matters by its name
// (and a content hash for the rest: rubber, FE controls, pull-test files);
// the simulate stage compares them with the installation it runs and refuses
// a table made for another design (say a liner fitted at 180 kN under a file
// that says 220 kN, or a 25 mm insert's curve under a 30 mm insert), naming
// both values, unless the user passes it on purpose (--accept-table-mismatch).
//
// A table without made_for entries (hand-made, or written before they
// existed) carries no claim and is not checked.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/installation.h"
#include "core/spring_table.h"

namespace simchair {

using TableProvenance = std::vector<std::pair<std::string, std::string>>;  // key (without "made_for."), value

// What simulate uses of hold_down_ring.csv depends on: the insert (its
// geometry and friction by name; rubber and FE controls as a hash), not its
// place on the wheel.
TableProvenance HoldDownTableProvenance(const Installation& installation);
// What guide_ring_effective(_offsets).csv depends on: the ring (steel,
// cushion, rubber); its depth axis starts at the unloaded cushion surface.
TableProvenance GuideRingTableProvenance(const Installation& installation);
// What liner_moment.csv depends on: rope.tension_N, at which the fitted pull
// test is evaluated, and the pull-test files (a hash; left out when they
// cannot be read, so that a simulate without them still checks the tension).
TableProvenance LinerTableProvenance(const Installation& installation);
TableProvenance LinerTableProvenance(double rope_tension_N, const std::filesystem::path& pulltest,
                                     const std::filesystem::path& pulltest_geometry);

void AddProvenance(const TableProvenance& provenance, TableMetadata* metadata);

// One line per entry of `table` whose value differs from `expected`
// ("made_for.hold_down_ring.insert: the table was made for a design with
// content hash ..., the installation has ..."); empty when the table fits or
// makes no claim.
std::vector<std::string> ProvenanceMismatches(const TableMetadata& table, const TableProvenance& expected);

}  // namespace simchair
