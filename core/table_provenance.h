// The installation values a spring table was made for (issue 14,
// "consistency between stages"). The combine stage writes them into the
// hold-down ring's and the guide ring's tables as "# made_for.<key>: value"
// metadata; the simulate stage compares them with the installation it runs
// and refuses a table made for another design (say the insert curve of a
// -11 deg ring under a file that says -5 deg, which silently pulls the head
// in), naming both values, unless the user passes it on purpose.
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
// geometry, friction, rubber and FE controls), not its place on the wheel.
TableProvenance HoldDownTableProvenance(const Installation& installation);
// What guide_ring_effective(_offsets).csv depends on: the ring (steel,
// cushion, rubber); its depth axis starts at the unloaded cushion surface.
TableProvenance GuideRingTableProvenance(const Installation& installation);

void AddProvenance(const TableProvenance& provenance, TableMetadata* metadata);

// One line per entry of `table` whose value differs from `expected`
// ("made_for.hold_down_ring.insert: the table was made for a design with
// content hash ..., the installation has ..."); empty when the table fits or
// makes no claim.
std::vector<std::string> ProvenanceMismatches(const TableMetadata& table, const TableProvenance& expected);

}  // namespace simchair
