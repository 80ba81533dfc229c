#include "evo/add_segment.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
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

// The new segment: B's capsule (oriented by outward()) repeated beyond B's distal end, with B's
// hinge and motor settings.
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

// B's capsule with `to` at its distal end: the end farther from B's hinge (from B's origin when B
// has none). The AntWalker's capsules, and every segment this edit adds, start at the hinge
// (from = (0, 0)) and stay as they are; Gymnasium's are given by centre and half-length, which
// the reader turns into end points along the capsule's local +z, so a hanging thigh's `to` is its
// hip end and the HalfCheetah's feet point back up their legs.
Geom outward(const Geom& cap, const Body& b) {
  const Vec2 anchor = b.joint ? b.joint->pos : Vec2{0, 0};
  const auto d2 = [&](Vec2 p) {
    const double x = p.x - anchor.x, z = p.z - anchor.z;
    return x * x + z * z;
  };
  Geom g = cap;
  if (d2(cap.from) > d2(cap.to)) std::swap(g.from, g.to);
  return g;
}

bool same_shape(const Geom& a, const Geom& b) {
  return a.type == b.type && a.from == b.from && a.to == b.to && a.pos == b.pos && a.angle == b.angle &&
         a.radius == b.radius && a.half_x == b.half_x && a.half_z == b.half_z;
}

// Whether two bodies coincide at rest: the same origin and the same geoms, names aside. The
// Walker2d's two legs do: the 3D robot's legs stand side by side, and the plane holds both.
bool coincide(const BodySite& p, const BodySite& q) {
  if (!(p.origin == q.origin) || p.body->geoms.size() != q.body->geoms.size()) return false;
  for (std::size_t g = 0; g < p.body->geoms.size(); ++g)
    if (!same_shape(p.body->geoms[g], q.body->geoms[g])) return false;
  return true;
}

bool in_subtree(const BodySite& s, const BodySite& top) {
  return s.path.size() >= top.path.size() && std::equal(top.path.begin(), top.path.end(), s.path.begin());
}

// Whether the new capsule (attached at site) overlaps any geom of a body other than B, at rest.
// A body coinciding with B (its twin) and the twin's subtree do not count: the new segment may
// lie where the twin's copy of it would (bodies of one robot never collide with each other).
bool overlaps_others(const Morphology& m, const std::vector<BodySite>& sites, std::size_t at, const Geom& cap) {
  const Vec2 a{sites[at].origin.x + cap.to.x, sites[at].origin.z + cap.to.z};
  const Capsule fresh{a, {a.x + (cap.to.x - cap.from.x), a.z + (cap.to.z - cap.from.z)}, cap.radius};
  std::vector<std::size_t> twins;
  for (std::size_t i = 1; i < sites.size(); ++i)
    if (i != at && coincide(sites[i], sites[at])) twins.push_back(i);
  for (std::size_t i = 0; i < sites.size(); ++i) {
    if (i == at) continue;
    if (std::any_of(twins.begin(), twins.end(), [&](std::size_t t) { return in_subtree(sites[i], sites[t]); }))
      continue;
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
  const Geom oriented = outward(*cap, *sites[at].body);
  if (overlaps_others(parent, sites, at, oriented)) return std::nullopt;
  return attach(parent, sites[at], oriented, extension_name(sites[at].body->name, used_names(parent)));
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
