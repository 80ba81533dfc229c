#pragma once
// Helpers shared by the morph tests: paths of the data files, and catching an InputError's text.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "support/input_error.h"

namespace morph_test {

inline std::string source_path(const std::string& relative) {
  return std::string(ERL2D_SOURCE_DIR) + "/" + relative;
}

inline std::string antwalker_path() { return source_path("morphologies/antwalker.xml"); }

// Gymnasium's Hopper, Walker2d and HalfCheetah as morphologies/ holds them (byte-identical copies;
// walker2d.xml is Gymnasium's walker2d_v5.xml).
inline std::string gymnasium_path(const std::string& name) { return source_path("morphologies/" + name); }

// The 3D Ant, which erl2d must refuse, lives beside the project only (../shared/mjcf); a user's
// clone has none.
inline std::string shared_mjcf(const std::string& name) {
  return std::string(ERL2D_SHARED_DIR) + "/mjcf/" + name;
}
inline bool have_shared_mjcf() {
  return std::filesystem::is_directory(std::string(ERL2D_SHARED_DIR) + "/mjcf");
}

using erl2d::test::input_error;

// A small valid robot, line 1 = <mujoco>: torso (line 4), leg (line 9) with hinge 'hip'
// (line 10) and capsule 'leg_geom' (line 11), motor 'hip_motor' (line 16).
inline const char* kTwoLink = R"(<mujoco model="two_link">
  <compiler angle="degree"/>
  <worldbody>
    <body name="torso" pos="0 0 0.5">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="sphere" size="0.2"/>
      <body name="leg" pos="0.2 0 0">
        <joint name="hip" type="hinge" axis="0 -1 0" range="-30 30"/>
        <geom name="leg_geom" type="capsule" size="0.05" fromto="0 0 0 0.3 0 -0.3"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_motor" joint="hip" gear="100" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
)";

// kTwoLink with the first occurrence of `from` replaced by `to` (which must be there).
inline std::string two_link_with(const std::string& from, const std::string& to) {
  std::string s = kTwoLink;
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("two_link_with: '" + from + "' not in kTwoLink");
  s.replace(at, from.size(), to);
  return s;
}

}  // namespace morph_test
