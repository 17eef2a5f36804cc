#include "peers/simbody/simbody_hunt_crossley_impact.h"

#include <Simbody.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace simchair::peers::engine {

ImpactResult SimulateHalfSpaceImpact(const HalfSpaceImpact& impact) {
  using SimTK::Vec3;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::GeneralContactSubsystem contacts(system);
  const SimTK::ContactSetIndex set = contacts.createContactSet();
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(impact.mass_kg, Vec3(0), SimTK::UnitInertia(1.0) * impact.mass_kg));
  SimTK::MobilizedBody::Translation sphere(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  contacts.addBody(set, sphere, SimTK::ContactGeometry::Sphere(impact.sphere_radius_m), SimTK::Transform());
  // A HalfSpace occupies x > 0 of its frame: its x axis points into the solid, against the normal.
  const double angle = std::atan2(-impact.plane_normal.y(), -impact.plane_normal.x());
  contacts.addBody(set, matter.Ground(), SimTK::ContactGeometry::HalfSpace(),
                   SimTK::Transform(SimTK::Rotation(angle, SimTK::ZAxis),
                                    Vec3(impact.plane_point.x(), impact.plane_point.y(), 0.0)));
  SimTK::HuntCrossleyForce hc(forces, contacts, set);
  for (int surface = 0; surface < 2; ++surface)
    hc.setBodyParameters(SimTK::ContactSurfaceIndex(surface), impact.modulus_Pa, impact.dissipation_s_per_m, 0.0,
                         0.0, 0.0);
  ImpactResult result;
  try {
    SimTK::State state = system.realizeTopology();
    sphere.setQToFitTranslation(state, Vec3(impact.centre0.x(), impact.centre0.y(), 0.0));
    sphere.setUToFitLinearVelocity(state, Vec3(impact.velocity0.x(), impact.velocity0.y(), 0.0));
    SimTK::RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(impact.accuracy);
    integrator.setAllowInterpolation(false);  // samples are steps, not interpolants
    integrator.initialize(state);
    for (long k = 0;; ++k) {
      const double t = static_cast<double>(k) * impact.sample_interval_s;
      if (t > impact.duration_s + 1e-12) break;
      while (integrator.getTime() < t) integrator.stepTo(t);
      const SimTK::State& s = integrator.getState();
      system.realize(s, SimTK::Stage::Velocity);
      const Vec3 p = sphere.getBodyOriginLocation(s), v = sphere.getBodyOriginVelocity(s);
      result.samples.push_back({s.getTime(), Eigen::Vector2d(p[0], p[1]), Eigen::Vector2d(v[0], v[1])});
    }
    result.steps = integrator.getNumStepsTaken();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("Simbody: ") + e.what());
  }
  return result;
}

}  // namespace simchair::peers::engine
