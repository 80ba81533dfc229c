// add-remove-segment on Gymnasium's Hopper, Walker2d and HalfCheetah (morphologies/): an add
// extends a foot at its distal end (the capsule end farther from the hinge, whichever of from
// and to the file makes it), the Walker2d's coinciding legs do not block each other, and long
// random sequences both add and remove, every mutant valid.
#include <catch2/catch.hpp>

#include <string>

#include "core/rng.h"
#include "evo/add_segment.h"
#include "evo/registry.h"
#include "morph/mjcf_reader.h"
#include "morph/validate.h"
#include "support/bodies.h"

using namespace erl2d;
using morph::Body;
using morph::Morphology;

namespace {

using erl2d::test::shipped_body;

using erl2d::test::find_body;

// The body named `name` (which must exist).
const Body& body(const Body& root, const std::string& name) {
  const Body* b = find_body(root, name);
  REQUIRE(b != nullptr);
  return *b;
}

}  // namespace

TEST_CASE("an add on a Gymnasium body extends a foot at its distal end", "[evo][mutation][robots]") {
  SECTION("hopper: forward from the toe") {
    const Morphology m = shipped_body("hopper.xml");
    const auto r = evo::add_segment_to(m, "foot", {});
    REQUIRE(r);
    const Body& foot = body(r->child.root, "foot");
    const morph::Geom& cap = foot.geoms[0];  // from = toe (0.13, 0.1), to = heel (-0.26, 0.1); hinge at (-0.13, 0.1)
    REQUIRE(foot.children.size() == 1);
    const Body& ext = foot.children[0];
    CHECK(ext.name == "foot_ext1");
    CHECK(ext.pos == cap.from);
    CHECK(ext.geoms[0].to.x == cap.from.x - cap.to.x);  // 0.39 m forward
    CHECK(ext.geoms[0].to.x > 0.38);
    CHECK(r->child.motors.back().gear == 200);
    // Thigh and leg end where their child begins.
    CHECK_FALSE(evo::add_segment_to(m, "thigh", {}));
    CHECK_FALSE(evo::add_segment_to(m, "leg", {}));
  }
  SECTION("walker2d: either foot, though the other leg lies on top of it") {
    const Morphology m = shipped_body("walker2d.xml");
    const auto right = evo::add_segment_to(m, "foot", {});
    REQUIRE(right);
    const auto both = evo::add_segment_to(right->child, "foot_left", {});
    REQUIRE(both);
    CHECK(body(both->child.root, "foot_left").children[0].name == "foot_left_ext1");
    CHECK_NOTHROW(morph::validate(both->child, {}));
    CHECK_FALSE(evo::add_segment_to(m, "thigh", {}));
    CHECK_FALSE(evo::add_segment_to(m, "leg_left", {}));
  }
  SECTION("half_cheetah: both feet, downward from their lower ends") {
    const Morphology m = shipped_body("half_cheetah.xml");
    for (const char* foot : {"bfoot", "ffoot"}) {
      INFO(foot);
      const auto r = evo::add_segment_to(m, foot, {});
      REQUIRE(r);
      const Body& f = body(r->child.root, foot);
      const Body& ext = f.children.at(0);
      CHECK(ext.pos == f.geoms[0].from);  // the file's capsule points up, to the ankle
      CHECK(ext.geoms[0].to.z < 0);
    }
    CHECK_FALSE(evo::add_segment_to(m, "bthigh", {}));
    CHECK_FALSE(evo::add_segment_to(m, "fthigh", {}));
  }
}

TEST_CASE("add-remove-segment both adds and removes on each Gymnasium body", "[evo][mutation][robots]") {
  const auto mutation = evo::make_mutation("add-remove-segment");
  for (const char* file : {"hopper.xml", "walker2d.xml", "half_cheetah.xml"}) {
    INFO(file);
    int adds = 0, removes = 0, unchanged = 0;
    for (std::uint64_t seq = 0; seq < 100; ++seq) {
      Morphology m = shipped_body(file);
      for (std::uint64_t step = 0; step < 5; ++step) {
        Stream rng(seq, Purpose::kMutation, {step});
        const evo::MutationResult r = mutation->mutate(m, rng, {});
        CHECK_NOTHROW(morph::validate(r.child, {}));
        if (r.description.rfind("add ", 0) == 0) ++adds;
        else if (r.description.rfind("remove ", 0) == 0) ++removes;
        else ++unchanged;
        m = r.child;
      }
    }
    CHECK(adds > 100);
    CHECK(removes > 100);
    CHECK(unchanged == 0);
  }
}
