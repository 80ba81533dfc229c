#include "evo/part_shapes.h"

namespace erl2d::evo {

const char* part_shape_name(PartShape s) {
  switch (s) {
    case PartShape::kCapsule: return "capsule";
    case PartShape::kBox: return "box";
    case PartShape::kSphere: return "sphere";
  }
  return "?";
}

morph::Geom make_part(PartShape shape, morph::Vec2 u, double angle, double length, double radius, double density,
                      double friction) {
  morph::Geom g;
  g.density = density;
  g.friction = friction;
  const double half = 0.5 * length;
  switch (shape) {
    case PartShape::kCapsule:
      g.type = morph::GeomType::kCapsule;
      g.from = {0, 0};
      g.to = {length * u.x, length * u.z};
      g.radius = radius;
      break;
    case PartShape::kBox:
      g.type = morph::GeomType::kBox;
      g.pos = {half * u.x, half * u.z};
      g.half_x = half + radius;
      g.half_z = radius;
      g.half_y = radius;
      g.angle = angle == 0 ? 0.0 : -angle;  // MJCF's rotation about +y turns +x towards -z
      break;
    case PartShape::kSphere:
      g.type = morph::GeomType::kSphere;
      g.pos = {half * u.x, half * u.z};
      g.radius = half;
      break;
  }
  return g;
}

}  // namespace erl2d::evo
