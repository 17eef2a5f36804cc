// The rings' rubber dissipates (issue 27 "ring damping from the rubber"): a
// Hunt-Crossley contact law (K. H. Hunt, F. R. E. Crossley, J. Appl. Mech. 42
// (1975) 440-445) on the ring's elastic force-depth curve,
//   F = F_el(d) max(0, 1 + c d'),   d the depth, d' its rate, c in s/m,
// which vanishes at zero depth with F_el (no force jump at first touch, unlike
// a spring-dashpot), dissipates F_el c d'^2 >= 0 and never pulls: when the
// rubber would have to pull the head back as it leaves faster than 1/c, the
// force is zero instead (docs/dynamics.md "Ring damping").
//
// c from the rubber's loss factor eta ([rubbers.NAME] loss_factor): for small
// c v an impact at depth rate v loses (4/3) c v of its kinetic energy on a
// linear and on a Hertzian curve alike (restitution e = 1 - (2/3) c v); a
// viscoelastic contact of loss factor eta loses pi eta per impact (half a
// period of its own oscillation, e = 1 - pi eta / 2). They agree at the
// reference depth rate v_ref:
//   c = 3 pi eta / (4 v_ref),  v_ref = 0.1 m/s
// (the depth rate at which the reference's chairs meet the rings: 0.03-0.3
// m/s); Hunt-Crossley's loss grows with the rate, the loss factor's does not,
// so slower contacts lose less and faster ones more than pi eta.
#pragma once

namespace simchair {

inline constexpr double kLossFactorReferenceDepthRate_m_per_s = 0.1;

// c = 3 pi eta / (4 v_ref), s/m; 0 for eta = 0.
double HuntCrossleyDamping_s_per_m(double loss_factor);

// F_el max(0, 1 + c d'): exactly F_el for c = 0.
double HuntCrossleyForce_N(double elastic_force_N, double damping_s_per_m, double depth_rate_m_per_s);

}  // namespace simchair
