// A ring's lead-in (docs/dynamics.md "Lead-ins"): over the wheel angle
// theta_L after the entry the ring eases from clear -- retracted by its
// clearance (the hold-down insert along its normal by its thickness; the
// guide ring's centre line towards the wheel axis by the cushion's reach,
// tube + cushion + arm radius) -- to its full position,
//   retraction = clearance (1 - h(theta / theta_L)),  h(u) = 10u^3 - 15u^4 + 6u^5,
// the quintic smoothstep of the lift ramp (bull_wheel_path.h): position,
// velocity and acceleration of the surface continuous, so the force has no
// kink where the lead-in ends and needs no segment boundary there. theta =
// (s - s_entry) / R; theta_L = 0: the ring in place from the entry instant.
#pragma once

namespace simchair {

struct RingLeadIn {
  double lead_in_rad = 0.0;    // theta_L; 0 = no lead-in
  double clearance_m = 0.0;    // retraction at the entry instant
  double rope_radius_m = 0.0;  // R
  double entry_s_m = 0.0;      // s at the entry (straight_before)
  double speed_m_per_s = 0.0;  // s', for the rate
};

struct LeadInRetraction {
  double m = 0.0;
  double rate_m_per_s = 0.0;  // d/dt, negative while the ring eases in
};

// At rope travel s (m).
LeadInRetraction RetractionAt(const RingLeadIn& lead_in, double s_m);

}  // namespace simchair
