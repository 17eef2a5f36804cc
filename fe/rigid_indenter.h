// Rigid analytic indenters that are pressed into the rubber: the rounded hanger
// head of the hold-down ring (paper Figs. 7-8: a circle in the section), the
// hanger arm on the guide-ring cushion (Figs. 13-14: a circle), a flat, and a
// rounded punch (flat face with rounded corners). Each is a signed distance
// function phi(x) (> 0 outside the steel, < 0 inside: penetration) with its
// outward unit normal n = grad phi, templated so that the contact tangent is an
// exact derivative. `centre` is the indenter's current reference point; it
// translates, and may turn (IndenterPose: the friction sees the turn).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace simchair {

struct RigidIndenter {
  enum class Shape { kCircle, kFlat, kRoundedPunch };
  Shape shape = Shape::kCircle;
  double radius_m = 0.0;              // circle radius; corner radius of the rounded punch
  double half_width_m = 0.0;          // rounded punch: half the face width (>= radius)
  double half_height_m = 0.0;         // rounded punch: half the body height (>= radius)
  // Flat: the steel occupies {x : (x - centre) . normal < 0}. Rounded punch:
  // its face normal (pointing from the punch into the rubber, i.e. against the
  // approach direction). Unit vector.
  Eigen::Vector2d face_normal = Eigen::Vector2d(0.0, -1.0);

  template <typename T>
  T SignedDistance(const Eigen::Matrix<T, 2, 1>& x, const Eigen::Vector2d& centre, Eigen::Matrix<T, 2, 1>* n) const {
    using std::abs;
    using std::sqrt;
    const Eigen::Matrix<T, 2, 1> d = x - centre.cast<T>();
    switch (shape) {
      case Shape::kCircle: {
        const T r = sqrt(d.squaredNorm());
        *n = d / r;
        return r - T(radius_m);
      }
      case Shape::kFlat: {
        *n = face_normal.cast<T>();
        return d.dot(face_normal.cast<T>());
      }
      case Shape::kRoundedPunch: {
        // Local axes: e_n along the face normal, e_t along the face.
        const Eigen::Vector2d e_n = face_normal, e_t(-face_normal.y(), face_normal.x());
        const T xn = d.dot(e_n.cast<T>()), xt = d.dot(e_t.cast<T>());
        // Rounded box: |local| - (half extents - r), then distance to that core box minus r.
        const T qn = abs(xn) - T(half_height_m - radius_m), qt = abs(xt) - T(half_width_m - radius_m);
        const T sn = xn < T(0.0) ? T(-1.0) : T(1.0), st = xt < T(0.0) ? T(-1.0) : T(1.0);
        if (qn > T(0.0) && qt > T(0.0)) {  // corner region
          const T r = sqrt(qn * qn + qt * qt);
          *n = (sn * qn / r) * e_n.cast<T>() + (st * qt / r) * e_t.cast<T>();
          return r - T(radius_m);
        }
        if (qn >= qt) {  // nearest the face (or its opposite)
          *n = sn * e_n.cast<T>();
          return qn - T(radius_m);
        }
        *n = st * e_t.cast<T>();
        return qt - T(radius_m);
      }
    }
    return T(0.0);
  }
};

// Where the indenter is: its centre, and how far it has turned about that
// centre since s = 0 (radians, counter-clockwise). The shape is taken in its
// own fixed orientation (a circle, the one that turns: the hanger head on the
// grip rotated about A, IndenterLoading::rotation_rad); the turn moves the
// indenter's surface under the rubber, which the friction sees
// (frictional_contact.h).
struct IndenterPose {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double angle_rad = 0.0;
};

}  // namespace simchair
