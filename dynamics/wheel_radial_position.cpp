#include "dynamics/wheel_radial_position.h"

#include <cmath>

namespace simchair {

Eigen::Vector3d WheelAxisFromA_0(const AccompanyingFrameState& frame) {
  const double c = std::cos(frame.theta_rad), s = std::sin(frame.theta_rad);
  const Eigen::Vector3d& p = frame.p_WA_W;
  return {-(c * p.x() + s * p.y()), -(-s * p.x() + c * p.y()), 0.0};
}

WheelRadialPosition RadialPositionOf(const Eigen::Vector3d& p_AX_0, const Eigen::Vector3d& p_AO_0) {
  const Eigen::Vector3d d(p_AX_0.x() - p_AO_0.x(), p_AX_0.y() - p_AO_0.y(), 0.0);
  WheelRadialPosition w;
  const double r = d.norm();
  w.rz = Eigen::Vector2d(r, p_AX_0.z());
  if (r > 0.0) w.e_r_0 = d / r;
  return w;
}

}  // namespace simchair
