#include "characteristics/steel_takeover.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {

double SeriesStiffness(double a, double b) {
  if (std::isinf(a)) return b;
  if (std::isinf(b)) return a;
  return 1.0 / (1.0 / a + 1.0 / b);
}

RubberCurveOnSteel ContinueOnSteel(const Eigen::VectorXd& depth, const Eigen::VectorXd& force, double k_steel,
                                   double extra_depth_m, int steel_rows, const std::string& name, double k_layer) {
  const Eigen::Index n = depth.size();
  if (n < 2 || force.size() != n) throw InputError(name + ": expected at least two rows of depth and force");
  if (!(k_steel > 0.0) || std::isnan(k_steel) || !(k_layer > 0.0)) {
    std::ostringstream m;
    m << name << ": steel stiffness " << k_steel << " N/m, rubber layer " << k_layer
      << " N/m: expected positive stiffnesses";
    throw InputError(m.str());
  }
  if (!(extra_depth_m > 0.0) || steel_rows < 1) throw InputError(name + ": expected rows past the rubber");
  RubberCurveOnSteel c;
  c.steel_from_depth_m = depth(n - 1);
  c.stiffness_past_N_per_m = SeriesStiffness(k_steel, k_layer);
  const double rubber_end_slope = (force(n - 1) - force(n - 2)) / (depth(n - 1) - depth(n - 2));
  if (!(c.stiffness_past_N_per_m > rubber_end_slope)) {
    std::ostringstream m;
    m << name << ": the steel behind the rubber (" << c.stiffness_past_N_per_m
      << " N/m) is softer than the rubber's last segment (" << rubber_end_slope
      << " N/m at " << c.steel_from_depth_m << " m); expected a stiffer steel (hold_down_ring.steel_stiffness)";
    throw InputError(m.str());
  }
  c.depth_m.resize(n + steel_rows);
  c.force_N.resize(n + steel_rows);
  c.depth_m.head(n) = depth;
  c.force_N.head(n) = force;
  for (int i = 1; i <= steel_rows; ++i) {
    const double u = static_cast<double>(i) / steel_rows;
    const double d = c.steel_from_depth_m + extra_depth_m * u * u;
    c.depth_m(n - 1 + i) = d;
    c.force_N(n - 1 + i) = ForceOnSteel(c, d);
  }
  return c;
}

double ForceOnSteel(const RubberCurveOnSteel& c, double d) {
  const Eigen::Index end = [&] {
    Eigen::Index i = 0;
    while (i + 1 < c.depth_m.size() && c.depth_m(i) < c.steel_from_depth_m) ++i;
    return i;
  }();
  return c.force_N(end) + c.stiffness_past_N_per_m * (d - c.steel_from_depth_m);
}

}  // namespace simchair
