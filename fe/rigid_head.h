// The rigid hanger head pressed into the 3-D insert segment (paper Figs. 7-8)
// and the steel beside the insert, as signed distance functions phi(x) (> 0
// outside the steel, < 0 inside) with the outward unit normal n = grad phi,
// templated so that the contact tangent is an exact derivative
// (solid_contact.h); the 3-D counterpart of rigid_indenter.h.
//   capsule: a cylinder of `radius` with hemispherical ends, its straight
//            length `length` along `axis` (installation key
//            [hold_down_ring] head_length; 0: a sphere):
//            phi = |x - closest point of the axis segment| - radius;
//   flat:    the steel is {x : (x - centre) . face_normal < 0};
//   revolved line: the steel beside an insert swept along the ring's arc, a
//            line of the section turned about the sweep's axis (a cone or
//            cylinder; through `centre` along `axis`): in the meridian
//            half-plane of x, with a along the axis and rho the distance from
//            it, phi = n_a a + n_rho rho + offset ((n_a, n_rho) = meridian_normal,
//            unit), the exact distance to the surface while its nearest point
//            is off the axis.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace simchair {

struct RigidHead {
  enum class Shape { kCapsule, kFlat, kRevolvedLine };
  Shape shape = Shape::kCapsule;
  double radius_m = 0.0;
  double length_m = 0.0;                                      // straight part (0: sphere)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            // unit, along the straight part
  Eigen::Vector3d face_normal = Eigen::Vector3d::UnitY();     // flat: unit, from the steel into the rubber
  Eigen::Vector2d meridian_normal = Eigen::Vector2d::UnitY(); // revolved line: (n_a, n_rho), unit, into the rubber
  double offset_m = 0.0;                                      // revolved line

  template <typename T>
  T SignedDistance(const Eigen::Matrix<T, 3, 1>& x, const Eigen::Vector3d& centre, Eigen::Matrix<T, 3, 1>* n) const {
    using std::sqrt;
    const Eigen::Matrix<T, 3, 1> d = x - centre.cast<T>();
    if (shape == Shape::kFlat) {
      *n = face_normal.cast<T>();
      return d.dot(face_normal.cast<T>());
    }
    if (shape == Shape::kRevolvedLine) {
      const T a = d.dot(axis.cast<T>());
      const Eigen::Matrix<T, 3, 1> r = d - a * axis.cast<T>();
      const T rho = sqrt(r.squaredNorm());
      *n = T(meridian_normal.x()) * axis.cast<T>() + (T(meridian_normal.y()) / rho) * r;
      return T(meridian_normal.x()) * a + T(meridian_normal.y()) * rho + T(offset_m);
    }
    // Closest point of the axis segment [-L/2, L/2] (a clamp: phi is C1
    // across the ends of the straight part, the normal continuous).
    T t = d.dot(axis.cast<T>());
    const T half = T(0.5 * length_m);
    if (t > half) t = half;
    if (t < -half) t = -half;
    const Eigen::Matrix<T, 3, 1> r = d - t * axis.cast<T>();
    const T distance = sqrt(r.squaredNorm());
    *n = r / distance;
    return distance - T(radius_m);
  }
};

// Where the head is: its centre, and how far it has turned about the Z axis
// through it since s = 0 (radians, right-handed about +Z: the ring's tangent
// at the head, the axis of the grip's side swing phi about A). A sphere, or a
// capsule along Z, is the same shape after the turn; the friction sees its
// surface move (solid_contact.h).
struct HeadPose {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  double angle_rad = 0.0;
};

}  // namespace simchair
