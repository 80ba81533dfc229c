// The shape mutation "reshape" (src/evo/reshape.h): bounds, children following the distal end,
// hinge range and gear, the capsule-to-box swap, redraws, determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "core/rng.h"
#include "evo/body_sites.h"
#include "evo/add_remove_segment.h"
#include "evo/registry.h"
#include "evo/reshape.h"
#include "evo/segment_geometry.h"
#include "evo_test_support.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"
#include "support/bodies.h"

using namespace erl2d;
using evo::MutationParams;
using evo::ReshapeKind;
using evo::reshape_body;
using evo_test::antwalker;

namespace {

using erl2d::test::find_body;

std::size_t index_of(const morph::Morphology& m, const std::string& name) {
  const auto sites = evo::body_sites(m);
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (sites[i].body->name == name) return i;
  FAIL("no body " << name);
  return 0;
}

double capsule_length(const morph::Geom& g) {
  const double dx = g.to.x - g.from.x, dz = g.to.z - g.from.z;
  return std::sqrt(dx * dx + dz * dz);
}

// Every part's size within the bounds (or as the parent had it, for parts never reshaped).
void check_bounds(const morph::Body& b, const MutationParams& p) {
  for (const morph::Geom& g : b.geoms) {
    if (g.type == morph::GeomType::kCapsule) {
      const double len = capsule_length(g);
      CHECK((len >= p.length_min - 1e-12 && len <= p.length_max + 1e-12));
      CHECK((g.radius >= p.radius_min && g.radius <= p.radius_max));
    } else if (g.type == morph::GeomType::kSphere) {
      CHECK((g.radius >= p.radius_min && g.radius <= p.radius_max));
    } else {
      CHECK((2 * g.half_x >= p.length_min - 1e-12 && 2 * g.half_x <= p.length_max + 1e-12));
      CHECK((g.half_z >= p.radius_min && g.half_z <= p.radius_max));
    }
  }
  if (b.joint) CHECK(0.5 * (b.joint->range_hi - b.joint->range_lo) <= p.range_max + 1e-9);
  for (const morph::Body& c : b.children) check_bounds(c, p);
}

}  // namespace

TEST_CASE("reshape length moves the children with the distal end", "[evo][mutation][reshape]") {
  const morph::Morphology& parent = antwalker();
  const auto r = reshape_body(parent, index_of(parent, "front_upper_thigh"), ReshapeKind::kLength, 1.2, {});
  REQUIRE(r);
  CHECK_NOTHROW(morph::validate(r->child, {}));
  const morph::Body* thigh = find_body(r->child.root, "front_upper_thigh");
  const morph::Body* shin = find_body(r->child.root, "front_upper_shin");
  REQUIRE(thigh);
  REQUIRE(shin);
  const morph::Geom& g = thigh->geoms.front();
  CHECK(g.from == morph::Vec2{0, 0});
  CHECK(capsule_length(g) == Approx(1.2 * std::sqrt(0.2758 * 0.2758 + 0.0486 * 0.0486)));
  CHECK(shin->pos == g.to);  // attached exactly at the new distal end
  CHECK(r->description == "reshape front_upper_thigh length 0.28 -> 0.3361 m");
  // A shorter shin (no children) keeps its start; shortening below the bound clamps.
  MutationParams p;
  p.length_min = 0.3;
  const auto s = reshape_body(parent, index_of(parent, "front_upper_shin"), ReshapeKind::kLength, 0.1, p);
  REQUIRE(s);
  CHECK(capsule_length(find_body(s->child.root, "front_upper_shin")->geoms.front()) == Approx(0.3));
}

TEST_CASE("reshape thickness, range and gear stay within their bounds", "[evo][mutation][reshape]") {
  const morph::Morphology& parent = antwalker();
  MutationParams p;
  p.radius_max = 0.1;
  const auto t = reshape_body(parent, index_of(parent, "back_lower_shin"), ReshapeKind::kThickness, 2.0, p);
  REQUIRE(t);
  CHECK(find_body(t->child.root, "back_lower_shin")->geoms.front().radius == 0.1);
  // At the bound already, the same direction cannot be made.
  CHECK_FALSE(reshape_body(t->child, index_of(parent, "back_lower_shin"), ReshapeKind::kThickness, 1.5, p));

  const auto w = reshape_body(parent, index_of(parent, "front_lower_shin"), ReshapeKind::kRange, 10.0, p);
  REQUIRE(w);
  const morph::Joint& j = *find_body(w->child.root, "front_lower_shin")->joint;
  CHECK(j.range_lo == -90);
  CHECK(j.range_hi == 90);
  CHECK(w->description == "reshape front_lower_shin hinge range -35..35 -> -90..90 deg");

  const auto g = reshape_body(parent, index_of(parent, "front_lower_shin"), ReshapeKind::kGear, 0.01, p);
  REQUIRE(g);
  CHECK(g->child.motors[3].gear == p.gear_min);
  CHECK(g->child.motors[3].joint == "front_lower_shin_joint");
  for (std::size_t i = 0; i < parent.motors.size(); ++i)
    if (i != 3) CHECK(g->child.motors[i] == parent.motors[i]);
  // A hip has no hinge: neither range nor gear can be reshaped on it; nor on the torso.
  CHECK_FALSE(reshape_body(parent, index_of(parent, "front_upper_hip"), ReshapeKind::kRange, 1.1, p));
  CHECK_FALSE(reshape_body(parent, index_of(parent, "front_upper_hip"), ReshapeKind::kGear, 1.1, p));
  CHECK_FALSE(reshape_body(parent, 0, ReshapeKind::kGear, 1.1, p));
  // A sphere has no length.
  CHECK_FALSE(reshape_body(parent, 0, ReshapeKind::kLength, 1.1, p));
}

TEST_CASE("reshape refuses an edit that makes a new overlap", "[evo][mutation][reshape]") {
  const morph::Morphology& parent = antwalker();
  // The torso sphere grown to 0.5 m would reach the shins.
  MutationParams p;
  p.radius_max = 1;
  CHECK_FALSE(reshape_body(parent, 0, ReshapeKind::kThickness, 2.0, p));
  CHECK(reshape_body(parent, 0, ReshapeKind::kThickness, 0.9, p));
}

TEST_CASE("reshape swaps a capsule for the box around it", "[evo][mutation][reshape]") {
  const morph::Morphology& parent = antwalker();
  const auto r = reshape_body(parent, index_of(parent, "front_upper_shin"), ReshapeKind::kBox, 1.0, {});
  REQUIRE(r);
  CHECK(r->description == "reshape front_upper_shin capsule -> box");
  const morph::Geom& g = find_body(r->child.root, "front_upper_shin")->geoms.front();
  CHECK(g.type == morph::GeomType::kBox);
  CHECK(g.name == "front_upper_shin_geom");
  CHECK(g.pos.z == Approx(-0.2864));
  CHECK(g.half_x == Approx(0.2864 + 0.08));
  CHECK(g.half_z == 0.08);
  CHECK(g.angle == Approx(90));  // the axis points down: -(-90) degrees about +y
  CHECK_NOTHROW(morph::validate(r->child, {}));
  // Written and read back byte for byte.
  const std::string text = morph::write_morphology(r->child);
  CHECK(morph::write_morphology(morph::parse_morphology(text, "box.xml")) == text);
  // A box is not a capsule: it cannot be swapped again, but its length can change.
  const std::size_t shin = index_of(parent, "front_upper_shin");
  CHECK_FALSE(reshape_body(r->child, shin, ReshapeKind::kBox, 1.0, {}));
  const auto longer = reshape_body(r->child, shin, ReshapeKind::kLength, 0.9, {});
  REQUIRE(longer);
  const morph::Geom& b = find_body(longer->child.root, "front_upper_shin")->geoms.front();
  CHECK(b.half_x == Approx(0.9 * (0.2864 + 0.08)));
  // The proximal face stays where it was.
  CHECK(b.pos.z + b.half_x == Approx(g.pos.z + g.half_x));
}

TEST_CASE("reshape: the operator is deterministic, redraws, and keeps every mutant valid", "[evo][mutation][reshape]") {
  MutationParams p;
  p.reshape_box_weight = 1;
  const auto op = evo::make_mutation("reshape", p);
  CHECK(op->name() == "reshape");
  morph::Morphology body = antwalker();
  int changed = 0;
  for (std::uint64_t i = 0; i < 150; ++i) {
    Stream a(31, Purpose::kMutation, {i}), b(31, Purpose::kMutation, {i});
    const evo::MutationResult r = op->mutate(body, a, {});
    CHECK(morph::write_morphology(r.child) == morph::write_morphology(op->mutate(body, b, {}).child));
    CHECK(a.state() == b.state());
    CHECK_NOTHROW(morph::validate(r.child, {}));
    CHECK(evo::lowest_point(r.child) == Approx(evo::kRestClearance).margin(1e-12));
    CHECK(r.child.motors.size() == body.motors.size());
    CHECK(morph::count_segments(r.child.root) == morph::count_segments(body.root));
    if (r.description != "no valid mutation") ++changed;
    body = r.child;
  }
  CHECK(changed > 100);
  check_bounds(body.root, p);
}

TEST_CASE("reshape draws three values per pick, at most mutation.draws picks", "[evo][mutation][reshape]") {
  // A body whose only parts cannot change under these bounds: every pick fails.
  MutationParams p;
  p.reshape_length_weight = 0;
  p.reshape_thickness_weight = 0;
  p.reshape_range_weight = 0;
  p.reshape_gear_weight = 1;
  p.gear_min = p.gear_max = 100;  // the two-link motor's gear: already at both bounds
  p.draws = 5;
  const morph::Morphology parent = evo_test::two_link();
  Stream rng(3, Purpose::kTest), expected(3, Purpose::kTest);
  CHECK_FALSE(evo::reshape_segment(parent, rng, p));
  for (int i = 0; i < 5; ++i) {
    (void)expected.uniform_double();
    (void)expected.below(2);
    (void)expected.uniform_double();
  }
  CHECK(rng.state() == expected.state());
  const auto op = evo::make_mutation("reshape", p);
  Stream again(3, Purpose::kTest);
  const evo::MutationResult r = op->mutate(parent, again, {});
  CHECK(r.description == "no valid mutation");
  CHECK(r.child == parent);
}
