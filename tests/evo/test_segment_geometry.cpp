#include <catch2/catch.hpp>

#include <cmath>

#include "evo/segment_geometry.h"
#include "evo_test_support.h"

using namespace erl2d::evo;
using erl2d::morph::Geom;
using erl2d::morph::GeomType;
using erl2d::morph::Vec2;

TEST_CASE("segment distance: parallel, crossing, end to side, points", "[evo][geometry]") {
  CHECK(segment_distance({0, 0}, {1, 0}, {0, 2}, {1, 2}) == 2);
  CHECK(segment_distance({0, 0}, {2, 2}, {0, 2}, {2, 0}) == 0);      // an X
  CHECK(segment_distance({0, 0}, {2, 0}, {1, 3}, {1, 1}) == 1);      // end above the middle
  CHECK(segment_distance({0, 0}, {1, 0}, {4, 4}, {4, 4}) == 5);      // point to end point
  CHECK(segment_distance({3, 4}, {3, 4}, {0, 0}, {0, 0}) == 5);      // two points
  CHECK(segment_distance({0, 0}, {1, 0}, {2, 0}, {3, 0}) == 1);      // collinear, apart
  CHECK(segment_distance({0, 0}, {2, 0}, {1, 0}, {3, 0}) == 0);      // collinear, overlapping
}

TEST_CASE("capsules that only touch do not overlap", "[evo][geometry]") {
  const Capsule p{{0, 0}, {1, 0}, 0.5};
  CHECK_FALSE(capsules_overlap(p, {{0, 1}, {1, 1}, 0.5}));  // distance 1 = 0.5 + 0.5
  CHECK(capsules_overlap(p, {{0, 0.99}, {1, 0.99}, 0.5}));
  CHECK(capsules_overlap(p, {{0.5, 0.5}, {0.5, 0.5}, 0.25}));  // a sphere
}

TEST_CASE("geoms become capsules in the root frame", "[evo][geometry]") {
  Geom box;
  box.type = GeomType::kBox;
  box.pos = {1, 2};
  box.half_x = 0.3;
  box.half_z = 0.1;
  box.half_y = 0.1;
  const Capsule c = geom_capsule(box, {1, 0}, true);
  CHECK(c.a.x == Approx(1.7));
  CHECK(c.a.z == 2);
  CHECK(c.b.x == Approx(2.3));
  CHECK(c.b.z == 2);
  CHECK(c.radius == 0.1);
  box.half_x = 0.1;
  box.half_z = 0.4;  // taller than wide: along z
  const Capsule t = geom_capsule(box, {0, 0}, true);
  CHECK(t.a.x == 1);
  CHECK(t.a.z == Approx(1.6));
  CHECK(t.b.x == 1);
  CHECK(t.b.z == Approx(2.4));
  CHECK(t.radius == 0.1);
  Geom ball;
  ball.type = GeomType::kSphere;
  ball.pos = {0.5, 0.5};
  ball.radius = 0.2;
  const Capsule s = geom_capsule(ball, {1, 1}, true);
  CHECK(s.a == Vec2{1.5, 1.5});
  CHECK(s.b == s.a);
}

TEST_CASE("lowest point of the antwalker and re-resting it", "[evo][geometry]") {
  erl2d::morph::Morphology m = evo_test::antwalker();
  // The feet: torso 0.76; upper legs: hip and thigh 0.0486 down each, shin 0.5728, radius 0.08.
  const double lowest = 0.76 - 0.0486 - 0.0486 - 0.5728 - 0.08;
  CHECK(lowest_point(m) == Approx(lowest).margin(1e-12));
  rest_on_ground(m, 0.02);
  CHECK(lowest_point(m) == Approx(0.02).margin(1e-15));
  CHECK(m.root.pos.z == Approx(0.76 + (0.02 - lowest)).margin(1e-12));
  rest_on_ground(m, 0.25);
  CHECK(lowest_point(m) == Approx(0.25).margin(1e-15));
}

TEST_CASE("lowest point counts box corners, rotated boxes included", "[evo][geometry]") {
  erl2d::morph::Morphology m = evo_test::two_link();
  Geom box;
  box.type = GeomType::kBox;
  box.pos = {0, -1};
  box.half_x = 0.3;
  box.half_y = 0.1;
  box.half_z = 0.1;
  m.root.geoms.push_back(box);
  CHECK(lowest_point(m) == Approx(0.5 - 1 - 0.1).margin(1e-12));
  m.root.geoms.back().angle = 90;  // now 0.3 tall
  CHECK(lowest_point(m) == Approx(0.5 - 1 - 0.3).margin(1e-12));
  m.root.geoms.back().angle = 45;  // a corner points down: (0.3 + 0.1) / sqrt 2
  CHECK(lowest_point(m) == Approx(0.5 - 1 - 0.4 / std::sqrt(2.0)).margin(1e-12));
}
