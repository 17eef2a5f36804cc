// What a physical spring table of the passage must look like (issue 15: a
// liner table with its sign flipped, a hold-down table made non-monotone ran
// without a word). Each check throws InputError naming the file, the rows,
// the values and what was expected; docs/conventions.md has the signs.
//
// - liner (phi_rad, M_Nm): a righting moment, M <= 0 for phi > 0 and M >= 0
//   for phi < 0 (1 % of the largest |M| allowed for a fit's wiggle at phi = 0);
// - hold-down ring (phi_rad, M_Nm; and the insert's depth_m, force_N, which
//   the passage uses): M and force >= 0 (it pushes the head back, phi up),
//   non-increasing in phi / non-decreasing in depth (the further in, the
//   larger), and 0 at first touch (the contact angle, depth 0);
// - guide ring (depth_m, F_h_N; each offset_m block of a grid): F_h >= 0 (it
//   pushes the arm back out), non-decreasing in depth and 0 at depth 0.
// Together: a ring only pushes (issue 14), and its force starts from zero,
// so the contact switch at depth 0 puts no step into the force.
//
// Internal to stages: the simulate stage checks the tables it reads with it.
#pragma once

#include <string>

#include "core/spring_table.h"

namespace simchair {

void CheckLinerTable(const SpringTable& table, const std::string& name);
void CheckHoldDownTable(const SpringTable& table, const std::string& name);
void CheckGuideRingTable(const SpringTable& table, const std::string& name);

}  // namespace simchair
