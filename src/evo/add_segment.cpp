#include "evo/add_segment.h"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/det_math.h"
#include "evo/body_names.h"
#include "evo/body_sites.h"
#include "evo/segment_geometry.h"

namespace erl2d::evo {

namespace {

using morph::Body;
using morph::Geom;
using morph::GeomType;
using morph::Morphology;
using morph::Vec2;

// "<B>_ext<k>" with the smallest k >= 1 whose body, "<body>_joint", "<body>_geom" and motor
// "<body>" names are all free.
std::string extension_name(const std::string& base, const UsedNames& used) {
  for (int k = 1;; ++k) {
    const std::string name = fmt::format("{}_ext{}", base, k);
    if (segment_name_free(name, used)) return name;
  }
}

const Geom* first_capsule(const Body& b) {
  for (const Geom& g : b.geoms)
    if (g.type == GeomType::kCapsule) return &g;
  return nullptr;
}

const morph::Motor* motor_of(const Morphology& m, const std::string& joint) {
  for (const morph::Motor& mo : m.motors)
    if (mo.joint == joint) return &mo;
  return nullptr;
}

// The new segment: B's capsule repeated beyond B's distal end, with B's hinge and motor settings.
MutationResult attach(const Morphology& parent, const BodySite& site, const Geom& cap, const std::string& name) {
  const Body& b = *site.body;
  Body c;
  c.name = name;
  c.pos = cap.to;  // B's distal end, in B's frame
  morph::Joint j;
  j.name = name + "_joint";
  j.pos = {0, 0};
  if (b.joint) {
    j.axis_sign = b.joint->axis_sign;
    j.limited = b.joint->limited;
    j.range_lo = b.joint->range_lo;
    j.range_hi = b.joint->range_hi;
  } else {
    const double range = parent.degrees ? kDefaultRangeDegrees : kDefaultRangeDegrees * (det::kPi / 180.0);
    j.axis_sign = kDefaultAxisSign;
    j.limited = true;
    j.range_lo = -range;
    j.range_hi = range;
  }
  c.joint = j;
  Geom g;
  g.name = name + "_geom";
  g.type = GeomType::kCapsule;
  g.from = {0, 0};
  g.to = {cap.to.x - cap.from.x, cap.to.z - cap.from.z};
  g.radius = cap.radius;
  g.density = cap.density;
  g.friction = cap.friction;
  c.geoms.push_back(g);
  morph::Motor mo;
  mo.name = name;
  mo.joint = j.name;
  const morph::Motor* copied = b.joint ? motor_of(parent, b.joint->name) : nullptr;
  mo.gear = copied ? copied->gear : kDefaultGear;
  mo.ctrl_max = copied ? copied->ctrl_max : 1.0;

  MutationResult r{parent, fmt::format("add {} to {}", name, b.name)};
  body_at(r.child, site.path).children.push_back(std::move(c));
  r.child.motors.push_back(std::move(mo));  // appended: the existing action order is unchanged
  return r;
}

// Whether the new capsule (attached at site) overlaps any geom of a body other than B, at rest.
bool overlaps_others(const Morphology& m, const std::vector<BodySite>& sites, std::size_t at, const Geom& cap) {
  const Vec2 a{sites[at].origin.x + cap.to.x, sites[at].origin.z + cap.to.z};
  const Capsule fresh{a, {a.x + (cap.to.x - cap.from.x), a.z + (cap.to.z - cap.from.z)}, cap.radius};
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (i == at) continue;
    for (const Geom& g : sites[i].body->geoms)
      if (capsules_overlap(fresh, geom_capsule(g, sites[i].origin, m.degrees))) return true;
  }
  return false;
}

std::optional<MutationResult> try_add(const Morphology& parent, const std::vector<BodySite>& sites, std::size_t at,
                                      const morph::MorphLimits& limits) {
  if (at == 0) return std::nullopt;  // the root: it has no distal end, and a mutation keeps the torso
  const Geom* cap = first_capsule(*sites[at].body);
  if (cap == nullptr) return std::nullopt;
  if (static_cast<int>(sites.size()) + 1 > limits.max_segments) return std::nullopt;
  if (overlaps_others(parent, sites, at, *cap)) return std::nullopt;
  return attach(parent, sites[at], *cap, extension_name(sites[at].body->name, used_names(parent)));
}

}  // namespace

std::optional<MutationResult> add_segment_to(const Morphology& parent, const std::string& body_name,
                                             const morph::MorphLimits& limits) {
  const std::vector<BodySite> sites = body_sites(parent);
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (sites[i].body->name == body_name) return try_add(parent, sites, i, limits);
  return std::nullopt;
}

std::optional<MutationResult> add_segment(const Morphology& parent, Stream& rng, const morph::MorphLimits& limits) {
  const std::vector<BodySite> sites = body_sites(parent);
  // At the cap no candidate can be valid: give up before drawing, so the stream says so too.
  if (static_cast<int>(sites.size()) + 1 > limits.max_segments) return std::nullopt;
  std::vector<std::size_t> pool;  // candidate sites not yet tried, in tree order
  for (std::size_t i = 1; i < sites.size(); ++i)
    if (first_capsule(*sites[i].body) != nullptr) pool.push_back(i);
  for (int draw = 0; draw < kMaxAddDraws && !pool.empty(); ++draw) {
    const std::size_t k = static_cast<std::size_t>(rng.below(pool.size()));
    if (auto r = try_add(parent, sites, pool[k], limits)) return r;
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));  // redraw among the others
  }
  return std::nullopt;
}

}  // namespace erl2d::evo
