#include "dynamics/cushion_force_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace simchair {

CushionForceTable::CushionForceTable(const SpringTable& table, const std::string& name) : name_(name) {
  const OutOfRange policy = DeclaredOutOfRangePolicy(table, name);
  offset_policy_ = policy;
  const Eigen::VectorXd depth = table.Column("depth_m"), F_h = table.Column("F_h_N"), F_v = table.Column("F_v_N");
  const bool gridded = table.HasColumn("offset_m");
  const Eigen::VectorXd offset = gridded ? table.Column("offset_m") : Eigen::VectorXd::Zero(depth.size());
  const Eigen::Index n = depth.size();
  Eigen::Index rows_per_block = 1;
  while (rows_per_block < n && offset(rows_per_block) == offset(0)) ++rows_per_block;
  if (n % rows_per_block != 0) {
    throw InputError(name + ": " + std::to_string(n) + " rows are not whole blocks of " +
                     std::to_string(rows_per_block) + " depths per offset_m; expected a grid");
  }
  for (Eigen::Index b = 0; b * rows_per_block < n; ++b) {
    const Eigen::Index r0 = b * rows_per_block;
    const double o = offset(r0);
    if (!offsets_.empty() && !(o > offsets_.back())) {
      throw InputError(name + ": row " + std::to_string(r0 + 1) + ": offset_m " + std::to_string(o) +
                       " does not increase; expected blocks of strictly increasing offset_m");
    }
    for (Eigen::Index i = 0; i < rows_per_block; ++i) {
      if (offset(r0 + i) != o || depth(r0 + i) != depth(i)) {
        throw InputError(name + ": row " + std::to_string(r0 + i + 1) +
                         ": expected the same depth_m rows in every offset_m block (a full grid)");
      }
    }
    std::ostringstream block;
    block << name << " at offset " << o << " m";
    offsets_.push_back(o);
    F_h_.emplace_back(depth.segment(r0, rows_per_block), F_h.segment(r0, rows_per_block), policy,
                      block.str() + ": F_h_N(depth_m)");
    F_v_.emplace_back(depth.segment(r0, rows_per_block), F_v.segment(r0, rows_per_block), policy,
                      block.str() + ": F_v_N(depth_m)");
  }
  if (const std::string* steel = table.metadata.Find("steel_from_depth_m")) {
    std::stringstream list(*steel);
    std::string item;
    while (std::getline(list, item, ',')) {
      char* end = nullptr;
      const double d = std::strtod(item.c_str(), &end);
      if (end == item.c_str() || !(d >= 0.0) || !std::isfinite(d))
        throw InputError(name + ": metadata steel_from_depth_m: \"" + item + "\" is not a depth >= 0 in m");
      steel_from_m_.push_back(d);
    }
    if (steel_from_m_.size() != offsets_.size())
      throw InputError(name + ": metadata steel_from_depth_m has " + std::to_string(steel_from_m_.size()) +
                       " depths; expected one per offset block (" + std::to_string(offsets_.size()) + ")");
  }
}

double CushionForceTable::SteelFromDepth_m(double offset_m) const {
  if (steel_from_m_.empty()) return std::numeric_limits<double>::infinity();
  if (steel_from_m_.size() == 1) return steel_from_m_[0];
  std::size_t hi = 1;
  while (hi + 1 < offsets_.size() && offset_m > offsets_[hi]) ++hi;
  const std::size_t lo = hi - 1;
  const double w = std::clamp((offset_m - offsets_[lo]) / (offsets_[hi] - offsets_[lo]), 0.0, 1.0);
  return (1.0 - w) * steel_from_m_[lo] + w * steel_from_m_[hi];
}

CushionForceTable::CushionForceTable(std::vector<double> offsets_m, std::vector<SpringCharacteristic> F_h,
                                     std::vector<SpringCharacteristic> F_v, OutOfRange offset_policy,
                                     const std::string& name)
    : offsets_(std::move(offsets_m)), F_h_(std::move(F_h)), F_v_(std::move(F_v)), offset_policy_(offset_policy),
      name_(name) {
  if (offsets_.empty() || F_h_.size() != offsets_.size() || F_v_.size() != offsets_.size()) {
    throw InputError(name + ": expected one F_h and one F_v curve per offset");
  }
  for (std::size_t i = 1; i < offsets_.size(); ++i)
    if (!(offsets_[i] > offsets_[i - 1])) throw InputError(name + ": offsets must increase strictly");
}

CushionForceTable::Force CushionForceTable::At(double offset_m, double depth_m) const {
  if (offsets_.size() == 1) return {F_h_[0].Value(depth_m), F_v_[0].Value(depth_m)};
  if (offset_policy_ == OutOfRange::kClamp) offset_m = std::clamp(offset_m, offsets_.front(), offsets_.back());
  // The block pair around the offset (the end pair outside: its line continued).
  std::size_t hi = 1;
  while (hi + 1 < offsets_.size() && offset_m > offsets_[hi]) ++hi;
  const std::size_t lo = hi - 1;
  const double w = (offset_m - offsets_[lo]) / (offsets_[hi] - offsets_[lo]);
  return {(1.0 - w) * F_h_[lo].Value(depth_m) + w * F_h_[hi].Value(depth_m),
          (1.0 - w) * F_v_[lo].Value(depth_m) + w * F_v_[hi].Value(depth_m)};
}

void CushionForceTable::CheckCovers(double offset_m, double depth_m, double t_s) const {
  F_h_.front().CheckCovers(depth_m, "depth_m", t_s);
  if (!has_offsets() || offset_policy_ != OutOfRange::kError) return;
  const double slack = 1e-9 * (offset_max() - offset_min());
  if (offset_m < offset_min() - slack || offset_m > offset_max() + slack) {
    std::ostringstream message;
    message.precision(6);
    message << name_ << " does not cover the motion: offset_m reached " << offset_m << " at t = " << t_s
            << " s, the table covers [" << offset_min() << ", " << offset_max()
            << "] (its out_of_range policy is error; extend the cushion's approach_offsets or declare "
               "\"# out_of_range: linear\")";
    throw InputError(message.str());
  }
}

}  // namespace simchair
