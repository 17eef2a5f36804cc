// Fatigue damage of counted stress cycles: an S-N curve and Miner's rule
// (Palmgren-Miner linear damage sum, D = sum n_i / N_i).
//
// S-N curve, EN 1993-1-9:2005 section 7.1 and Fig. 7.1 (direct stress ranges):
// the detail category Delta_sigma_C is the range at N_C = 2e6 cycles; slope
// m1 = 3 down to the constant-amplitude fatigue limit Delta_sigma_D at the
// knee N_D = 5e6, slope m2 = 5 down to the cut-off limit Delta_sigma_L at
// N_L = 1e8; ranges below Delta_sigma_L do no damage:
//   N = N_C (Delta_sigma_C / Delta_sigma)^m1          for Delta_sigma >= Delta_sigma_D
//   N = N_D (Delta_sigma_D / Delta_sigma)^m2          for Delta_sigma_L <= Delta_sigma < Delta_sigma_D
// (Delta_sigma_D = (2/5)^(1/3) Delta_sigma_C = 0.737 Delta_sigma_C, Delta_sigma_L
// = (5/100)^(1/5) Delta_sigma_D = 0.549 Delta_sigma_D with the defaults). Or a
// curve of explicit points (N_i, Delta_sigma_i), straight between them in
// log-log, the first segment's slope extended above the first point, no damage
// below the last point's range (its cut-off).
//
// Partial factors, EN 1993-1-9 section 8 (8.1): the damage of a range is that
// of gamma_Ff Delta_sigma on the curve divided by gamma_Mf, i.e.
// N(gamma_Ff gamma_Mf Delta_sigma) on the unfactored curve.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "characteristics/rainflow_count.h"

namespace simchair {

struct SnPoint {
  double cycles = 0.0;
  double range_Pa = 0.0;
};

class SnCurve {
 public:
  // EN 1993-1-9 form; InputError naming `where` for non-positive values or a
  // knee not between N_C and the cut-off.
  static SnCurve Eurocode(double delta_sigma_C_Pa, double m1 = 3.0, double m2 = 5.0, double knee_cycles = 5e6,
                          double cutoff_cycles = 1e8, const std::string& where = "S-N curve");
  // Explicit points, >= 2, cycles strictly increasing and ranges strictly
  // decreasing, all positive (InputError naming `where` and the point).
  static SnCurve FromPoints(std::vector<SnPoint> points, const std::string& where = "S-N curve");

  // Cycles to failure at a range (Pa); +infinity below the cut-off and for 0.
  double CyclesToFailure(double range_Pa) const;
  // The range (Pa) whose cycles to failure are `cycles` (the curve's inverse;
  // on the extended first segment above the first point); cycles beyond the
  // cut-off give the cut-off range.
  double RangeAt(double cycles) const;

  const std::vector<SnPoint>& points() const { return points_; }  // knee points, cycles increasing
  double cutoff_range_Pa() const { return points_.back().range_Pa; }

 private:
  std::vector<SnPoint> points_;  // log-log straight between them
};

struct PartialFactors {
  double load = 1.0;      // gamma_Ff
  double strength = 1.0;  // gamma_Mf
};

// Miner's sum of the cycles (ranges in `range_unit_Pa` Pa, e.g. 1e6 for MPa).
double MinerDamage(const std::vector<RainflowCycle>& cycles, const SnCurve& curve, const PartialFactors& factors,
                   double range_unit_Pa = 1.0);

// Equivalent constant-amplitude range at N_C = 2e6 cycles (EN 1993-1-9
// Delta_sigma_E,2, unfactored Pa): the range of which 2e6 cycles, factored as
// the spectrum was, do the same damage D on the line through the curve at 2e6
// with its slope there (m1): gamma_Ff gamma_Mf Delta_sigma_E,2 =
// Delta_sigma_C D^(1/m1), so Delta_sigma_E,2 <= Delta_sigma_C / (gamma_Ff
// gamma_Mf) exactly when D <= 1. 0 for D = 0.
inline constexpr double kReferenceCycles = 2e6;
double EquivalentRangeAt2e6(double damage, const SnCurve& curve, const PartialFactors& factors);

}  // namespace simchair
