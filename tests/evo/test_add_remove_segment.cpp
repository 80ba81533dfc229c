#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "core/rng.h"
#include "evo/add_remove_segment.h"
#include "evo/add_segment.h"
#include "evo/remove_segment.h"
#include "evo/segment_geometry.h"
#include "evo_test_support.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"
#include "support/bodies.h"

using namespace erl2d::evo;
using erl2d::Purpose;
using erl2d::Stream;
using erl2d::morph::Body;
using erl2d::morph::Morphology;
using erl2d::morph::MorphLimits;
using evo_test::antwalker;
using evo_test::two_link;

namespace {

int hinges(const Body& b) {
  int n = b.joint ? 1 : 0;
  for (const Body& c : b.children) n += hinges(c);
  return n;
}

using erl2d::test::find_body;

std::set<std::string> joint_names(const Body& b, std::set<std::string> acc = {}) {
  if (b.joint) acc.insert(b.joint->name);
  for (const Body& c : b.children) acc = joint_names(c, std::move(acc));
  return acc;
}

void check_valid(const Morphology& m, const MorphLimits& limits = {}) {
  CHECK_NOTHROW(erl2d::morph::validate(m, limits));
}

// The antwalker without its back upper leg: the back lower shin then has room to grow.
Morphology three_legs() { return remove_body(antwalker(), "back_upper_thigh")->child; }

// A stream whose first uniform_double() picks add (true) or remove (false).
Stream stream_choosing(bool add, std::uint64_t start = 0) {
  for (std::uint64_t i = start;; ++i) {
    Stream s(7, Purpose::kTest, {i});
    Stream peek = s;
    if ((peek.uniform_double() < 0.5) == add) return s;
  }
}

}  // namespace

TEST_CASE("add attaches one hinged, motorized copy at the distal end", "[evo][mutation]") {
  const Morphology parent = two_link();
  const auto r = add_segment_to(parent, "leg", {});
  REQUIRE(r);
  const Morphology& c = r->child;
  check_valid(c);
  CHECK(r->description == "add leg_ext1 to leg");
  CHECK(erl2d::morph::count_segments(c.root) == erl2d::morph::count_segments(parent.root) + 1);
  CHECK(hinges(c.root) == hinges(parent.root) + 1);
  REQUIRE(c.motors.size() == parent.motors.size() + 1);
  const Body* ext = find_body(c.root, "leg_ext1");
  REQUIRE(ext);
  REQUIRE(ext->joint);
  CHECK(find_body(c.root, "leg")->children.size() == 1);
  CHECK(ext->pos == erl2d::morph::Vec2{0.3, -0.3});  // the leg capsule's `to`
  CHECK(ext->joint->name == "leg_ext1_joint");
  CHECK(ext->joint->pos == erl2d::morph::Vec2{0, 0});
  CHECK(ext->joint->axis_sign == -1);
  CHECK(ext->joint->range_lo == -30);
  CHECK(ext->joint->range_hi == 30);
  REQUIRE(ext->geoms.size() == 1);
  const auto& g = ext->geoms[0];
  CHECK(g.name == "leg_ext1_geom");
  CHECK(g.from == erl2d::morph::Vec2{0, 0});
  CHECK(g.to == erl2d::morph::Vec2{0.3, -0.3});
  CHECK(g.radius == 0.05);
  CHECK(g.density == 500);
  CHECK(g.friction == 0.7);
  const auto& mo = c.motors.back();
  CHECK(mo.name == "leg_ext1");
  CHECK(mo.joint == "leg_ext1_joint");
  CHECK(mo.gear == 100);
  CHECK(mo.ctrl_max == 0.5);
  CHECK(c.motors.front() == parent.motors.front());  // existing action order kept
}

TEST_CASE("add on the antwalker: a shin with room grows a foot", "[evo][mutation]") {
  const Morphology parent = three_legs();
  const auto r = add_segment_to(parent, "back_lower_shin", {});
  REQUIRE(r);
  CHECK(r->description == "add back_lower_shin_ext1 to back_lower_shin");
  check_valid(r->child);
  CHECK(r->child.motors.back().gear == 150);
  CHECK(find_body(r->child.root, "back_lower_shin_ext1")->geoms[0].to == erl2d::morph::Vec2{0, -0.241});
}

TEST_CASE("add on the baseline antwalker: the feet can grow, hips and thighs cannot", "[evo][mutation]") {
  // Hips and thighs end where their own child begins, so an extension would overlap that
  // child. The shins of a pair stand 0.19 m apart (radius 0.08), so each foot has room.
  for (const char* b : {"front_upper_hip", "front_upper_thigh", "front_lower_thigh", "back_upper_thigh",
                        "back_lower_thigh", "back_lower_hip"})
    CHECK_FALSE(add_segment_to(antwalker(), b, {}));
  for (const char* b : {"front_upper_shin", "front_lower_shin", "back_upper_shin", "back_lower_shin"}) {
    const auto r = add_segment_to(antwalker(), b, {});
    REQUIRE(r);
    check_valid(r->child);
  }
  Stream rng(1, Purpose::kTest);
  CHECK(add_segment(antwalker(), rng, {}));
}

TEST_CASE("new names skip every name already taken", "[evo][mutation]") {
  // The motor name leg_ext1 is taken, so k = 1 is not free.
  const auto r = add_segment_to(two_link("", "leg_ext1"), "leg", {});
  REQUIRE(r);
  CHECK(r->description == "add leg_ext2 to leg");
  check_valid(r->child);
  const auto r2 = add_segment_to(two_link(R"(<body name="leg_ext1_ext1" pos="-1 0 0"><geom type="sphere" size="0.01"/></body>)"),
                                 "leg", {});
  REQUIRE(r2);
  const auto r3 = add_segment_to(r2->child, "leg_ext1", {});
  REQUIRE(r3);
  CHECK(r3->description == "add leg_ext1_ext2 to leg_ext1");
  check_valid(r3->child);
}

TEST_CASE("a welded segment gives its copy the default hinge and motor", "[evo][mutation]") {
  const std::string arm = R"(<body name="arm" pos="-0.2 0 0"><geom type="capsule" size="0.04" fromto="0 0 0 -0.3 0 0"/></body>)";
  const auto r = add_segment_to(two_link(arm), "arm", {});
  REQUIRE(r);
  check_valid(r->child);
  const Body* ext = find_body(r->child.root, "arm_ext1");
  REQUIRE(ext);
  CHECK(ext->joint->axis_sign == -1);
  CHECK(ext->joint->limited);
  CHECK(ext->joint->range_lo == -35);
  CHECK(ext->joint->range_hi == 35);
  CHECK(r->child.motors.back().gear == 150);
  CHECK(r->child.motors.back().ctrl_max == 1);
  // In a radian file the same 35 degrees are written in radians.
  const auto rad = add_segment_to(two_link(arm, "hip_motor", "radian"), "arm", {});
  REQUIRE(rad);
  CHECK(find_body(rad->child.root, "arm_ext1")->joint->range_hi == Approx(0.6108652381980153).epsilon(1e-15));
}

TEST_CASE("an add whose new capsule would overlap another body is refused", "[evo][mutation]") {
  // The leg's extension runs from (0.5, -0.3) to (0.8, -0.6) in the torso's frame.
  const auto rock = [](const std::string& pos, const std::string& shape) {
    return two_link(R"(<body name="rock" pos=")" + pos + R"("><geom )" + shape + "/></body>");
  };
  CHECK_FALSE(add_segment_to(rock("0.8 0 -0.6", R"(type="sphere" size="0.05")"), "leg", {}));
  CHECK_FALSE(add_segment_to(rock("0.65 0 -0.45", R"(type="sphere" size="0.01")"), "leg", {}));
  CHECK(add_segment_to(rock("1.5 0 0", R"(type="sphere" size="0.05")"), "leg", {}));
  // A box counts along its longer half axis: 0.4 wide reaches the extension, 0.1 wide does not.
  CHECK_FALSE(add_segment_to(rock("1.1 0 -0.6", R"(type="box" size="0.4 0.1 0.02")"), "leg", {}));
  CHECK(add_segment_to(rock("1.1 0 -0.6", R"(type="box" size="0.1 0.1 0.02")"), "leg", {}));
  // Drawn at random, every candidate is tried: the only one (the leg) fails, so nothing.
  Stream rng(3, Purpose::kTest);
  CHECK_FALSE(add_segment(rock("0.8 0 -0.6", R"(type="sphere" size="0.05")"), rng, {}));
}

TEST_CASE("the segment cap stops adds", "[evo][mutation]") {
  const Morphology parent = three_legs();
  const int n = erl2d::morph::count_segments(parent.root);
  MorphLimits at_cap;
  at_cap.max_segments = n;
  CHECK_FALSE(add_segment_to(parent, "back_lower_shin", at_cap));
  MorphLimits room;
  room.max_segments = n + 1;
  CHECK(add_segment_to(parent, "back_lower_shin", room));
  const auto op = make_add_remove_segment();
  for (std::uint64_t i = 0; i < 40; ++i) {
    Stream rng(11, Purpose::kTest, {i});
    const MutationResult r = op->mutate(parent, rng, at_cap);
    CHECK(r.description.rfind("remove ", 0) == 0);
    CHECK(erl2d::morph::count_segments(r.child.root) < n);
  }
}

TEST_CASE("remove takes the whole subtree and the motors of its hinges", "[evo][mutation]") {
  const Morphology& parent = antwalker();
  const auto r = remove_body(parent, "back_lower_thigh");
  REQUIRE(r);
  CHECK(r->description == "remove back_lower_thigh (2 bodies, 2 motors)");
  check_valid(r->child);
  CHECK(erl2d::morph::count_segments(r->child.root) == 11);
  CHECK_FALSE(find_body(r->child.root, "back_lower_thigh"));
  CHECK_FALSE(find_body(r->child.root, "back_lower_shin"));
  CHECK(find_body(r->child.root, "back_lower_hip"));
  REQUIRE(r->child.motors.size() == 6);
  const std::set<std::string> joints = joint_names(r->child.root);
  for (const auto& mo : r->child.motors) CHECK(joints.contains(mo.joint));
  // The remaining motors keep their order and settings.
  std::size_t k = 0;
  for (const auto& mo : parent.motors)
    if (joints.contains(mo.joint)) CHECK(r->child.motors[k++] == mo);
  CHECK(remove_body(parent, "front_upper_hip")->description == "remove front_upper_hip (3 bodies, 2 motors)");
  CHECK(remove_body(parent, "front_upper_shin")->description == "remove front_upper_shin (1 body, 1 motor)");
  CHECK_FALSE(remove_body(parent, "torso"));
  CHECK_FALSE(remove_body(parent, "no_such_body"));
}

TEST_CASE("a mutation never leaves a body without motors", "[evo][mutation]") {
  const Morphology parent = two_link();
  CHECK_FALSE(remove_body(parent, "leg"));
  Stream none(5, Purpose::kTest);
  CHECK_FALSE(remove_segment(parent, none));
  const auto op = make_add_remove_segment();
  // Even where the coin says remove, the only possible edit is an add.
  Stream rng = stream_choosing(false);
  const MutationResult r = op->mutate(parent, rng, {});
  CHECK(r.description == "add leg_ext1 to leg");
  CHECK(r.child.motors.size() == 2);
  for (std::uint64_t i = 0; i < 30; ++i) {
    Stream s(13, Purpose::kTest, {i});
    CHECK_FALSE(op->mutate(parent, s, {}).child.motors.empty());
  }
}

TEST_CASE("when neither edit is possible the parent comes back unchanged", "[evo][mutation]") {
  const Morphology parent = two_link();
  MorphLimits cap;
  cap.max_segments = 2;
  const auto op = make_add_remove_segment();
  for (bool add : {true, false}) {
    Stream rng = stream_choosing(add);
    const MutationResult r = op->mutate(parent, rng, cap);
    CHECK(r.description == "no valid mutation");
    CHECK(r.child == parent);
  }
}

TEST_CASE("a mutant rests 0.01 m above the ground", "[evo][mutation]") {
  const auto op = make_add_remove_segment();
  const Morphology parent = three_legs();
  for (std::uint64_t i = 0; i < 20; ++i) {
    Stream rng(17, Purpose::kTest, {i});
    const MutationResult r = op->mutate(parent, rng, {});
    CHECK(lowest_point(r.child) == Approx(kRestClearance).margin(1e-15));
  }
  // On the two-link body the only edit is the add: the leg twice as long lifts the torso to
  // 0.3 + 0.3 + 0.05 (radius) + 0.01 above the ground.
  Stream rng(23, Purpose::kTest);
  const MutationResult r = op->mutate(two_link(), rng, {});
  CHECK(r.description == "add leg_ext1 to leg");
  CHECK(r.child.root.pos.z == Approx(0.66).margin(1e-12));
}

TEST_CASE("mutation is deterministic in its stream", "[evo][mutation]") {
  const auto op = make_add_remove_segment();
  const Morphology parent = three_legs();
  std::set<std::string> distinct;
  for (std::uint64_t i = 0; i < 20; ++i) {
    Stream a(19, Purpose::kMutation, {i});
    Stream b(19, Purpose::kMutation, {i});
    const std::string ta = erl2d::morph::write_morphology(op->mutate(parent, a, {}).child);
    const std::string tb = erl2d::morph::write_morphology(op->mutate(parent, b, {}).child);
    CHECK(ta == tb);
    CHECK(a.state() == b.state());
    distinct.insert(ta);
  }
  CHECK(distinct.size() >= 5);  // 10 removals and one add are possible
}

TEST_CASE("200 chained mutations from the antwalker stay valid and round-trip", "[evo][mutation]") {
  const auto op = make_add_remove_segment();
  const MorphLimits limits;
  Morphology m = antwalker();
  Stream rng(2024, Purpose::kMutation);
  int adds = 0, removes = 0;
  for (int step = 0; step < 200; ++step) {
    const MutationResult r = op->mutate(m, rng, limits);
    INFO("step " << step << ": " << r.description);
    REQUIRE_NOTHROW(erl2d::morph::validate(r.child, limits));
    const std::string text = erl2d::morph::write_morphology(r.child);
    const Morphology back = erl2d::morph::parse_morphology(text, "chain", limits);
    REQUIRE(erl2d::morph::write_morphology(back) == text);
    REQUIRE_FALSE(r.child.motors.empty());
    REQUIRE(lowest_point(r.child) == Approx(kRestClearance).margin(1e-12));
    adds += r.description.rfind("add ", 0) == 0;
    removes += r.description.rfind("remove ", 0) == 0;
    m = r.child;
  }
  CHECK(adds > 20);
  CHECK(removes > 20);
}
