// Where the steel takes over behind a rubber (issue 26; docs/characteristics.md
// "Where the steel takes over"). The hanger head presses the hold-down ring's
// insert against the ring's steel (paper Fig. 7: RHS with a welded-on angle
// section, "very stiff"), the hanger arm the cushion against the guide ring's
// tube (Fig. 10). The rubber between them cannot go to zero thickness: past
// the deepest depth d_e the rubber FE computed, the layer left is taken as
// locked and the force rises with what is behind it -- a rubber layer between
// two rigid bodies, springs in series:
//   F(d) = F(d_e) + k_past (d - d_e),   1/k_past = 1/k_steel + 1/k_layer,
// k_layer the locked layer's own stiffness (infinite: the rubber locked rigid,
// as simchair combine takes it, so k_past = k_steel). The guide ring's
// version, with the 2x2 k1 of the ring's beam model, is SeriesSpring on the
// steel (series_spring.h).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace simchair {

// 1 / (1/a + 1/b) in N/m; an infinite stiffness is a rigid spring (the other's).
double SeriesStiffness(double a_N_per_m, double b_N_per_m);

struct RubberCurveOnSteel {
  Eigen::VectorXd depth_m, force_N;  // the rubber's rows, then the steel's
  double steel_from_depth_m = 0.0;   // d_e: the rubber's deepest computed depth
  double stiffness_past_N_per_m = 0.0;  // k_past
};

// The insert's force-depth curve (depth strictly increasing) continued on the
// steel by `steel_rows` rows out to d_e + extra_depth_m, graded (d_e + extra
// (i/rows)^2) so that the monotone cubic the passages read rounds the kink at
// d_e within a small fraction of the extra depth. InputError (naming
// `name`) for a stiffness that is not positive or a steel softer than the
// rubber's last segment (then the steel would not be what takes over).
RubberCurveOnSteel ContinueOnSteel(const Eigen::VectorXd& depth_m, const Eigen::VectorXd& force_N,
                                   double steel_stiffness_N_per_m, double extra_depth_m, int steel_rows,
                                   const std::string& name,
                                   double layer_stiffness_N_per_m = std::numeric_limits<double>::infinity());

// The modelled force at a depth past d_e (linear there): F(d_e) + k_past (d - d_e).
double ForceOnSteel(const RubberCurveOnSteel& curve, double depth_m);

}  // namespace simchair
