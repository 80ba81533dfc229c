#pragma once
// The part shapes a new segment can have (mutation.part_*_weight, docs/evolution.md): each laid
// along a direction from its body's origin, where its hinge is.
#include <array>

#include "morph/morphology.h"

namespace erl2d::evo {

enum class PartShape { kCapsule, kBox, kSphere };

// In the order of the part_*_weight keys: capsule, box, sphere.
inline constexpr std::array<PartShape, 3> kPartShapes{PartShape::kCapsule, PartShape::kBox, PartShape::kSphere};

const char* part_shape_name(PartShape s);  // "capsule", "box", "sphere"

// A new part of `length` along the unit direction u (x-z plane), from the body origin:
//   capsule: from (0, 0) to length * u, radius `radius`;
//   box:     the capsule's extent: centre length/2 * u, half_x length/2 + radius along u,
//            half_z = half_y = radius, rotated by -angle about +y (angle: u's angle from +x
//            towards +z, in the file's unit);
//   sphere:  centre length/2 * u, radius length/2.
// Its distal end, where a further segment attaches, is length * u in every case. Density and
// friction are the morphology's usual 1000 kg/m^3 and 1 unless given.
morph::Geom make_part(PartShape shape, morph::Vec2 u, double angle, double length, double radius,
                      double density = 1000, double friction = 1);

}  // namespace erl2d::evo
