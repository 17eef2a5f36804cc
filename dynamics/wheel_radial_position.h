// Where a carrier point is relative to the bull-wheel axis, seen from the
// accompanying frame K0 (docs/conventions.md; bull_wheel_path.h): the rings
// are fixed to the wheel (core/ring_placement.h), the carrier's points are
// known from A in K0 axes. The wheel axis is the vertical through W's origin;
// from A, in K0 axes (x0 at heading theta from W's X):
//   p_AO_0 = (-p_WA . x0, -p_WA . y0, 0).
// A point X at p_AX_0 is at radius r = |(p_AX_0 - p_AO_0)_xy| from the axis,
// at height z = p_AX_0.z (A is in the rope's plane), and e_r_0 is the
// horizontal unit vector from the axis through it.
//
// Internal to dynamics: the path and the ring contacts use it.
#pragma once

#include <Eigen/Core>

#include "dynamics/bull_wheel_path.h"

namespace simchair {

Eigen::Vector3d WheelAxisFromA_0(const AccompanyingFrameState& frame);

struct WheelRadialPosition {
  Eigen::Vector2d rz = Eigen::Vector2d::Zero();      // (r, z)
  Eigen::Vector3d e_r_0 = Eigen::Vector3d::UnitX();  // outward, horizontal, K0 axes
};

WheelRadialPosition RadialPositionOf(const Eigen::Vector3d& p_AX_0, const Eigen::Vector3d& p_AO_0);

}  // namespace simchair
