// The Simbody side of the damped ring-contact peer (issue 27): a sphere on a
// free translation mobilizer (no gravity) thrown at a half-space on Ground,
// the contact Simbody's own HuntCrossleyForce (GeneralContactSubsystem,
// ContactGeometry::Sphere and ::HalfSpace, friction off):
//   f = k x^(3/2) (1 + 3/2 c x'),  k = (4/3) sqrt(R) E,
// with E the contact's effective modulus (both surfaces given `modulus_Pa`:
// E = modulus / 2^(3/2)) and c both surfaces' `dissipation_s_per_m`. The
// motion is in Simbody's XY plane, (X, Y) = (r, z) of the wheel's
// radial-vertical half-plane. Plain data only: Simbody 3.7 is C++17, this unit
// is the second of simchair_peers_simbody (see simbody_carrier_engine.h).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace simchair::peers::engine {

struct HalfSpaceImpact {
  double mass_kg = 0.0;
  double sphere_radius_m = 0.0;
  double modulus_Pa = 0.0;           // each surface's plane-strain modulus
  double dissipation_s_per_m = 0.0;  // each surface's c (Simbody's: the force has 3/2 c)
  Eigen::Vector2d plane_point = Eigen::Vector2d::Zero();   // on the half-space's face
  Eigen::Vector2d plane_normal = Eigen::Vector2d::UnitX(); // unit, out of the half-space (towards the sphere)
  Eigen::Vector2d centre0 = Eigen::Vector2d::Zero(), velocity0 = Eigen::Vector2d::Zero();
  double duration_s = 0.0, sample_interval_s = 0.0;
  double accuracy = 1e-10;
};

struct ImpactSample {
  double t_s = 0.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();
};

struct ImpactResult {
  std::vector<ImpactSample> samples;  // every sample_interval_s from 0 (each an integrator step end)
  long steps = 0;
};

// std::runtime_error ("Simbody: ...") when Simbody fails.
ImpactResult SimulateHalfSpaceImpact(const HalfSpaceImpact& impact);

}  // namespace simchair::peers::engine
