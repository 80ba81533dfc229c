#include <catch2/catch.hpp>

#include <cmath>

#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "support/bodies.h"

using namespace erl2d;

namespace {
using erl2d::test::kAntWalker;
}

TEST_CASE("the baseline compiles to 9 links, 8 hinges and 8 motors", "[sim][model]") {
  const morph::Morphology m = morph::read_morphology(kAntWalker);
  const sim::Model model = sim::compile(m, sim::SimParams{});
  // torso + four fixed hips merge into one link; thighs and shins are links of their own
  CHECK(model.links.size() == 9);
  CHECK(model.joints.size() == 8);
  CHECK(model.motors.size() == 8);
  CHECK(model.links[0].name == "torso");
  for (const sim::MotorModel& mo : model.motors) CHECK(mo.max_torque == 150.0f);
  // Mass: density 1000 kg/m^3 * 0.05 m slab. Torso disc pi 0.25^2 * 50 = 9.817 kg.
  double capsules = 0;
  for (double len : {0.28, 0.28, 0.5728}) capsules += 2 * 50.0 * (2 * 0.08 * len + M_PI * 0.08 * 0.08);
  for (double len : {0.28, 0.28, 0.241}) capsules += 2 * 50.0 * (2 * 0.08 * len + M_PI * 0.08 * 0.08);
  CHECK(model.total_mass == Approx(M_PI * 0.0625 * 50 + capsules).epsilon(1e-3));
}

TEST_CASE("a single capsule's mass properties are exact", "[sim][model]") {
  morph::Morphology m;
  m.root.name = "torso";
  m.root.pos = {0, 1};
  morph::Geom g;
  g.type = morph::GeomType::kCapsule;
  g.from = {-0.5, 0};
  g.to = {0.5, 0};
  g.radius = 0.1;
  g.density = 1000;
  m.root.geoms.push_back(g);
  const sim::Model model = sim::compile(m, sim::SimParams{});
  const double rho = 50, r = 0.1, L = 1.0;
  const double mass = rho * (2 * r * L + M_PI * r * r);
  CHECK(model.links[0].mass == Approx(mass).epsilon(1e-6));
  CHECK(model.links[0].com.x == Approx(0).margin(1e-7));
  // Rectangle plus two half discs (centroid 4r/3pi beyond each end), parallel-axis theorem.
  const double mr = rho * 2 * r * L, mh = rho * M_PI * r * r / 2, d = 4 * r / (3 * M_PI);
  const double inertia = mr * (L * L + 4 * r * r) / 12 + 2 * (mh * r * r / 2 - mh * d * d + mh * (L / 2 + d) * (L / 2 + d));
  CHECK(model.links[0].inertia == Approx(inertia).epsilon(1e-5));
  CHECK(model.links[0].shapes.size() == 3);  // two end circles and the box between them
}

TEST_CASE("hinge sign and limits follow the file's axis", "[sim][model]") {
  morph::Morphology m = morph::read_morphology(kAntWalker);
  morph::Body& thigh = m.root.children[0].children[0];
  REQUIRE(thigh.joint);
  thigh.joint->axis_sign = 1;  // "0 1 0": q is clockwise in Box2D
  thigh.joint->range_lo = -10;
  thigh.joint->range_hi = 40;
  const sim::Model model = sim::compile(m, sim::SimParams{});
  const sim::JointModel& j = model.joints[0];
  CHECK(j.sign == -1.0f);
  CHECK(j.lower == Approx(-40 * M_PI / 180));
  CHECK(j.upper == Approx(10 * M_PI / 180));
  CHECK(model.joints[1].sign == 1.0f);
}
