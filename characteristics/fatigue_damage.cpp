#include "characteristics/fatigue_damage.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace

SnCurve SnCurve::Eurocode(double delta_sigma_C_Pa, double m1, double m2, double knee_cycles, double cutoff_cycles,
                          const std::string& where) {
  const std::pair<const char*, double> values[] = {{"delta_sigma_c", delta_sigma_C_Pa},
                                                   {"m1", m1},
                                                   {"m2", m2},
                                                   {"knee_cycles", knee_cycles},
                                                   {"cutoff_cycles", cutoff_cycles}};
  for (const auto& [name, value] : values)
    if (!(value > 0.0) || !std::isfinite(value))
      throw InputError(where + ": " + name + " = " + Number(value) + ", expected a positive finite number");
  if (!(knee_cycles >= kReferenceCycles && cutoff_cycles > knee_cycles))
    throw InputError(where + ": knee_cycles = " + Number(knee_cycles) + ", cutoff_cycles = " + Number(cutoff_cycles) +
                     ": expected 2e6 <= knee_cycles < cutoff_cycles (EN 1993-1-9: 5e6 and 1e8)");
  SnCurve curve;
  const double knee_range = delta_sigma_C_Pa * std::pow(kReferenceCycles / knee_cycles, 1.0 / m1);
  const double cutoff_range = knee_range * std::pow(knee_cycles / cutoff_cycles, 1.0 / m2);
  curve.points_ = {{kReferenceCycles, delta_sigma_C_Pa}, {knee_cycles, knee_range}, {cutoff_cycles, cutoff_range}};
  if (knee_cycles == kReferenceCycles) curve.points_.erase(curve.points_.begin());
  return curve;
}

SnCurve SnCurve::FromPoints(std::vector<SnPoint> points, const std::string& where) {
  if (points.size() < 2)
    throw InputError(where + ": " + std::to_string(points.size()) +
                     " points, expected at least 2 [cycles, range_Pa] pairs");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SnPoint& p = points[i];
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!(p.cycles > 0.0) || !(p.range_Pa > 0.0) || !std::isfinite(p.cycles) || !std::isfinite(p.range_Pa))
      throw InputError(at + ": [" + Number(p.cycles) + ", " + Number(p.range_Pa) +
                       "], expected positive finite cycles and range (Pa)");
    if (i > 0 && !(p.cycles > points[i - 1].cycles && p.range_Pa < points[i - 1].range_Pa))
      throw InputError(at + ": [" + Number(p.cycles) + ", " + Number(p.range_Pa) +
                       "], expected more cycles and a smaller range than the point before");
  }
  SnCurve curve;
  curve.points_ = std::move(points);
  return curve;
}

double SnCurve::CyclesToFailure(double range_Pa) const {
  if (!(range_Pa >= cutoff_range_Pa())) return std::numeric_limits<double>::infinity();
  // The segment whose lower range end is at or below range_Pa (the first
  // segment extended above its first point).
  std::size_t i = 1;
  while (i + 1 < points_.size() && range_Pa < points_[i].range_Pa) ++i;
  const SnPoint& a = points_[i - 1];
  const SnPoint& b = points_[i];
  const double slope = std::log(b.cycles / a.cycles) / std::log(a.range_Pa / b.range_Pa);  // m of the segment
  return a.cycles * std::pow(a.range_Pa / range_Pa, slope);
}

double SnCurve::RangeAt(double cycles) const {
  if (cycles >= points_.back().cycles) return points_.back().range_Pa;
  std::size_t i = 1;
  while (i + 1 < points_.size() && cycles > points_[i].cycles) ++i;
  const SnPoint& a = points_[i - 1];
  const SnPoint& b = points_[i];
  const double slope = std::log(b.cycles / a.cycles) / std::log(a.range_Pa / b.range_Pa);
  return a.range_Pa * std::pow(a.cycles / cycles, 1.0 / slope);
}

double MinerDamage(const std::vector<RainflowCycle>& cycles, const SnCurve& curve, const PartialFactors& factors,
                   double range_unit_Pa) {
  const double factor = factors.load * factors.strength * range_unit_Pa;
  double damage = 0.0;
  for (const RainflowCycle& c : cycles) damage += c.count / curve.CyclesToFailure(factor * c.range);
  return damage;
}

double EquivalentRangeAt2e6(double damage, const SnCurve& curve, const PartialFactors& factors) {
  if (!(damage > 0.0)) return 0.0;
  // On the straight line through the curve at 2e6 cycles with its slope m
  // there (m1 = 3 for EN 1993-1-9), extended both ways: 2e6 cycles of
  // gamma Delta_sigma_E,2 do the damage D, so
  // gamma Delta_sigma_E,2 = Delta_sigma(2e6) D^(1/m). Unlike the curve's own
  // inverse, this stays defined (and continuous) for D below 2e6/N_L, where
  // the equivalent range lies under the cut-off.
  const std::vector<SnPoint>& p = curve.points();
  std::size_t i = 1;
  while (i + 1 < p.size() && kReferenceCycles > p[i].cycles) ++i;
  const double m = std::log(p[i].cycles / p[i - 1].cycles) / std::log(p[i - 1].range_Pa / p[i].range_Pa);
  const double range_2e6 = p[i - 1].range_Pa * std::pow(p[i - 1].cycles / kReferenceCycles, 1.0 / m);
  return range_2e6 * std::pow(damage, 1.0 / m) / (factors.load * factors.strength);
}

}  // namespace simchair
