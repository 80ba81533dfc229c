#pragma once
// An MJCF orientation (quat, axisangle, euler, xyaxes, zaxis) reduced to a rotation about +y.
//
// MuJoCo's rotations are right-handed: a rotation by theta about +y maps local +z to
// (sin theta, 0, cos theta), i.e. toward +x. Capsules lie along their local z, so their
// direction in the x-z plane is (sin theta, cos theta).
#include <string>
#include <string_view>
#include <vector>

#include "morph/morphology.h"

namespace erl2d::morph {

struct PlanarRotation {
  bool identity = true;  // the attribute states no rotation at all
  Vec2 z_axis{0, 1};     // image of local +z (unit length): a capsule's direction
  double angle = 0;      // rotation about +y, file's angle unit (axisangle: as written; else in (-pi, pi])
  std::string error;     // non-empty when the rotation is not about y (or degenerate)
};

// values must already hold the attribute's number count (4, 4, 3, 6, 3 respectively).
PlanarRotation planar_rotation(std::string_view attribute, const std::vector<double>& values,
                               bool degrees);

}  // namespace erl2d::morph
