#include "evo/reshape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/det_math.h"
#include "evo/body_sites.h"
#include "evo/finish_mutant.h"
#include "evo/geom_overlaps.h"
#include "evo/plane_vector.h"
#include "evo/segment_geometry.h"
#include "evo/weighted_pick.h"

namespace erl2d::evo {
namespace {

using morph::Body;
using morph::Geom;
using morph::GeomType;
using morph::Morphology;
using morph::Vec2;

using plane::add;
using plane::dot;
using plane::scale;
using plane::sub;

// A shape's axis in its body's frame: its proximal end p stays where it is when the shape is
// stretched, its distal end d moves, and children move with it.
struct Axis {
  Vec2 p, d;           // m
  bool valid = false;  // a sphere centred on its body's origin has none
};

Axis shape_axis(const Geom& g, bool degrees) {
  switch (g.type) {
    case GeomType::kCapsule:
      return {g.from, g.to, true};
    case GeomType::kBox: {
      Vec2 ux, uz;
      box_axes(g, degrees, ux, uz);
      const Vec2 e1 = sub(g.pos, scale(ux, g.half_x)), e2 = add(g.pos, scale(ux, g.half_x));
      // The end nearer the body's origin (its hinge) is proximal.
      return dot(e1, e1) <= dot(e2, e2) ? Axis{e1, e2, true} : Axis{e2, e1, true};
    }
    case GeomType::kSphere: {
      const double len = std::sqrt(dot(g.pos, g.pos));
      if (!(len > 0)) return {};
      const Vec2 w = scale(g.pos, 1.0 / len);  // from the body's origin through the centre
      return {sub(g.pos, scale(w, g.radius)), add(g.pos, scale(w, g.radius)), true};
    }
  }
  return {};
}

// Children of b move with the axis' distal end from a.d to d2: one attached exactly at the old
// end goes exactly to the new one; any other moves by t (d2 - a.d), t its position's projection
// on the axis in [0, 1] (behind the proximal end: not at all).
void move_children(Body& b, const Axis& a, Vec2 d2) {
  const Vec2 e = sub(a.d, a.p), delta = sub(d2, a.d);
  const double len2 = dot(e, e);
  for (Body& c : b.children) {
    if (c.pos == a.d) {
      c.pos = d2;
    } else if (len2 > 0) {
      const double t = std::clamp(dot(sub(c.pos, a.p), e) / len2, 0.0, 1.0);
      c.pos = add(c.pos, scale(delta, t));
    }
  }
}

double length_of(Vec2 a, Vec2 b) {
  const Vec2 e = sub(b, a);
  return std::sqrt(dot(e, e));
}

// A length or thickness for descriptions (4 significant digits; the file keeps every bit).
std::string short_number(double v) { return fmt::format("{:.4g}", v); }

const char* unit_name(const Morphology& m) { return m.degrees ? "deg" : "rad"; }

std::optional<std::string> stretch(Morphology& m, Body& b, double f, const MutationParams& p) {
  Geom& g = b.geoms.front();
  const Axis a = shape_axis(g, m.degrees);
  if (g.type == GeomType::kSphere || !a.valid) return std::nullopt;  // a sphere has no length
  const double old = g.type == GeomType::kCapsule ? length_of(g.from, g.to) : 2 * g.half_x;
  const double len = std::clamp(old * f, p.length_min, p.length_max);
  if (len == old) return std::nullopt;
  const Vec2 d2 = add(a.p, scale(sub(a.d, a.p), len / old));
  if (g.type == GeomType::kCapsule) {
    g.to = d2;
  } else {
    g.pos = add(a.p, scale(sub(d2, a.p), 0.5));
    g.half_x = 0.5 * len;
  }
  move_children(b, a, d2);
  return fmt::format("reshape {} length {} -> {} m", b.name, short_number(old), short_number(len));
}

std::optional<std::string> thicken(Morphology& m, Body& b, double f, const MutationParams& p) {
  Geom& g = b.geoms.front();
  double& value = g.type == GeomType::kBox ? g.half_z : g.radius;
  const double old = value;
  const double next = std::clamp(old * f, p.radius_min, p.radius_max);
  if (next == old) return std::nullopt;
  if (g.type == GeomType::kSphere) {
    // The sphere grows from its proximal point; a sphere centred on the origin from its centre.
    const Axis a = shape_axis(g, m.degrees);
    if (a.valid) {
      const Vec2 w = scale(sub(a.d, a.p), 0.5 / old);
      g.pos = add(a.p, scale(w, next));
      move_children(b, a, add(a.p, scale(w, 2 * next)));
    }
  }
  value = next;  // a capsule's axis and a box's length stay: so do the children
  return fmt::format("reshape {} {} {} -> {} m", b.name, g.type == GeomType::kBox ? "half thickness" : "radius",
                     short_number(old), short_number(next));
}

std::optional<std::string> widen(Morphology& m, Body& b, double f, const MutationParams& p) {
  if (!b.joint || !b.joint->limited) return std::nullopt;
  morph::Joint& j = *b.joint;
  const double unit = m.degrees ? 1.0 : det::kPi / 180.0;  // the bounds are in degrees
  const double centre = 0.5 * (j.range_lo + j.range_hi), half = 0.5 * (j.range_hi - j.range_lo);
  const double next = std::clamp(half * f, p.range_min * unit, p.range_max * unit);
  if (next == half) return std::nullopt;
  const std::string before = fmt::format("{}..{}", short_number(j.range_lo), short_number(j.range_hi));
  j.range_lo = centre - next;
  j.range_hi = centre + next;
  return fmt::format("reshape {} hinge range {} -> {}..{} {}", b.name, before, short_number(j.range_lo),
                     short_number(j.range_hi), unit_name(m));
}

std::optional<std::string> regear(Morphology& m, const Body& b, double f, const MutationParams& p) {
  if (!b.joint) return std::nullopt;
  for (morph::Motor& mo : m.motors) {
    if (mo.joint != b.joint->name) continue;
    const double old = mo.gear;
    const double next = std::clamp(old * f, p.gear_min, p.gear_max);
    if (next == old) return std::nullopt;
    mo.gear = next;
    return fmt::format("reshape {} motor gear {} -> {} N m", b.name, short_number(old), short_number(next));
  }
  return std::nullopt;  // a hinge without a motor
}

// The capsule becomes the box around it: the same centre, axis direction, length and thickness.
std::optional<std::string> to_box(Morphology& m, Body& b) {
  Geom& g = b.geoms.front();
  if (g.type != GeomType::kCapsule) return std::nullopt;
  const Vec2 e = sub(g.to, g.from);
  const double len = std::sqrt(dot(e, e));
  const double theta = det::atan2(e.z, e.x);  // the axis' angle from +x towards +z, rad
  const double angle = m.degrees ? theta * (180.0 / det::kPi) : theta;
  Geom box = g;  // name, density and friction stay
  box.type = GeomType::kBox;
  box.pos = add(g.from, scale(e, 0.5));
  box.half_x = 0.5 * len + g.radius;
  box.half_z = g.radius;
  box.half_y = g.radius;
  box.angle = angle == 0 ? 0.0 : -angle;  // MJCF's rotation about +y turns +x towards -z
  box.from = box.to = {};
  box.radius = morph::Geom{}.radius;  // unused by a box: the default, as a box read from a file has
  g = box;
  return fmt::format("reshape {} capsule -> box", b.name);
}

double factor(double u, const MutationParams& p) {
  return p.scale_min * det::exp(u * det::log(p.scale_max / p.scale_min));
}

class Reshape final : public Mutation {
 public:
  explicit Reshape(const MutationParams& p) : p_(p) {}
  std::string_view name() const override { return "reshape"; }
  MutationResult mutate(const Morphology& parent, Stream& rng, const morph::MorphLimits& limits) const override {
    return finish_mutant(reshape_segment(parent, rng, p_), parent, limits, name());
  }

 private:
  MutationParams p_;
};

}  // namespace

std::optional<MutationResult> reshape_body(const Morphology& parent, std::size_t body_index, ReshapeKind kind, double f,
                                           const MutationParams& p) {
  const std::vector<BodySite> sites = body_sites(parent);
  if (body_index >= sites.size()) return std::nullopt;
  MutationResult r{parent, {}};
  Body& b = body_at(r.child, sites[body_index].path);
  std::optional<std::string> what;
  switch (kind) {
    case ReshapeKind::kLength: what = stretch(r.child, b, f, p); break;
    case ReshapeKind::kThickness: what = thicken(r.child, b, f, p); break;
    case ReshapeKind::kRange: what = widen(r.child, b, f, p); break;
    case ReshapeKind::kGear: what = regear(r.child, b, f, p); break;
    case ReshapeKind::kBox: what = to_box(r.child, b); break;
  }
  if (!what) return std::nullopt;
  // Valid by construction: a shape may touch what it touched before, nothing new.
  if ((kind == ReshapeKind::kLength || kind == ReshapeKind::kThickness || kind == ReshapeKind::kBox) &&
      overlaps_anew(overlapping_pairs(parent), r.child))
    return std::nullopt;
  r.description = std::move(*what);
  return r;
}

std::optional<MutationResult> reshape_segment(const Morphology& parent, Stream& rng, const MutationParams& p) {
  const std::array<double, 5> weights{p.reshape_length_weight, p.reshape_thickness_weight, p.reshape_range_weight,
                                      p.reshape_gear_weight, p.reshape_box_weight};
  const auto bodies = static_cast<std::uint64_t>(morph::count_segments(parent.root));
  for (int draw = 0; draw < p.draws; ++draw) {
    const auto kind = static_cast<ReshapeKind>(pick_weighted(rng, weights));
    const auto body = static_cast<std::size_t>(rng.below(bodies));
    const double f = factor(rng.uniform_double(), p);
    if (auto r = reshape_body(parent, body, kind, f, p)) return r;
  }
  return std::nullopt;
}

std::unique_ptr<Mutation> make_reshape(const MutationParams& p) { return std::make_unique<Reshape>(p); }

}  // namespace erl2d::evo
