// The guide ring's effective force on the hanger arm over (approach offset,
// depth), paper Fig. 13: `simchair combine`'s guide_ring_effective_offsets.csv
// (the steel ring k1 in series with the rubber cushion at each approach offset
// of the cushion FE; columns offset_m, depth_m, F_h_N, F_v_N, ...; F_h
// outward, F_v up, alpha = atan2(F_h, F_v) from the vertical).
//
// Interpolation: monotone cubic (Fritsch-Carlson) in depth within each
// offset's block, as every 1-D table of the passage (so at an offset of the
// table the curve is exactly that block's), and linear in the offset between
// the blocks (the FE gives a few offsets: -20, 0, +20 mm in the reference).
// Outside either range the table's out_of_range policy applies to that
// argument: "linear" continues the end slopes (the end blocks' line in the
// offset), "clamp" holds the end, "error" is refused by CheckCovers; where a
// passage goes there table_coverage.h counts it (guide_ring: depth_m,
// guide_ring_offset: offset_m). A table without an offset_m column (the
// offset-0 guide_ring_effective.csv, or a hand-made one) is the same at
// every offset.
#pragma once

#include <string>
#include <vector>

#include "core/spring_table.h"
#include "dynamics/spring_characteristic.h"

namespace simchair {

class CushionForceTable {
 public:
  // From a table with depth_m, F_h_N, F_v_N (and optionally offset_m, a grid:
  // the same depths in every offset's block). InputError naming `name`.
  CushionForceTable(const SpringTable& table, const std::string& name);
  // One curve pair per offset (strictly increasing offsets), for tests.
  CushionForceTable(std::vector<double> offsets_m, std::vector<SpringCharacteristic> F_h,
                    std::vector<SpringCharacteristic> F_v, OutOfRange offset_policy, const std::string& name);

  struct Force {
    double F_h_N = 0.0, F_v_N = 0.0;
  };
  Force At(double offset_m, double depth_m) const;

  bool has_offsets() const { return offsets_.size() > 1; }
  double offset_min() const { return offsets_.front(); }
  double offset_max() const { return offsets_.back(); }
  double depth_min() const { return F_h_.front().x_min(); }
  double depth_max() const { return F_h_.front().x_max(); }
  const SpringCharacteristic& F_h_curve(std::size_t block) const { return F_h_[block]; }
  const std::string& name() const { return name_; }
  // The arm depth past which the force is the steel's (combine's metadata
  // steel_from_depth_m, one per offset block; linear in the offset, the end
  // blocks' outside): infinity for a table without it.
  double SteelFromDepth_m(double offset_m) const;
  // InputError (naming the table, argument, value, time and range) when a
  // used argument is outside the table and its policy is "error".
  void CheckCovers(double offset_m, double depth_m, double t_s) const;

 private:
  std::vector<double> offsets_;
  std::vector<SpringCharacteristic> F_h_, F_v_;
  OutOfRange offset_policy_ = OutOfRange::kLinearExtension;
  std::string name_;
  std::vector<double> steel_from_m_;  // per block; empty: no steel continuation declared
};

}  // namespace simchair
