#include "peers/simbody/simbody_carrier_engine.h"

// Simbody's headers come in as system headers (imported targets): their own
// deprecation and unused-parameter warnings under GCC 12 are not ours.
#include <Simbody.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <exception>
#include <string>

namespace simchair::peers::engine {

namespace {

using SimTK::Real;
using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;

Vec3 ToVec3(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The cyclic permutation x->y, y->z, z->x: a universal joint's Rx(a) Ry(b)
// conjugated by it is Ry(a) Rz(b); a pin's Rz(c) conjugated by it is Rx(c).
SimTK::Rotation CyclicPermutation() {
  // Row by row; columns are the images of x, y, z. (Built from its nine
  // entries: GCC 12 sees a false -Warray-bounds in Simbody's Mat33(0.0).)
  const SimTK::Mat33 q(0.0, 0.0, 1.0,  //
                       1.0, 0.0, 0.0,  //
                       0.0, 1.0, 0.0);
  return SimTK::Rotation(q, true);
}

SimTK::MassProperties MassPropertiesOf(const RigidBody& body) {
  const Eigen::Matrix3d& I = body.I_G;
  const SimTK::Inertia about_G(I(0, 0), I(1, 1), I(2, 2), 0.5 * (I(0, 1) + I(1, 0)), 0.5 * (I(0, 2) + I(2, 0)),
                               0.5 * (I(1, 2) + I(2, 1)));
  // Simbody wants the inertia about the body origin: the parallel-axis shift.
  const Vec3 p = ToVec3(body.p_OG);
  return SimTK::MassProperties(body.mass_kg, p, about_G.shiftFromMassCenter(p, body.mass_kg));
}

// The segment being integrated: set by the driver between runs, read by the
// Motion and the Force (each side of a breakpoint is evaluated with its own
// segment's formulas).
struct ActiveSegment {
  int index = 0;
};

class PrescribedK0 : public SimTK::Motion::Custom::Implementation {
 public:
  PrescribedK0(const std::function<K0Motion(int, double)>& motion, const ActiveSegment& active)
      : motion_(motion), active_(active) {}
  SimTK::Motion::Level getLevel(const State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
    Fill(motion_(active_.index, s.getTime()).q, nq, q);
  }
  void calcPrescribedPositionDot(const State& s, int nq, Real* q_dot) const override {
    Fill(motion_(active_.index, s.getTime()).q_dot, nq, q_dot);
  }
  void calcPrescribedPositionDotDot(const State& s, int nq, Real* q_ddot) const override {
    Fill(motion_(active_.index, s.getTime()).q_ddot, nq, q_ddot);
  }

 private:
  static void Fill(const Eigen::Vector3d& v, int nq, Real* out) {
    for (int i = 0; i < nq && i < 3; ++i) out[i] = v(i);
  }
  const std::function<K0Motion(int, double)>& motion_;
  const ActiveSegment& active_;
};

struct Bodies {
  SimTK::MobilizedBody::Planar k0;
  SimTK::MobilizedBody::Universal grip;
  SimTK::MobilizedBody::Pin body2;
};

class CarrierLoads : public SimTK::Force::Custom::Implementation {
 public:
  CarrierLoads(const CarrierTree& tree, const Bodies& bodies, const std::function<Loads(int, const LoadState&)>& loads,
               const ActiveSegment& active)
      : tree_(tree), bodies_(bodies), loads_(loads), active_(active) {}

  void calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Rotation& R_W_0 = bodies_.k0.getBodyRotation(s);
    const SimTK::Rotation R_0_W = ~R_W_0;
    const Vec3& p_W_A = bodies_.k0.getBodyOriginLocation(s);
    const Vec3 p_CH_2 = ToVec3(tree_.p_CH_2), p_CP_2 = ToVec3(tree_.p_CP_2);
    LoadState in;
    in.t_s = s.getTime();
    in.q = Eigen::Vector3d(bodies_.grip.getOneQ(s, 0), bodies_.grip.getOneQ(s, 1), bodies_.body2.getOneQ(s, 0));
    in.q_dot = Eigen::Vector3d(bodies_.grip.getOneU(s, 0), bodies_.grip.getOneU(s, 1), bodies_.body2.getOneU(s, 0));
    in.z1_0 = ToEigen(R_0_W * bodies_.grip.getBodyRotation(s).z());
    in.p_AH_0 = ToEigen(R_0_W * (bodies_.body2.findStationLocationInGround(s, p_CH_2) - p_W_A));
    in.p_AP_0 = ToEigen(R_0_W * (bodies_.body2.findStationLocationInGround(s, p_CP_2) - p_W_A));
    const Loads out = loads_(active_.index, in);
    // The reactions on K0 are left out: its motion is prescribed, they would
    // change only K0's own mobilizer reaction, which nothing reads.
    bodies_.grip.applyBodyTorque(s, R_W_0 * ToVec3(out.M_1_0), body_forces);
    if (out.F_H_0.squaredNorm() > 0.0)
      bodies_.body2.applyForceToBodyPoint(s, p_CH_2, R_W_0 * ToVec3(out.F_H_0), body_forces);
    if (out.F_P_0.squaredNorm() > 0.0)
      bodies_.body2.applyForceToBodyPoint(s, p_CP_2, R_W_0 * ToVec3(out.F_P_0), body_forces);
  }
  Real calcPotentialEnergy(const State&) const override { return 0.0; }

 private:
  const CarrierTree& tree_;
  const Bodies& bodies_;
  const std::function<Loads(int, const LoadState&)>& loads_;
  const ActiveSegment& active_;
};

Sample SampleOf(const SimTK::MultibodySystem& system, const SimTK::SimbodyMatterSubsystem& matter, const Bodies& bodies,
                int segment, const State& integrated) {
  State state = integrated;
  system.realize(state, Stage::Acceleration);
  SimTK::Vector_<SimTK::SpatialVec> reactions;
  matter.calcMobilizerReactionForces(state, reactions);
  const SimTK::Rotation R_1_W = ~bodies.grip.getBodyRotation(state);
  const SimTK::SpatialVec& at_C = reactions[bodies.body2.getMobilizedBodyIndex()];  // (moment, force)
  const SimTK::SpatialVec& at_A = reactions[bodies.grip.getMobilizedBodyIndex()];
  Sample sample;
  sample.t_s = state.getTime();
  sample.segment = segment;
  sample.q =
      Eigen::Vector3d(bodies.grip.getOneQ(state, 0), bodies.grip.getOneQ(state, 1), bodies.body2.getOneQ(state, 0));
  sample.q_dot =
      Eigen::Vector3d(bodies.grip.getOneU(state, 0), bodies.grip.getOneU(state, 1), bodies.body2.getOneU(state, 0));
  sample.MC_1 = ToEigen(R_1_W * at_C[0]);
  sample.C_1 = ToEigen(R_1_W * at_C[1]);
  sample.MA_1 = ToEigen(R_1_W * at_A[0]);
  sample.A_1 = ToEigen(R_1_W * at_A[1]);
  return sample;
}

// After K0's prescribed u jumped by du_p at fixed q: the free u's change by
// du_f with M_ff du_f = -M_fp du_p, so that the free generalized momenta
// (M u)_f are what stays continuous. (Through the mobilizers' own accessors:
// State's inline updU() would compile a copy of Simbody's cache bookkeeping
// into this program, which then stands in for the library's own at run time
// and does not match it.)
void KeepFreeMomenta(const SimTK::MultibodySystem& system, const SimTK::SimbodyMatterSubsystem& matter,
                     const Bodies& bodies, const Eigen::Vector3d& k0_u_before, State* state) {
  system.realize(*state, Stage::Position);
  SimTK::Matrix M;
  matter.calcM(*state, M);
  const int k0_first = static_cast<int>(bodies.k0.getFirstUIndex(*state));
  const int grip_first = static_cast<int>(bodies.grip.getFirstUIndex(*state));
  const int free_index[3] = {grip_first, grip_first + 1, static_cast<int>(bodies.body2.getFirstUIndex(*state))};
  Eigen::Matrix3d M_ff;
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k)
      rhs(a) -= M(free_index[a], k0_first + k) * (bodies.k0.getOneU(*state, k) - k0_u_before(k));
    for (int b = 0; b < 3; ++b) M_ff(a, b) = M(free_index[a], free_index[b]);
  }
  const Eigen::Vector3d du_f = M_ff.ldlt().solve(rhs);
  bodies.grip.setOneU(*state, 0, bodies.grip.getOneU(*state, 0) + du_f(0));
  bodies.grip.setOneU(*state, 1, bodies.grip.getOneU(*state, 1) + du_f(1));
  bodies.body2.setOneU(*state, 0, bodies.body2.getOneU(*state, 0) + du_f(2));
}

}  // namespace

Result Integrate(const CarrierTree& tree, const std::vector<Segment>& segments,
                 const std::function<K0Motion(int, double)>& motion,
                 const std::function<Loads(int, const LoadState&)>& loads, const Eigen::Vector3d& q0,
                 const Eigen::Vector3d& q_dot0, const Settings& settings) {
  if (segments.empty()) throw std::runtime_error("no segments to integrate");
  ActiveSegment active;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, Vec3(0.0, 0.0, -tree.gravity_m_per_s2));

  // K0 needs a mass to be a body; its motion is prescribed, so the value
  // reaches nothing that is compared.
  const SimTK::Body::Rigid k0_body(
      SimTK::MassProperties(1.0, Vec3(0.0, 0.0, 0.0), SimTK::Inertia(1.0, 1.0, 1.0, 0.0, 0.0, 0.0)));
  const SimTK::Rotation Q = CyclicPermutation();
  Bodies bodies;
  bodies.k0 = SimTK::MobilizedBody::Planar(matter.Ground(), SimTK::Transform(), k0_body, SimTK::Transform());
  bodies.grip = SimTK::MobilizedBody::Universal(bodies.k0, SimTK::Transform(Q),
                                                SimTK::Body::Rigid(MassPropertiesOf(tree.grip)), SimTK::Transform(Q));
  bodies.body2 = SimTK::MobilizedBody::Pin(bodies.grip, SimTK::Transform(Q, ToVec3(tree.p_AC_1)),
                                           SimTK::Body::Rigid(MassPropertiesOf(tree.body2)), SimTK::Transform(Q));
  SimTK::Motion::Custom k0_motion(bodies.k0, new PrescribedK0(motion, active));
  SimTK::Force::Custom carrier_loads(forces, new CarrierLoads(tree, bodies, loads, active));

  Result result;
  try {
    State state = system.realizeTopology();
    bodies.grip.setOneQ(state, 0, q0(0));
    bodies.grip.setOneQ(state, 1, q0(1));
    bodies.body2.setOneQ(state, 0, q0(2));
    bodies.grip.setOneU(state, 0, q_dot0(0));
    bodies.grip.setOneU(state, 1, q_dot0(1));
    bodies.body2.setOneU(state, 0, q_dot0(2));
    state.setTime(segments.front().t_begin_s);
    const double dt_out = settings.output_interval_s;
    const double t_final = segments.back().t_end_s;
    long next_sample = 0;
    for (size_t i = 0; i < segments.size(); ++i) {
      const Segment& segment = segments[i];
      active.index = static_cast<int>(i);
      // K0's q, q' from this segment's formulas (q' jumps where Omega does);
      // the free mobilizers' q, u stay as they are.
      const Eigen::Vector3d k0_u_before(bodies.k0.getOneU(state, 0), bodies.k0.getOneU(state, 1),
                                        bodies.k0.getOneU(state, 2));
      state.invalidateAll(Stage::Time);
      system.realize(state, Stage::Time);
      system.prescribe(state);
      if (settings.at_switch == SwitchContinuity::kMomenta && i > 0)
        KeepFreeMomenta(system, matter, bodies, k0_u_before, &state);
      SimTK::RungeKuttaMersonIntegrator integrator(system);
      integrator.setAccuracy(settings.accuracy);
      integrator.setMaximumStepSize(settings.max_step_s);
      integrator.setAllowInterpolation(false);  // samples are steps, not interpolants
      integrator.initialize(state);
      auto advance_to = [&](double t) {
        while (integrator.getTime() < t) integrator.stepTo(t, segment.t_end_s);
      };
      for (;;) {
        const double t_sample = static_cast<double>(next_sample) * dt_out;
        if (t_sample > segment.t_end_s + 1e-12 * dt_out || t_sample > t_final + 1e-12 * dt_out) break;
        advance_to(std::min(t_sample, segment.t_end_s));
        result.samples.push_back(SampleOf(system, matter, bodies, active.index, integrator.getState()));
        ++next_sample;
      }
      advance_to(segment.t_end_s);
      result.steps += integrator.getNumStepsTaken();
      result.realizations += integrator.getNumRealizations();
      state = integrator.getState();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("Simbody: ") + e.what());
  }
  return result;
}

}  // namespace simchair::peers::engine
