// Terrains (sim.terrain, sim/terrain.h): flat is exactly the thesis' ground; slope, steps and
// rough have the profiles their keys describe; rough ground is a function of its seed alone;
// every terrain key is validated, naming the key.
#include <catch2/catch.hpp>

#include <box2d/box2d.h>

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "env/walker_env.h"
#include "exp/scripted_run.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"
#include "sim/terrain.h"
#include "sim/world.h"
#include "support/bodies.h"
#include "support/same_bits.h"

using namespace erl2d;

namespace {

using erl2d::test::kAntWalker;

sim::SimParams on(sim::Terrain t) {
  sim::SimParams p;
  p.terrain = t;
  return p;
}

// The world's static ground body (the first body created: last in Box2D's list).
const b2Body* ground_body(sim::World& w) {
  const b2Body* g = nullptr;
  for (const b2Body* b = w.box2d().GetBodyList(); b; b = b->GetNext())
    if (b->GetType() == b2_staticBody) g = b;
  return g;
}

using erl2d::test::same_bits;

}  // namespace

TEST_CASE("flat terrain is exactly the thesis' ground: one two-sided edge at height 0", "[sim][terrain]") {
  const sim::SimParams p;  // defaults: flat
  REQUIRE(p.terrain == sim::Terrain::kFlat);
  const sim::Ground g = sim::make_ground(p, 12345);
  CHECK(g.terrain == sim::Terrain::kFlat);
  CHECK(g.x == std::vector<float>{-p.ground_half_length, p.ground_half_length});
  CHECK(g.y == std::vector<float>{0.0f, 0.0f});
  CHECK(g.height_at(3.7f) == 0.0f);
  CHECK(sim::describe_terrain(p) == "flat");

  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), p);
  sim::World w(model);
  const b2Body* ground = ground_body(w);
  REQUIRE(ground);
  const b2Fixture* f = ground->GetFixtureList();
  REQUIRE(f);
  CHECK(f->GetNext() == nullptr);
  REQUIRE(f->GetType() == b2Shape::e_edge);
  const auto* edge = static_cast<const b2EdgeShape*>(f->GetShape());
  CHECK(!edge->m_oneSided);
  CHECK(edge->m_vertex1.x == -p.ground_half_length);
  CHECK(edge->m_vertex1.y == 0.0f);
  CHECK(edge->m_vertex2.x == p.ground_half_length);
  CHECK(edge->m_vertex2.y == 0.0f);
  CHECK(f->GetFriction() == p.ground_friction);
  // The height term is the torso's y, bit for bit.
  for (int t = 0; t < 200; ++t) {
    w.step();
    const float y = w.link_state(0).y, h = w.root_height();
    REQUIRE(std::memcmp(&y, &h, sizeof(float)) == 0);
  }
  // And the simulate hash pinned in the README (golden/physics.csv has it too).
  env::WalkerEnv env(model, env::EnvParams{});
  CHECK(exp::run_scripted(env, exp::ScriptedActions::kRandom, 7, 3000).hash == 0xdf53cf08d1829babull);
}

TEST_CASE("a non-flat terrain is one chain, level behind terrain_start, shaped after it", "[sim][terrain]") {
  for (const sim::Terrain t : {sim::Terrain::kSlope, sim::Terrain::kSteps, sim::Terrain::kRough}) {
    const sim::SimParams p = on(t);
    INFO(sim::describe_terrain(p));
    const sim::Ground g = sim::make_ground(p, 7);
    REQUIRE(g.x.size() >= 3);
    CHECK(g.x.front() == -p.ground_half_length);
    CHECK(g.x.back() == p.ground_half_length);
    for (std::size_t i = 1; i < g.x.size(); ++i) CHECK(g.x[i] >= g.x[i - 1]);
    for (const float x : {-100.0f, -1.0f, 0.0f, 0.5f, 0.99f}) CHECK(g.height_at(x) == 0.0f);
    const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), p, 7);
    sim::World w(model);
    const b2Fixture* f = ground_body(w)->GetFixtureList();
    REQUIRE(f);
    CHECK(f->GetType() == b2Shape::e_chain);
    CHECK(static_cast<const b2ChainShape*>(f->GetShape())->m_count == static_cast<int32>(g.x.size()));
    // The baseline stands on it (the chain's normal is up: it does not fall through).
    for (int s = 0; s < 300; ++s) w.step();
    CHECK(w.root_height() > 0.5f);
    CHECK(w.ground_contacts() >= 4);
  }
}

TEST_CASE("slope and steps have the heights their keys give", "[sim][terrain]") {
  sim::SimParams p = on(sim::Terrain::kSlope);
  p.slope_angle = -10;
  const sim::Ground slope = sim::make_ground(p, 0);
  const double tan10 = std::tan(10 * 3.14159265358979 / 180);
  CHECK(slope.height_at(p.terrain_start + 20) == Approx(-20 * tan10).margin(1e-4));
  CHECK(slope.height_at(p.terrain_start + p.terrain_length + 50) == Approx(-p.terrain_length * tan10).margin(1e-3));

  p = on(sim::Terrain::kSteps);
  p.step_height = 0.1f;
  p.step_spacing = 2;
  p.terrain_length = 9;  // four steps (at 3, 5, 7 and 9 m)
  const sim::Ground steps = sim::make_ground(p, 0);
  CHECK(steps.height_at(2.9f) == 0.0f);
  CHECK(steps.height_at(3.0f) == Approx(0.1f));  // at a riser: the height after it
  CHECK(steps.height_at(4.5f) == Approx(0.1f));
  CHECK(steps.height_at(8.5f) == Approx(0.3f));
  CHECK(steps.height_at(9.5f) == Approx(0.4f));
  CHECK(steps.height_at(100.0f) == Approx(0.4f));
}

TEST_CASE("rough terrain is a function of its seed: the same for a seed, another for another", "[sim][terrain]") {
  const sim::SimParams p = on(sim::Terrain::kRough);
  const sim::Ground a = sim::make_ground(p, 0x1234), b = sim::make_ground(p, 0x1234), c = sim::make_ground(p, 0x1235);
  CHECK(same_bits(a.x, b.x));
  CHECK(same_bits(a.y, b.y));
  CHECK(same_bits(a.x, c.x));  // the same knots and samples
  CHECK(!same_bits(a.y, c.y));
  // Knots every half wavelength sampled twice: 4 vertices per wavelength, plus both ends.
  CHECK(a.x.size() == static_cast<std::size_t>(4 * p.terrain_length / p.rough_wavelength) + 3);
  float lo = 0, hi = 0;
  for (const float y : a.y) {
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  CHECK(lo >= -p.rough_amplitude);
  CHECK(hi <= p.rough_amplitude);
  CHECK(hi - lo > p.rough_amplitude);  // it is rough
  // Two worlds of one seed step identically (the ground is the model's, built the same each time).
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), p, 0x1234);
  env::WalkerEnv e1(model, env::EnvParams{}), e2(model, env::EnvParams{});
  CHECK(exp::run_scripted(e1, exp::ScriptedActions::kRandom, 3, 1000).hash ==
        exp::run_scripted(e2, exp::ScriptedActions::kRandom, 3, 1000).hash);
  const sim::Model other = sim::compile(morph::read_morphology(kAntWalker), p, 0x1235);
  env::WalkerEnv e3(other, env::EnvParams{});
  CHECK(exp::run_scripted(e1, exp::ScriptedActions::kSine, 1, 1500).hash !=
        exp::run_scripted(e3, exp::ScriptedActions::kSine, 1, 1500).hash);
}

TEST_CASE("the height term is above the ground under the torso on non-flat terrain", "[sim][terrain]") {
  sim::SimParams p = on(sim::Terrain::kSlope);
  p.terrain_start = 0;  // the torso stands where the slope begins
  p.slope_angle = 20;
  const sim::Model model = sim::compile(morph::read_morphology(kAntWalker), p);
  sim::World w(model);
  for (int s = 0; s < 120; ++s) w.step();
  const sim::LinkState t = w.link_state(0);
  CHECK(w.root_height() == t.y - model.ground.height_at(t.x));
}

TEST_CASE("every terrain key is validated, naming the key", "[sim][terrain][config]") {
  struct Bad {
    const char* key;
    void (*set)(sim::SimParams&);
  };
  const Bad bad[] = {
      {"sim.terrain_start", [](sim::SimParams& p) { p.terrain_start = -1; }},
      {"sim.terrain_start", [](sim::SimParams& p) { p.terrain_start = NAN; }},
      {"sim.terrain_length", [](sim::SimParams& p) { p.terrain_length = 0.5f; }},
      {"sim.terrain_length", [](sim::SimParams& p) { p.terrain = sim::Terrain::kSlope; p.terrain_length = 4999.5f; }},
      {"sim.terrain_length", [](sim::SimParams& p) { p.terrain = sim::Terrain::kRough; p.terrain_length = 20000; }},
      {"sim.terrain_length", [](sim::SimParams& p) { p.terrain = sim::Terrain::kSteps; p.ground_half_length = 20000; p.terrain_length = 10000; p.step_spacing = 0.1f; }},
      {"sim.slope_angle", [](sim::SimParams& p) { p.slope_angle = 31; }},
      {"sim.slope_angle", [](sim::SimParams& p) { p.slope_angle = -90; }},
      {"sim.step_height", [](sim::SimParams& p) { p.step_height = 0; }},
      {"sim.step_height", [](sim::SimParams& p) { p.step_height = 0.6f; }},
      {"sim.step_spacing", [](sim::SimParams& p) { p.step_spacing = 0.05f; }},
      {"sim.rough_amplitude", [](sim::SimParams& p) { p.rough_amplitude = 0; }},
      {"sim.rough_amplitude", [](sim::SimParams& p) { p.rough_amplitude = INFINITY; }},
      {"sim.rough_wavelength", [](sim::SimParams& p) { p.rough_wavelength = 0.1f; }},
  };
  for (const Bad& b : bad) {
    sim::SimParams p;
    b.set(p);
    INFO(b.key);
    CHECK_THROWS_AS(sim::validate(p), InputError);
    try {
      sim::validate(p);
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(std::string("config key ") + b.key + ":") != std::string::npos);
    }
  }
  // Flat ignores the terrain's extent, so a short flat ground stays valid as it was.
  sim::SimParams flat;
  flat.ground_half_length = 10;
  CHECK_NOTHROW(sim::validate(flat));
  for (const sim::Terrain t : {sim::Terrain::kSlope, sim::Terrain::kSteps, sim::Terrain::kRough})
    CHECK_NOTHROW(sim::validate(on(t)));
}
