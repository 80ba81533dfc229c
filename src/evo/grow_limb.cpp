#include "evo/grow_limb.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/det_math.h"
#include "evo/add_segment.h"
#include "evo/body_names.h"
#include "evo/body_sites.h"
#include "evo/finish_mutant.h"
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

constexpr int kSiteSteps = 4;          // t is drawn from {0, 1/4, 1/2, 3/4, 1}
constexpr int kLowerAngle = -90;       // the second segment hangs straight down, as the baseline's shins

// The point of geom g's outline where the limb starts, in g's body frame: from the axis point at
// t (a capsule's or box's; a sphere's centre) along u to the surface.
Vec2 surface_site(const Geom& g, double t, Vec2 u, bool degrees) {
  switch (g.type) {
    case GeomType::kSphere:
      return add(g.pos, scale(u, g.radius));
    case GeomType::kCapsule:
      return add(add(g.from, scale(sub(g.to, g.from), t)), scale(u, g.radius));
    case GeomType::kBox: {
      Vec2 ux, uz;
      box_axes(g, degrees, ux, uz);
      const double x0 = (2 * t - 1) * g.half_x;  // along the box's own x, from -half_x to half_x
      const double ax = dot(u, ux), az = dot(u, uz);
      double s = std::numeric_limits<double>::infinity();  // distance to the box's outline along u
      if (ax > 0) s = std::min(s, (g.half_x - x0) / ax);
      if (ax < 0) s = std::min(s, (-g.half_x - x0) / ax);
      if (az != 0) s = std::min(s, g.half_z / (az > 0 ? az : -az));
      return add(add(g.pos, scale(ux, x0)), scale(u, s));
    }
  }
  return g.pos;
}

// Whether g (in a body whose origin is `origin`, root-relative) overlaps a geom of any body of
// `sites` but the one at index `except`.
bool overlaps_any(const Morphology& m, const std::vector<BodySite>& sites, std::size_t except, const Geom& g,
                  Vec2 origin) {
  const Capsule c = geom_capsule(g, origin, m.degrees);
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (i == except) continue;
    for (const Geom& other : sites[i].body->geoms)
      if (capsules_overlap(c, geom_capsule(other, sites[i].origin, m.degrees))) return true;
  }
  return false;
}

// A new segment body: hinged at its origin (axis 0 -1 0, +-35 degrees, as add-remove-segment's
// default), its one geom given.
Body segment_body(const Morphology& m, const std::string& name, Vec2 pos, Geom g) {
  Body b;
  b.name = name;
  b.pos = pos;
  morph::Joint j;
  j.name = name + "_joint";
  j.axis_sign = kDefaultAxisSign;
  j.limited = true;
  const double range = m.degrees ? kDefaultRangeDegrees : kDefaultRangeDegrees * (det::kPi / 180.0);
  j.range_lo = -range;
  j.range_hi = range;
  b.joint = j;
  g.name = name + "_geom";
  b.geoms.push_back(std::move(g));
  return b;
}

morph::Motor segment_motor(const std::string& name) {
  morph::Motor mo;
  mo.name = name;
  mo.joint = name + "_joint";
  mo.gear = kDefaultGear;
  mo.ctrl_max = 1;
  return mo;
}

// In the file's angle unit.
double file_angle(const Morphology& m, int degrees) {
  return m.degrees ? static_cast<double>(degrees) : degrees * (det::kPi / 180.0);
}

Vec2 direction(int degrees) {
  if (degrees == -90) return {0, -1};  // straight down, exactly (the second segment's direction)
  double s = 0, c = 1;
  if (degrees != 0) det::sincos(degrees * (det::kPi / 180.0), &s, &c);
  return {c, s};
}

class GrowLimb final : public Mutation {
 public:
  explicit GrowLimb(const MutationParams& p) : p_(p) {}
  std::string_view name() const override { return "grow-limb"; }
  MutationResult mutate(const Morphology& parent, Stream& rng, const morph::MorphLimits& limits) const override {
    return finish_mutant(grow_limb(parent, rng, limits, p_), parent, limits, name());
  }

 private:
  MutationParams p_;
};

}  // namespace

std::optional<MutationResult> grow_limb_at(const Morphology& parent, const LimbSite& s, const morph::MorphLimits& limits,
                                           const MutationParams& p) {
  const std::vector<BodySite> sites = body_sites(parent);
  if (s.host >= sites.size()) return std::nullopt;
  const int added = s.second ? 2 : 1;
  if (static_cast<int>(sites.size()) + added > limits.max_segments) return std::nullopt;
  const Body& host = *sites[s.host].body;
  const Geom& hg = host.geoms.front();
  const Vec2 u = direction(s.angle);
  const Vec2 site = surface_site(hg, s.t, u, parent.degrees);
  const double len = p.limb_length, radius = p.limb_radius;

  const Geom g1 = make_part(s.first, u, file_angle(parent, s.angle), len, radius, hg.density, hg.friction);
  const Vec2 origin1 = add(sites[s.host].origin, site);
  if (overlaps_any(parent, sites, s.host, g1, origin1)) return std::nullopt;
  const Vec2 end1 = scale(u, len);  // the first segment's distal end, in its frame
  std::optional<Geom> g2;
  if (s.second) {
    g2 = make_part(*s.second, direction(kLowerAngle), file_angle(parent, kLowerAngle), len, radius, hg.density,
                   hg.friction);
    // Against every body of the parent, the host included; the first segment is its own parent.
    if (overlaps_any(parent, sites, sites.size(), *g2, add(origin1, end1))) return std::nullopt;
  }

  const UsedNames used = used_names(parent);
  std::string name1, name2;
  for (int k = 1;; ++k) {
    name1 = fmt::format("{}_limb{}", host.name, k);
    name2 = name1 + "_lower";
    if (segment_name_free(name1, used) && (!s.second || segment_name_free(name2, used))) break;
  }
  Body b1 = segment_body(parent, name1, site, g1);
  std::string shapes = part_shape_name(s.first);
  if (s.second) {
    b1.children.push_back(segment_body(parent, name2, end1, *g2));
    shapes += fmt::format(", {}", part_shape_name(*s.second));
  }
  MutationResult r{parent, s.second ? fmt::format("grow {} and {} on {} at {} deg ({})", name1, name2, host.name,
                                                  s.angle, shapes)
                                    : fmt::format("grow {} on {} at {} deg ({})", name1, host.name, s.angle, shapes)};
  if (hg.type != GeomType::kSphere) r.description += fmt::format(", site {} along it", s.t);
  body_at(r.child, sites[s.host].path).children.push_back(std::move(b1));
  // Appended: the existing action order is unchanged.
  r.child.motors.push_back(segment_motor(name1));
  if (s.second) r.child.motors.push_back(segment_motor(name2));
  return r;
}

std::optional<MutationResult> grow_limb(const Morphology& parent, Stream& rng, const morph::MorphLimits& limits,
                                        const MutationParams& p) {
  const auto bodies = static_cast<std::uint64_t>(morph::count_segments(parent.root));
  // At the cap nothing fits: give up before drawing, so the stream says so too.
  if (static_cast<int>(bodies) + 1 > limits.max_segments) return std::nullopt;
  const std::array<double, 3> shape_weights{p.part_capsule_weight, p.part_box_weight, p.part_sphere_weight};
  for (int draw = 0; draw < p.draws; ++draw) {
    LimbSite s;
    const bool torso = rng.uniform_double() < p.limb_torso_probability;
    s.host = torso || bodies == 1 ? 0 : 1 + static_cast<std::size_t>(rng.below(bodies - 1));
    s.t = static_cast<double>(rng.below(kSiteSteps + 1)) / kSiteSteps;
    s.angle = static_cast<int>(rng.below(360)) - 180;
    s.first = kPartShapes[pick_weighted(rng, shape_weights)];
    if (rng.uniform_double() < p.limb_two_segment_probability) s.second = kPartShapes[pick_weighted(rng, shape_weights)];
    if (auto r = grow_limb_at(parent, s, limits, p)) return r;
  }
  return std::nullopt;
}

std::unique_ptr<Mutation> make_grow_limb(const MutationParams& p) { return std::make_unique<GrowLimb>(p); }

}  // namespace erl2d::evo
