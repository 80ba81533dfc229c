#include "evo/segment_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/det_math.h"
#include "evo/body_sites.h"
#include "evo/plane_vector.h"

namespace erl2d::evo {

namespace {

using morph::Vec2;

using plane::add;
using plane::dot;
using plane::scale;
using plane::sub;
// z component of (a - o) x (b - o): which side of line o-a the point b lies on.
double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.z - o.z) - (a.z - o.z) * (b.x - o.x); }

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = sub(b, a);
  const double len2 = dot(d, d);
  double t = 0;
  if (len2 > 0) t = std::clamp(dot(sub(p, a), d) / len2, 0.0, 1.0);
  const Vec2 e = sub(p, add(a, scale(d, t)));
  return std::sqrt(dot(e, e));
}

bool opposite(double u, double v) { return (u > 0 && v < 0) || (u < 0 && v > 0); }

double geom_lowest(const morph::Geom& g, Vec2 origin, bool degrees) {
  switch (g.type) {
    case morph::GeomType::kCapsule:
      return std::min(origin.z + g.from.z, origin.z + g.to.z) - g.radius;
    case morph::GeomType::kSphere:
      return origin.z + g.pos.z - g.radius;
    case morph::GeomType::kBox: {
      Vec2 ux, uz;
      box_axes(g, degrees, ux, uz);
      const Vec2 c = add(origin, g.pos);
      double low = c.z;
      bool first = true;
      for (double sx : {-1.0, 1.0})
        for (double sz : {-1.0, 1.0}) {
          const double z = c.z + sx * g.half_x * ux.z + sz * g.half_z * uz.z;
          low = first ? z : std::min(low, z);
          first = false;
        }
      return low;
    }
  }
  return origin.z;
}

// The lowest point relative to the root body's origin, m.
double lowest_relative(const morph::Morphology& m) {
  double low = 0;
  bool first = true;
  for (const BodySite& s : body_sites(m))
    for (const morph::Geom& g : s.body->geoms) {
      const double z = geom_lowest(g, s.origin, m.degrees);
      low = first ? z : std::min(low, z);
      first = false;
    }
  return low;
}

}  // namespace

void box_axes(const morph::Geom& g, bool degrees, Vec2& ux, Vec2& uz) {
  double s = 0, c = 1;
  // An unrotated box (the common case) needs no trigonometry at all.
  if (g.angle != 0) det::sincos(degrees ? g.angle * (det::kPi / 180.0) : g.angle, &s, &c);
  ux = {c, -s};
  uz = {s, c};
}

double segment_distance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  // Crossing segments touch; otherwise the closest pair includes an end point (planar case).
  if (opposite(cross(b0, b1, a0), cross(b0, b1, a1)) && opposite(cross(a0, a1, b0), cross(a0, a1, b1)))
    return 0;
  return std::min({point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1),
                   point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)});
}

bool capsules_overlap(const Capsule& p, const Capsule& q) {
  // The margin keeps exactly touching shapes (e.g. built end to end) from counting as overlap.
  return segment_distance(p.a, p.b, q.a, q.b) < p.radius + q.radius - 1e-9;
}

Capsule geom_capsule(const morph::Geom& g, Vec2 origin, bool degrees) {
  switch (g.type) {
    case morph::GeomType::kCapsule:
      return {add(origin, g.from), add(origin, g.to), g.radius};
    case morph::GeomType::kSphere: {
      const Vec2 c = add(origin, g.pos);
      return {c, c, g.radius};
    }
    case morph::GeomType::kBox: {
      Vec2 ux, uz;
      box_axes(g, degrees, ux, uz);
      const Vec2 c = add(origin, g.pos);
      const bool along_x = g.half_x >= g.half_z;
      const Vec2 half = along_x ? scale(ux, g.half_x) : scale(uz, g.half_z);
      return {sub(c, half), add(c, half), along_x ? g.half_z : g.half_x};
    }
  }
  return {origin, origin, 0};
}

double lowest_point(const morph::Morphology& m) { return m.root.pos.z + lowest_relative(m); }

void rest_on_ground(morph::Morphology& m, double clearance) {
  // Set from the root-relative value, not shifted by a difference: one rounding, no drift.
  m.root.pos.z = clearance - lowest_relative(m);
}

}  // namespace erl2d::evo
