// morph::standing_height: the torso's height when the start pose rests on level ground, for the
// baseline and the Gymnasium bodies, for a rotated box, and bit for bit the height the mutation
// editor rests a body at (evo::rest_on_ground with clearance 0), mutants included.
#include <catch2/catch.hpp>

#include "core/rng.h"
#include "evo/registry.h"
#include "evo/segment_geometry.h"
#include "morph/mjcf_reader.h"
#include "morph/standing_height.h"
#include "morph_test_support.h"

using namespace erl2d;
using morph::standing_height;

TEST_CASE("standing height of the starting bodies", "[morph][standing]") {
  // Hopper and Walker2d: torso at 1.25 m, the foot capsule's axis 1.15 m below it, radius 0.06.
  CHECK(standing_height(morph::read_morphology(morph_test::gymnasium_path("hopper.xml"))) ==
        Approx(1.21).margin(1e-12));
  CHECK(standing_height(morph::read_morphology(morph_test::gymnasium_path("walker2d.xml"))) ==
        Approx(1.21).margin(1e-12));
  // HalfCheetah: the lowest point is the back foot's lower end (file in radians).
  const morph::Morphology cheetah = morph::read_morphology(morph_test::gymnasium_path("half_cheetah.xml"));
  const double h = standing_height(cheetah);
  CHECK(h > 0.5);
  CHECK(h < cheetah.root.pos.z);
  // The baseline stands on its feet' ends: everything at or above the ground at rest.
  const morph::Morphology ant = morph::read_morphology(morph_test::antwalker_path());
  CHECK(standing_height(ant) > 0);
  CHECK(standing_height(ant) <= ant.root.pos.z);
}

TEST_CASE("standing height counts sphere bottoms and rotated box corners", "[morph][standing]") {
  const std::string xml = R"(<mujoco model="box">
  <compiler angle="degree"/>
  <worldbody>
    <body name="torso" pos="0 0 2">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom type="sphere" size="0.25"/>
      <body name="block" pos="0 0 -0.5">
        <joint name="hip" axis="0 -1 0" range="-30 30"/>
        <geom type="box" size="0.3 0.1 0.1" axisangle="0 1 0 90"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="hip" gear="10"/></actuator>
</mujoco>
)";
  // Turned by 90 degrees the box's long half axis (0.3) points down: its lowest corner is 0.8 m
  // below the torso's origin (det::sincos of pi/2 gives cos within 1e-16 of 0).
  CHECK(standing_height(morph::parse_morphology(xml, "box.xml")) == Approx(0.8).margin(1e-12));
}

TEST_CASE("a body rested with its lowest point on the ground has its torso at exactly the standing height",
          "[morph][standing]") {
  std::vector<morph::Morphology> bodies;
  for (const char* f : {"hopper.xml", "walker2d.xml", "half_cheetah.xml"})
    bodies.push_back(morph::read_morphology(morph_test::gymnasium_path(f)));
  bodies.push_back(morph::read_morphology(morph_test::antwalker_path()));
  // Mutants too: their segments are where the editor put them (and it rests each one itself).
  const auto mutation = evo::make_mutation("add-remove-segment");
  for (std::size_t b = 0; b < 4; ++b) {
    morph::Morphology m = bodies[b];
    for (std::uint64_t k = 0; k < 5; ++k) {
      Stream rng(k + 10 * b, Purpose::kMutation, {k});
      m = mutation->mutate(m, rng, {}).child;
      bodies.push_back(m);
    }
  }
  for (morph::Morphology& m : bodies) {
    INFO(m.model);
    evo::rest_on_ground(m, 0.0);
    CHECK(m.root.pos.z == standing_height(m));
    CHECK(evo::lowest_point(m) == Approx(0).margin(1e-12));
  }
}
