#include "morph/solid_mass.h"

#include <cmath>

namespace erl2d::morph {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

double geom_volume(const Geom& g) {
  const double r = g.radius;
  switch (g.type) {
    case GeomType::kCapsule: {
      const double dx = g.to.x - g.from.x, dz = g.to.z - g.from.z;
      const double length = std::sqrt(dx * dx + dz * dz);  // correctly rounded: the same on every machine
      return kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r;
    }
    case GeomType::kSphere: return 4.0 / 3.0 * kPi * r * r * r;
    case GeomType::kBox: return 8.0 * g.half_x * g.half_y * g.half_z;
  }
  return 0;
}

void collect(const Body& b, std::vector<SolidBodyMass>& out) {
  double mass = 0;
  for (const Geom& g : b.geoms) mass += g.density * geom_volume(g);
  out.push_back({b.name, mass});
  for (const Body& c : b.children) collect(c, out);
}

}  // namespace

std::vector<SolidBodyMass> solid_body_masses(const Morphology& m) {
  std::vector<SolidBodyMass> out;
  collect(m.root, out);
  if (m.total_mass > 0) {
    double total = 0;
    for (const SolidBodyMass& b : out) total += b.mass;
    if (total > 0)
      for (SolidBodyMass& b : out) b.mass *= m.total_mass / total;
  }
  return out;
}

double solid_mass(const Morphology& m) {
  double total = 0;
  for (const SolidBodyMass& b : solid_body_masses(m)) total += b.mass;
  return total;
}

}  // namespace erl2d::morph
