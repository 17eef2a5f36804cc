// The pieces of the `simchair combine` stage (stages/combine_stage.h): the
// upstream tables read as curves -- the ring's k1 over the load position
// (paper Fig. 12), the cushion at approach offset 0 and per offset (Fig. 13)
// -- the series spring of the two over a depth grid (series_spring.h, Fig. 10)
// and the stage's two pictures (Figs. 9 and 13).
//
// Internal to stages: the combine stage's own pieces.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "characteristics/hold_down_ring_moment.h"
#include "characteristics/series_spring.h"
#include "core/installation.h"
#include "core/interpolation.h"
#include "core/log.h"
#include "core/spring_table.h"
#include "core/table_provenance.h"

namespace simchair::combine {

// Load position reduced to a half segment, by the ring's symmetry between feet.
double HalfSegmentPosition_deg(double position_rad, int feet);

// The 2x2 k1 of guide_ring_k1.csv at a load position (monotone cubic in theta).
class K1Table {
 public:
  K1Table(const SpringTable& table, const std::string& name) : theta_deg_(table.Column("theta_deg")) {
    const char* columns[4] = {"k_rr_N_per_m", "k_rz_N_per_m", "k_zr_N_per_m", "k_zz_N_per_m"};
    for (int c = 0; c < 4; ++c) {
      curves_.emplace_back(theta_deg_, table.Column(columns[c]), Interpolation::kMonotoneCubic, OutOfRange::kError,
                           name + ": " + columns[c] + "(theta_deg)");
    }
  }
  // A position within rounding of the table's ends (180/feet deg written from
  // radians, e.g. 11.249999999999998 for 16 feet) is the end itself; anything
  // further out is still a range error.
  Eigen::Matrix2d At(double theta_deg) const {
    const double first = theta_deg_(0), last = theta_deg_(theta_deg_.size() - 1);
    const double rounding = 1e-9 * std::max(1.0, last - first);
    if (theta_deg < first && theta_deg > first - rounding) theta_deg = first;
    if (theta_deg > last && theta_deg < last + rounding) theta_deg = last;
    Eigen::Matrix2d k;
    k << curves_[0].Value(theta_deg), curves_[1].Value(theta_deg), curves_[2].Value(theta_deg),
        curves_[3].Value(theta_deg);
    return k;
  }
  const Eigen::VectorXd& theta_deg() const { return theta_deg_; }

 private:
  Eigen::VectorXd theta_deg_;
  std::vector<TabulatedCurve> curves_;
};

struct CushionCurve {
  Eigen::VectorXd depth_m, F_h_N, F_v_N, F_res_N, alpha_rad;
};

// The cushion at approach offset 0: the block of offset 0, or linear in the
// offset between the two blocks around it.
CushionCurve CushionAtOffsetZero(const SpringTable& table, const std::string& name, const Log& log);

// Every approach offset's block of the cushion table, as it is (direction from
// the table's alpha).
std::vector<std::pair<double, CushionCurve>> CushionBlocks(const SpringTable& table);

struct EffectiveCurve {
  std::vector<SeriesSpring::Solution> points;
};

// The arm depths of the effective tables: `rubber_rows` evenly from 0 to the
// shallowest curve's end (where every curve is on the rubber, as before issue
// 26), on at that spacing to the deepest curve's end, then 8 rows graded out
// to `extra_m` past it on the steel (characteristics/steel_takeover.h).
Eigen::VectorXd ArmDepthsWithSteel(Eigen::Index rubber_rows, double shallowest_end_m, double deepest_end_m,
                                   double extra_m);

// "0.0121,0.0123,0.0119": each curve's arm depth where the steel takes over,
// for the tables' metadata steel_from_depth_m (simulate reports a passage
// past it as on the steel).
std::string SteelFromDepths(const std::vector<double>& depths_m);

// The series spring at each arm depth, each solve started from the previous.
EffectiveCurve Combine(const SeriesSpring& spring, const Eigen::VectorXd& arm_depth_m);

using NamedColumns = std::vector<std::pair<std::string, Eigen::VectorXd>>;

// The effective tables' columns by name, for TableContract::TableOf: the
// curves' rows one block after another, each block under its value of
// `grid_column` ("position_deg", "offset_m"; none when empty).
NamedColumns EffectiveColumnsByName(const std::string& grid_column, const std::vector<double>& grid_values,
                                    const std::vector<EffectiveCurve>& curves);

void AddGuideRingMetadata(TableMetadata& metadata);

// The effective characteristic at the load position for every approach offset
// of the cushion table: guide_ring_effective_offsets.csv.
SpringTable EffectiveOverOffsets(const Eigen::Matrix2d& k1, const SpringTable& cushion_table, const std::string& name,
                                 Eigen::Index rows, double position_deg, const std::string& hash,
                                 const TableProvenance& made_for);

// The pictures: the guide ring's characteristic beside its parts (Fig. 13),
// the hold-down ring's insert and moment (Fig. 9).
std::string GuideRingScript(const CushionCurve& cushion, const SpringTable& effective, double position_deg,
                            const Eigen::Matrix2d& k1);
std::string HoldDownScript(const HoldDownRingMoment& m, double lever_m, double contact_angle_rad);

}  // namespace simchair::combine
