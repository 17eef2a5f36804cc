// The coefficient of restitution of the Hunt-Crossley law F = F_el(d) (1 + c d')
// in closed form (K. H. Hunt, F. R. E. Crossley 1975): m v dv/dd = -F_el(d)
// (1 + c v) separates, so in and out at d = 0 give c v_in - ln(1 + c v_in) =
// -c e v_in - ln(1 - c e v_in) for any F_el. Shared by the law's own test
// (tests/dynamics/ring_contact_damping_test.cpp) and the Simbody peer
// (tests/peers/hunt_crossley_simbody_peer_test.cpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace simchair::testing {

// e for x = c v_in, by bisection on (0, min(1, 1/x)) to round-off.
inline double HuntCrossleyRestitution(double x) {
  if (x == 0.0) return 1.0;  // elastic
  const double target = x - std::log1p(x);
  double lo = 0.0, hi = std::min(1.0, (1.0 - 1e-15) / x);
  for (int i = 0; i < 200; ++i) {
    const double e = 0.5 * (lo + hi);
    (-x * e - std::log1p(-x * e) < target ? lo : hi) = e;
  }
  return 0.5 * (lo + hi);
}

}  // namespace simchair::testing
