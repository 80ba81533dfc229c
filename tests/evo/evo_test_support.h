#pragma once
// Helpers shared by the evo tests: the baseline body, small hand-made bodies, individuals.
#include <cstdint>
#include <string>

#include "evo/individual.h"
#include "morph/mjcf_reader.h"
#include "morph/morphology.h"

namespace evo_test {

inline const erl2d::morph::Morphology& antwalker() {
  static const erl2d::morph::Morphology m =
      erl2d::morph::read_morphology(std::string(ERL2D_SOURCE_DIR) + "/morphologies/antwalker.xml");
  return m;
}

// Torso sphere (r 0.2) with one hinged, motorized capsule leg: the smallest body that can learn.
// `extra` is inserted inside the torso after the leg (more bodies); `motor_name` names the motor.
inline erl2d::morph::Morphology two_link(const std::string& extra = "", const std::string& motor_name = "hip_motor",
                                         const std::string& angle = "degree") {
  const std::string xml = R"(<mujoco model="two_link">
  <compiler angle=")" + angle + R"("/>
  <worldbody>
    <body name="torso" pos="0 0 0.5">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="sphere" size="0.2"/>
      <body name="leg" pos="0.2 0 0">
        <joint name="hip" type="hinge" axis="0 -1 0" range="-30 30"/>
        <geom name="leg_geom" type="capsule" size="0.05" fromto="0 0 0 0.3 0 -0.3" density="500" friction="0.7"/>
      </body>
      )" + extra + R"(
    </body>
  </worldbody>
  <actuator>
    <motor name=")" + motor_name + R"(" joint="hip" gear="100" ctrlrange="-0.5 0.5"/>
  </actuator>
</mujoco>
)";
  return erl2d::morph::parse_morphology(xml, "two_link");
}

inline erl2d::evo::Individual individual(std::uint64_t id, int age, double fitness) {
  erl2d::evo::Individual x;
  x.id = id;
  x.age = age;
  x.fitness = fitness;
  return x;
}

}  // namespace evo_test
