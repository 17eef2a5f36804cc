// What a physical spring table of the passage must look like (issue 15: a
// liner table with its sign flipped, a hold-down table made non-monotone ran
// without a word). Each check throws InputError naming the file, the rows,
// the values and what was expected; docs/conventions.md has the signs.
//
// - liner (phi_rad, M_Nm): a righting moment, M <= 0 for phi > 0 and M >= 0
//   for phi < 0 (1 % of the largest |M| allowed for a fit's wiggle at phi = 0);
// - hold-down ring (phi_rad, M_Nm): M >= 0 (it pushes the head back, phi up)
//   and non-increasing in phi (the further in, the larger);
// - guide ring (depth_m, F_h_N): F_h >= 0 (it pushes the arm back out) and
//   non-decreasing in depth.
#pragma once

#include <string>

#include "core/spring_table.h"

namespace simchair {

void CheckLinerTable(const SpringTable& table, const std::string& name);
void CheckHoldDownTable(const SpringTable& table, const std::string& name);
void CheckGuideRingTable(const SpringTable& table, const std::string& name);

}  // namespace simchair
