// New limbs, "grow-limb" (src/evo/grow_limb.h): regrowth of a lost leg at the torso, fit
// rejection and the next site, the segment cap, part shapes, the documented draw order.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "evo/grow_limb.h"
#include "evo/add_remove_segment.h"
#include "evo/registry.h"
#include "evo/remove_segment.h"
#include "evo/segment_geometry.h"
#include "evo/weighted_pick.h"
#include "evo_test_support.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"
#include "support/bodies.h"

using namespace erl2d;
using evo::LimbSite;
using evo::MutationParams;
using evo::PartShape;
using evo_test::antwalker;

namespace {

using erl2d::test::find_body;

LimbSite leg_at(int angle, std::size_t host = 0) {
  LimbSite s;
  s.host = host;
  s.angle = angle;
  s.second = PartShape::kCapsule;
  return s;
}

// The sites grow_limb draws, by the order docs/evolution.md gives.
LimbSite draw_site(Stream& rng, std::uint64_t bodies, const MutationParams& p) {
  const std::array<double, 3> w{p.part_capsule_weight, p.part_box_weight, p.part_sphere_weight};
  LimbSite s;
  const bool torso = rng.uniform_double() < p.limb_torso_probability;
  s.host = torso || bodies == 1 ? 0 : 1 + static_cast<std::size_t>(rng.below(bodies - 1));
  s.t = static_cast<double>(rng.below(5)) / 4;
  s.angle = static_cast<int>(rng.below(360)) - 180;
  s.first = evo::kPartShapes[evo::pick_weighted(rng, w)];
  if (rng.uniform_double() < p.limb_two_segment_probability) s.second = evo::kPartShapes[evo::pick_weighted(rng, w)];
  return s;
}

}  // namespace

TEST_CASE("grow-limb regrows a lost leg where it was", "[evo][mutation][grow]") {
  const morph::Morphology three = evo::remove_body(antwalker(), "back_upper_hip")->child;
  std::vector<int> fit;
  for (int angle = -180; angle <= -150; ++angle)
    if (evo::grow_limb_at(three, leg_at(angle), {}, {})) fit.push_back(angle);
  REQUIRE(!fit.empty());
  for (int angle : fit) {
    INFO(angle);
    CHECK_FALSE(evo::grow_limb_at(antwalker(), leg_at(angle), {}, {}));  // the leg that is there is in the way
  }
  const auto r = evo::grow_limb_at(three, leg_at(fit.front()), {}, {});
  REQUIRE(r);
  CHECK(r->description == fmt::format("grow torso_limb1 and torso_limb1_lower on torso at {} deg (capsule, capsule)",
                                      fit.front()));
  CHECK_NOTHROW(morph::validate(r->child, {}));
  CHECK(morph::count_segments(r->child.root) == morph::count_segments(three.root) + 2);
  // The motors of the body keep their order; the new ones come last.
  REQUIRE(r->child.motors.size() == three.motors.size() + 2);
  for (std::size_t i = 0; i < three.motors.size(); ++i) CHECK(r->child.motors[i] == three.motors[i]);
  CHECK(r->child.motors[three.motors.size()].joint == "torso_limb1_joint");
  CHECK(r->child.motors.back().joint == "torso_limb1_lower_joint");
  CHECK(r->child.motors.back().gear == 150);
  const morph::Body* limb = find_body(r->child.root, "torso_limb1");
  REQUIRE(limb);
  REQUIRE(limb->joint);
  CHECK(limb->joint->range_lo == -35);
  REQUIRE(limb->children.size() == 1);
  CHECK(limb->children[0].pos == limb->geoms[0].to);  // the lower segment hangs from the distal end
  CHECK(limb->children[0].geoms[0].to == morph::Vec2{0, -0.28});
}

TEST_CASE("grow-limb: a site that does not fit is redrawn", "[evo][mutation][grow]") {
  const morph::Morphology& parent = antwalker();
  const MutationParams p;
  const auto bodies = static_cast<std::uint64_t>(morph::count_segments(parent.root));
  int seen = 0;
  for (std::uint64_t seed = 0; seed < 200 && seen < 3; ++seed) {
    Stream peek(seed, Purpose::kTest);
    const LimbSite first = draw_site(peek, bodies, p);
    if (evo::grow_limb_at(parent, first, {}, p)) continue;  // want a first pick that does not fit
    // The pick that fits, by the documented order.
    std::optional<evo::MutationResult> expected;
    for (int d = 1; d < p.draws && !expected; ++d) expected = evo::grow_limb_at(parent, draw_site(peek, bodies, p), {}, p);
    if (!expected) continue;
    Stream rng(seed, Purpose::kTest);
    const auto r = evo::grow_limb(parent, rng, {}, p);
    REQUIRE(r);
    CHECK(r->description == expected->description);
    CHECK(morph::write_morphology(r->child) == morph::write_morphology(expected->child));
    CHECK(rng.state() == peek.state());
    ++seen;
  }
  CHECK(seen == 3);
}

TEST_CASE("grow-limb stops at morph.max_segments", "[evo][mutation][grow]") {
  const morph::Morphology three = evo::remove_body(antwalker(), "back_upper_hip")->child;
  const int n = morph::count_segments(three.root);
  morph::MorphLimits at_cap;
  at_cap.max_segments = n;
  Stream rng(9, Purpose::kTest);
  const StreamState before = rng.state();
  CHECK_FALSE(evo::grow_limb(three, rng, at_cap, {}));
  CHECK(rng.state() == before);  // nothing drawn
  morph::MorphLimits one_more;
  one_more.max_segments = n + 1;
  LimbSite single = leg_at(-170);
  single.second.reset();
  for (int angle = -180; angle <= -150; ++angle) {
    CHECK_FALSE(evo::grow_limb_at(three, leg_at(angle), one_more, {}));  // two segments never fit under the cap
    single.angle = angle;
    if (evo::grow_limb_at(three, single, {}, {})) CHECK(evo::grow_limb_at(three, single, one_more, {}));
  }
}

TEST_CASE("grow-limb grows boxes and spheres that read back byte for byte", "[evo][mutation][grow]") {
  const morph::Morphology three = evo::remove_body(antwalker(), "back_upper_hip")->child;
  int grown = 0;
  for (PartShape a : evo::kPartShapes)
    for (PartShape b : evo::kPartShapes) {
      LimbSite s = leg_at(-170);
      s.first = a;
      s.second = b;
      for (int angle = -180; angle <= -150; ++angle) {
        s.angle = angle;
        const auto r = evo::grow_limb_at(three, s, {}, {});
        if (!r) continue;
        CHECK_NOTHROW(morph::validate(r->child, {}));
        const std::string text = morph::write_morphology(r->child);
        CHECK(morph::write_morphology(morph::parse_morphology(text, "grown.xml")) == text);
        ++grown;
        break;
      }
    }
  CHECK(grown >= 3);
  // A sphere segment: a ball of the limb's length, its far point the distal end.
  LimbSite ball = leg_at(90);  // straight up: room for anything
  ball.first = PartShape::kSphere;
  ball.second.reset();
  const auto r = evo::grow_limb_at(antwalker(), ball, {}, {});
  REQUIRE(r);
  const morph::Geom& g = find_body(r->child.root, "torso_limb1")->geoms[0];
  CHECK(g.type == morph::GeomType::kSphere);
  CHECK(g.radius == 0.14);
  CHECK(r->description == "grow torso_limb1 on torso at 90 deg (sphere)");
}

TEST_CASE("grow-limb: the operator is deterministic and every mutant valid", "[evo][mutation][grow]") {
  MutationParams p;
  p.part_box_weight = 1;
  p.part_sphere_weight = 1;
  const auto op = evo::make_mutation("grow-limb", p);
  CHECK(op->name() == "grow-limb");
  morph::Morphology body = evo::remove_body(antwalker(), "back_upper_hip")->child;
  int grew = 0;
  for (std::uint64_t i = 0; i < 30; ++i) {
    Stream a(5, Purpose::kMutation, {i}), b(5, Purpose::kMutation, {i});
    const evo::MutationResult r = op->mutate(body, a, {});
    CHECK(morph::write_morphology(r.child) == morph::write_morphology(op->mutate(body, b, {}).child));
    CHECK_NOTHROW(morph::validate(r.child, {}));
    CHECK(evo::lowest_point(r.child) == Approx(evo::kRestClearance).margin(1e-12));
    if (r.description != "no valid mutation") ++grew;
    body = r.child;
  }
  CHECK(grew > 10);
}
