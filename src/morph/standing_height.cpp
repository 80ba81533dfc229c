#include "morph/standing_height.h"

#include <algorithm>

#include "core/det_math.h"

namespace erl2d::morph {
namespace {

// The lowest z of geom g of a body whose origin is at height oz above the root's origin, m.
double geom_lowest(const Geom& g, double oz, bool degrees) {
  switch (g.type) {
    case GeomType::kCapsule:
      return std::min(oz + g.from.z, oz + g.to.z) - g.radius;
    case GeomType::kSphere:
      return oz + g.pos.z - g.radius;
    case GeomType::kBox: {
      // A rotation by theta about +y maps the box's local x to (cos, -sin), its z to (sin, cos).
      double s = 0, c = 1;
      if (g.angle != 0) det::sincos(degrees ? g.angle * (det::kPi / 180.0) : g.angle, &s, &c);
      const double cz = oz + g.pos.z;
      double low = cz;
      bool first = true;
      for (double sx : {-1.0, 1.0})
        for (double sz : {-1.0, 1.0}) {
          const double z = cz + sx * g.half_x * -s + sz * g.half_z * c;
          low = first ? z : std::min(low, z);
          first = false;
        }
      return low;
    }
  }
  return oz;
}

// The lowest z of b's subtree relative to the root's origin; b's origin at height oz, m.
void lowest(const Body& b, double oz, bool degrees, double& low, bool& first) {
  for (const Geom& g : b.geoms) {
    const double z = geom_lowest(g, oz, degrees);
    low = first ? z : std::min(low, z);
    first = false;
  }
  for (const Body& c : b.children) lowest(c, oz + c.pos.z, degrees, low, first);
}

}  // namespace

double standing_height(const Morphology& m) {
  double low = 0;
  bool first = true;
  lowest(m.root, 0.0, m.degrees, low, first);
  return -low;
}

}  // namespace erl2d::morph
