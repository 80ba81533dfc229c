#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/hash.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"
#include "morph_test_support.h"

using namespace erl2d::morph;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// A tree built in code that uses every kind of value the writer prints.
Morphology built_in_code() {
  Morphology m;
  m.model = "bot & \"friends\"";
  m.description = "A test robot.\n  Second line, indented.";
  m.degrees = false;
  m.total_mass = 7.25;
  m.root_joints = {"sx", "sz", "hy"};
  m.root.name = "core";
  m.root.pos = {0.1, 0.9};
  Geom box;
  box.type = GeomType::kBox;
  box.name = "plate";
  box.pos = {0.05, -0.01};
  box.angle = 0.30000000000000004;  // 0.1 + 0.2: needs all 17 digits
  box.half_x = 0.3;
  box.half_y = 0.15;
  box.half_z = 0.02;
  box.density = 750.5;
  box.friction = 0.8;
  m.root.geoms.push_back(box);
  Geom ball;
  ball.type = GeomType::kSphere;
  ball.radius = 0.125;
  m.root.geoms.push_back(ball);  // unnamed
  Body arm;
  arm.name = "arm<1>";
  arm.pos = {-0.3, 1e-20};
  Joint j;
  j.name = "elbow";
  j.axis_sign = 1;
  j.pos = {0.01, 0};
  j.limited = false;
  j.range_lo = -1.5;
  j.range_hi = 2.25;
  arm.joint = j;
  Geom stick;
  stick.type = GeomType::kCapsule;
  stick.name = "stick";
  stick.radius = 0.04;
  stick.from = {0, 0};
  stick.to = {-0.4, -0.1};
  arm.geoms.push_back(stick);
  m.root.children.push_back(arm);
  Motor mo;
  mo.joint = "elbow";  // unnamed
  mo.gear = 75;
  mo.ctrl_max = 0.5;
  m.motors.push_back(mo);
  return m;
}

std::vector<std::string> round_trip_files() {
  std::vector<std::string> files = {morph_test::antwalker_path()};
  for (const char* f : {"hopper.xml", "walker2d.xml", "half_cheetah.xml"}) files.push_back(morph_test::gymnasium_path(f));
  return files;
}

}  // namespace

TEST_CASE("writing is byte-stable: write(read(write(read(f)))) == write(read(f))", "[morph][writer]") {
  for (const std::string& path : round_trip_files()) {
    INFO(path);
    const Morphology first = read_morphology(path);
    const std::string text = write_morphology(first);
    const Morphology second = parse_morphology(text, "canonical.xml");
    CHECK(write_morphology(second) == text);
    // And the tree itself survives: read(write(m)) == m up to lines and source.
    CHECK(without_locations(second) == without_locations(first));
    CHECK(morphology_hash(second) == morphology_hash(first));
  }
}

TEST_CASE("read(write(m)) == m for a tree built in code", "[morph][writer]") {
  const Morphology m = built_in_code();
  const std::string text = write_morphology(m);
  std::vector<std::string> warnings;
  const Morphology back = parse_morphology(text, "built.xml", {}, &warnings);
  CHECK(warnings.empty());  // the canonical form uses nothing the reader ignores
  CHECK(without_locations(back) == m);
  CHECK(write_morphology(back) == text);
  CHECK_THAT(text, Contains("model=\"bot &amp; &quot;friends&quot;\""));
  CHECK_THAT(text, Contains("axisangle=\"0 1 0 0.30000000000000004\""));
  CHECK_THAT(text, Contains("pos=\"-0.3 0 1e-20\""));
  CHECK_THAT(text, Contains("<compiler angle=\"radian\" settotalmass=\"7.25\" autolimits=\"true\"/>"));
}

TEST_CASE("the canonical form is pinned", "[morph][writer]") {
  const Morphology m = parse_morphology(morph_test::kTwoLink, "t.xml");
  const std::string expected = R"(<mujoco model="two_link">
  <compiler angle="degree" autolimits="true"/>
  <worldbody>
    <body name="torso" pos="0 0 0.5">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso_geom" type="sphere" size="0.2" pos="0 0 0" density="1000" friction="1"/>
      <body name="leg" pos="0.2 0 0">
        <joint name="hip" type="hinge" axis="0 -1 0" pos="0 0 0" limited="true" range="-30 30"/>
        <geom name="leg_geom" type="capsule" size="0.05" fromto="0 0 0 0.3 0 -0.3" density="1000" friction="1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_motor" joint="hip" gear="100" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
)";
  CHECK(write_morphology(m) == expected);
  Morphology described = m;
  described.description = "two links";
  CHECK(write_morphology(described) == "<!--\ntwo links\n-->\n" + expected);
  // Written trimmed (as the reader trims), so any description gives byte-stable text.
  described.description = "\n  -dashes at both ends-  \n";
  const std::string text = write_morphology(described);
  CHECK(text == "<!--\n-dashes at both ends-\n-->\n" + expected);
  CHECK(parse_morphology(text, "t.xml").description == "-dashes at both ends-");
  described.description = " \n ";
  CHECK(write_morphology(described) == expected);
}

TEST_CASE("antwalker's canonical text keeps the description and drops <default>", "[morph][writer]") {
  const Morphology m = read_morphology(morph_test::antwalker_path());
  const std::string text = write_morphology(m);
  CHECK_THAT(text, StartsWith("<!--\nAntWalker2D: the baseline body"));
  CHECK_THAT(text, Contains("only with the ground.\n-->\n<mujoco model=\"antwalker\">\n"));
  CHECK(text.find("<default") == std::string::npos);
  CHECK(text.find('\t') == std::string::npos);
  CHECK(text.back() == '\n');
}

TEST_CASE("morphology_hash ignores the description and sees every value", "[morph][writer][hash]") {
  const Morphology m = read_morphology(morph_test::antwalker_path());
  const std::uint64_t h = morphology_hash(m);
  // Pinned: a change here means every recorded morphology hash changes (update with care).
  CHECK(erl2d::hex64(h) == "5ea71189a61a917c");
  Morphology other = m;
  other.description = "something else";
  other.source = "elsewhere.xml";
  other.root.line = 99;
  CHECK(morphology_hash(other) == h);
  // The hashed text is the file's text less the description and the compiler's autolimits
  // declaration, so the hash is the one recorded before the writer emitted autolimits.
  std::string text = write_morphology(other);
  text = text.substr(text.find("<mujoco"));
  const std::string autolimits = " autolimits=\"true\"";
  REQUIRE(text.find(autolimits) != std::string::npos);
  text.erase(text.find(autolimits), autolimits.size());
  erl2d::Hasher by_text;
  by_text.str(text);
  CHECK(by_text.value() == h);
  other = m;
  other.root.children[0].children[0].joint->range_hi = 35.000000000000007;
  CHECK(morphology_hash(other) != h);
  other = m;
  other.motors[3].gear = 151;
  CHECK(morphology_hash(other) != h);
  other = m;
  std::swap(other.motors[0], other.motors[1]);  // action order is part of the body
  CHECK(morphology_hash(other) != h);
}

TEST_CASE("save_morphology writes through a temporary file", "[morph][writer][file]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "erl2d_morph_test_save";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "robot.xml").string();
  const Morphology m = built_in_code();
  save_morphology(m, path);
  save_morphology(m, path);  // replacing an existing file works too
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == write_morphology(m));
  CHECK(without_locations(read_morphology(path)) == m);

  const std::string bad = (dir / "no_such_dir" / "robot.xml").string();
  try {
    save_morphology(m, bad);
    FAIL("no error");
  } catch (const erl2d::RuntimeError& e) {
    CHECK_THAT(e.what(), StartsWith(bad));
  }
  std::filesystem::remove_all(dir);
}
