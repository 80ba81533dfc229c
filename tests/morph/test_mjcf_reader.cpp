#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "morph/mjcf_reader.h"
#include "morph_test_support.h"

using namespace erl2d::morph;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using morph_test::input_error;
using morph_test::two_link_with;

namespace {

// The leg capsule's shape attributes in kTwoLink, replaced whole by the geometry tests.
const std::string kLegShape = "size=\"0.05\" fromto=\"0 0 0 0.3 0 -0.3\"";

std::string mjcf_error(const std::string& xml) {
  return input_error([&] { parse_morphology(xml, "t.xml"); });
}

void collect(const Body& b, std::vector<const Body*>& out) {
  out.push_back(&b);
  for (const Body& c : b.children) collect(c, out);
}

std::vector<const Body*> bodies(const Morphology& m) {
  std::vector<const Body*> out;
  collect(m.root, out);
  return out;
}

const Body& body_named(const Morphology& m, const std::string& name) {
  for (const Body* b : bodies(m))
    if (b->name == name) return *b;
  FAIL("no body " << name);
  throw;
}

int hinge_count(const Morphology& m) {
  int n = 0;
  for (const Body* b : bodies(m)) n += b->joint ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("antwalker.xml loads as the 13-part baseline", "[morph][reader]") {
  std::vector<std::string> warnings;
  const Morphology m = read_morphology(morph_test::antwalker_path(), {}, &warnings);
  CHECK(warnings.empty());
  CHECK(m.model == "antwalker");
  CHECK(m.degrees);
  CHECK(m.total_mass == 0);
  CHECK(m.source == morph_test::antwalker_path());
  CHECK(count_segments(m.root) == 13);
  CHECK(hinge_count(m) == 8);
  REQUIRE(m.motors.size() == 8);
  CHECK(m.root_joints == RootJoints{"rootx", "rootz", "rooty"});

  // The description is the leading comment, trimmed.
  CHECK_THAT(m.description, StartsWith("AntWalker2D: the baseline body"));
  CHECK_THAT(m.description, Catch::Matchers::EndsWith("only with the ground."));

  CHECK(m.root.name == "torso");
  CHECK(m.root.line == 26);
  CHECK(m.root.pos == Vec2{0, 0.76});
  CHECK_FALSE(m.root.joint);
  REQUIRE(m.root.geoms.size() == 1);
  CHECK(m.root.geoms[0].type == GeomType::kSphere);
  CHECK(m.root.geoms[0].radius == 0.25);
  CHECK(m.root.geoms[0].density == 1000);
  CHECK(m.root.geoms[0].friction == 1.0);
  CHECK(m.root.children.size() == 4);

  for (const Body* b : bodies(m)) {
    REQUIRE(b->geoms.size() == 1);
    if (b == &m.root) continue;
    CHECK(b->geoms[0].type == GeomType::kCapsule);
    CHECK(b->geoms[0].radius == 0.08);
    const bool hip = b->name.ends_with("_hip");
    CHECK(b->joint.has_value() == !hip);  // hips are welded to the torso
    if (b->joint) {
      CHECK(b->joint->axis_sign == -1);
      CHECK(b->joint->limited);  // from <default><joint limited="true" range="-35 35">
      CHECK(b->joint->range_lo == -35);
      CHECK(b->joint->range_hi == 35);
      CHECK(b->joint->pos == Vec2{0, 0});
    }
  }
  const Body& thigh = body_named(m, "front_upper_thigh");
  CHECK(thigh.pos == Vec2{0.2758, -0.0486});
  CHECK(thigh.geoms[0].from == Vec2{0, 0});
  CHECK(thigh.geoms[0].to == Vec2{0.2758, -0.0486});
  CHECK(body_named(m, "front_upper_shin").geoms[0].to == Vec2{0, -0.5728});
  CHECK(body_named(m, "back_lower_shin").geoms[0].to == Vec2{0, -0.241});

  // Actuator order is the file's order; gear comes from <default><motor gear="150">.
  CHECK(m.motors[0].name == "front_upper_thigh");
  CHECK(m.motors[0].joint == "front_upper_thigh_joint");
  CHECK(m.motors[7].joint == "back_lower_shin_joint");
  for (const Motor& mo : m.motors) {
    CHECK(mo.gear == 150);
    CHECK(mo.ctrl_max == 1);
    CHECK(mo.line > 0);
  }
}

TEST_CASE("the Gymnasium planar models import", "[morph][reader]") {
  SECTION("hopper") {
    std::vector<std::string> warnings;
    const Morphology m = read_morphology(morph_test::gymnasium_path("hopper.xml"), {}, &warnings);
    CHECK(count_segments(m.root) == 4);
    CHECK(m.motors.size() == 3);
    CHECK(m.motors[0].gear == 200);
    CHECK(m.motors[0].ctrl_max == 1);  // the motor's own ctrlrange beats the default's -.4 .4
    CHECK(m.root.pos == Vec2{0, 1.25});
    // Torso capsule: size "r halflength" along local z, centred on the body origin.
    const Geom& torso = m.root.geoms[0];
    CHECK(torso.radius == 0.05);
    CHECK(torso.from == Vec2{0, -0.19999999999999996});
    CHECK(torso.to == Vec2{0, 0.19999999999999996});
    // Foot: quat (0.707, 0, -0.707, 0) turns local +z to -x; pos (-0.065, 0.1), half 0.195.
    const Geom& foot = body_named(m, "foot").geoms[0];
    CHECK(foot.friction == 2.0);
    CHECK(foot.from.x == Approx(0.13).margin(1e-12));
    CHECK(foot.to.x == Approx(-0.26).margin(1e-12));
    CHECK(foot.from.z == Approx(0.1).margin(1e-12));
    CHECK(foot.to.z == Approx(0.1).margin(1e-12));
    const Joint& leg = *body_named(m, "leg").joint;
    CHECK(leg.pos == Vec2{0, 0.25});
    CHECK(leg.range_lo == -150);
    CHECK(leg.range_hi == 0);
    // Ignored solver details are reported once per attribute name, the floor once.
    const auto count = [&](const std::string& text) {
      return std::count_if(warnings.begin(), warnings.end(),
                           [&](const std::string& w) { return w.find(text) != std::string::npos; });
    };
    CHECK(count("'armature'") == 1);
    CHECK(count("'damping'") == 1);
    CHECK(count("'timestep'") == 1);
    CHECK(count("'ctrllimited'") == 1);
    CHECK(count("floor") == 1);
    for (const std::string& w : warnings) CHECK_THAT(w, StartsWith(morph_test::gymnasium_path("hopper.xml") + ":"));
  }
  SECTION("walker2d_v5") {
    const Morphology m = read_morphology(morph_test::gymnasium_path("walker2d.xml"));
    CHECK(count_segments(m.root) == 7);
    CHECK(hinge_count(m) == 6);
    CHECK(m.motors.size() == 6);
    CHECK(body_named(m, "foot_left").geoms[0].friction == 1.9);
    CHECK(body_named(m, "thigh").geoms[0].friction == 0.9);  // own value over the default .7
  }
  SECTION("half_cheetah") {
    const Morphology m = read_morphology(morph_test::gymnasium_path("half_cheetah.xml"));
    CHECK_FALSE(m.degrees);
    CHECK(m.total_mass == 14);
    CHECK(count_segments(m.root) == 7);
    CHECK(m.motors.size() == 6);
    CHECK(m.motors[5].gear == 30);
    CHECK(m.root.geoms.size() == 2);
    CHECK(m.root.geoms[0].from == Vec2{-0.5, 0});
    CHECK(m.root.geoms[0].to == Vec2{0.5, 0});
    // head: axisangle "0 1 0 .87" (radians) turns +z toward +x by 0.87.
    const Geom& head = m.root.geoms[1];
    const double hx = 0.15 * std::sin(0.87), hz = 0.15 * std::cos(0.87);
    CHECK(head.from.x == Approx(0.6 - hx).margin(1e-12));
    CHECK(head.from.z == Approx(0.1 - hz).margin(1e-12));
    CHECK(head.to.x == Approx(0.6 + hx).margin(1e-12));
    CHECK(head.to.z == Approx(0.1 + hz).margin(1e-12));
    const Joint& bthigh = *body_named(m, "bthigh").joint;
    CHECK(bthigh.axis_sign == 1);
    CHECK(bthigh.range_lo == -0.52);
    CHECK(bthigh.range_hi == 1.05);
  }
}

TEST_CASE("ant.xml is refused at its first non-planar joint", "[morph][reader][shared]") {
  if (!morph_test::have_shared_mjcf()) {
    WARN("skipped: " << ERL2D_SHARED_DIR << "/mjcf does not exist");
    return;
  }
  const std::string path = morph_test::shared_mjcf("ant.xml");
  const std::string msg = input_error([&] { read_morphology(path); });
  CHECK_THAT(msg, StartsWith(path + ":24: "));
  CHECK_THAT(msg, Contains("'root'") && Contains("free joint") && Contains("not planar"));
  CHECK_THAT(msg, Contains("rootx") && Contains("rootz") && Contains("rooty"));
}

TEST_CASE("every malformed example under tests/data/morph is refused where its comment says",
          "[morph][reader][data]") {
  // Each file's first line: <!-- ... Expected error at line N: "TEXT" -->
  const std::regex expected(R"(Expected error at line (\d+): \"(.*)\" -->)");
  int files = 0;
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(morph_test::source_path("tests/data/morph")))
    paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    if (p.extension() != ".xml") continue;
    std::ifstream in(p);
    std::string first;
    std::getline(in, first);
    INFO(p.string());
    if (p.filename().string().starts_with("valid_")) {
      CHECK_NOTHROW(read_morphology(p.string()));
      continue;
    }
    std::smatch match;
    REQUIRE(std::regex_search(first, match, expected));
    const std::string msg = input_error([&] { read_morphology(p.string()); });
    CHECK_THAT(msg, StartsWith(p.string() + ":" + match[1].str() + ": "));
    CHECK_THAT(msg, Contains(match[2].str()));
    ++files;
  }
  CHECK(files >= 15);
}

TEST_CASE("the two-link test robot is valid", "[morph][reader]") {
  const Morphology m = parse_morphology(morph_test::kTwoLink, "t.xml");
  CHECK(count_segments(m.root) == 2);
  CHECK(m.root.line == 4);
  CHECK(m.root.children[0].joint->line == 10);
  CHECK(m.root.children[0].geoms[0].line == 11);
  CHECK(m.motors[0].line == 16);
  CHECK(m.description.empty());
}

TEST_CASE("reader errors name the source, the line and the problem", "[morph][reader][errors]") {
  SECTION("malformed XML") {
    const std::string msg = mjcf_error(two_link_with("<geom name=\"leg_geom\"", "<geom name=\"leg_geom"));
    CHECK_THAT(msg, StartsWith("t.xml:11: malformed XML: "));
  }
  SECTION("no mujoco root") {
    CHECK_THAT(mjcf_error("<robot/>"), StartsWith("t.xml:1: the top-level element is <robot>"));
    CHECK_THAT(mjcf_error(""), StartsWith("t.xml:1: malformed XML: "));
  }
  SECTION("unknown element") {
    CHECK_THAT(mjcf_error(two_link_with("  <actuator>", "  <gadget/>\n  <actuator>")),
               StartsWith("t.xml:15: unknown element <gadget> in <mujoco>"));
  }
  SECTION("unsupported physics elements") {
    CHECK_THAT(mjcf_error(two_link_with("  <actuator>", "  <equality/>\n  <actuator>")),
               StartsWith("t.xml:15: <equality> is not supported"));
    CHECK_THAT(mjcf_error(two_link_with("<motor name", "<position name")),
               StartsWith("t.xml:16: <position> is not supported") && Contains("<motor>"));
    CHECK_THAT(mjcf_error(two_link_with("<geom name=\"leg_geom\"", "<inertial pos=\"0 0 0\" mass=\"1\"/><geom name=\"leg_geom\"")),
               StartsWith("t.xml:11: <inertial> is not supported"));
  }
  SECTION("unknown attribute") {
    CHECK_THAT(mjcf_error(two_link_with("range=\"-30 30\"", "range=\"-30 30\" springiness=\"2\"")),
               StartsWith("t.xml:10: unknown attribute 'springiness' on <joint>"));
    CHECK_THAT(mjcf_error(two_link_with("<mujoco model", "<mujoco version=\"2\" model")),
               StartsWith("t.xml:1: unknown attribute 'version' on <mujoco>"));
  }
  SECTION("refused attributes say what to do") {
    CHECK_THAT(mjcf_error(two_link_with("size=\"0.05\"", "size=\"0.05\" mass=\"2\"")),
               StartsWith("t.xml:11: attribute 'mass' on <geom> is not supported") && Contains("density"));
    CHECK_THAT(mjcf_error(two_link_with("size=\"0.05\"", "size=\"0.05\" class=\"leg\"")),
               StartsWith("t.xml:11: attribute 'class' on <geom> is not supported"));
  }
  SECTION("non-planar axis") {
    CHECK_THAT(mjcf_error(two_link_with("axis=\"0 -1 0\"", "axis=\"0 -1 0.1\"")),
               StartsWith("t.xml:10: non-planar axis \"0 -1 0.1\" on <joint 'hip'>"));
    // MuJoCo's default hinge axis is 0 0 1: not planar.
    CHECK_THAT(mjcf_error(two_link_with(" axis=\"0 -1 0\"", "")),
               StartsWith("t.xml:10: non-planar axis on <joint 'hip'>") && Contains("0 0 1"));
    CHECK_THAT(mjcf_error(two_link_with("axis=\"0 -1 0\"", "axis=\"0 0 0\"")),
               StartsWith("t.xml:10: <joint 'hip'> has a zero axis"));
  }
  SECTION("non-planar coordinate") {
    CHECK_THAT(mjcf_error(two_link_with("pos=\"0 0 0.5\"", "pos=\"0 0.3 0.5\"")),
               StartsWith("t.xml:4: non-planar coordinate: pos of <body 'torso'> has y = 0.3"));
    CHECK_THAT(mjcf_error(two_link_with("fromto=\"0 0 0 0.3 0 -0.3\"", "fromto=\"0 0 0 0.3 0.1 -0.3\"")),
               StartsWith("t.xml:11: non-planar coordinate: fromto of <geom 'leg_geom'>"));
    CHECK_THAT(mjcf_error(two_link_with("range=\"-30 30\"", "range=\"-30 30\" pos=\"0 1 0\"")),
               StartsWith("t.xml:10: non-planar coordinate: pos of <joint 'hip'>"));
  }
  SECTION("non-planar rotation") {
    CHECK_THAT(mjcf_error(two_link_with(kLegShape, "size=\"0.05 0.2\" quat=\"1 0.2 0 0\"")),
               StartsWith("t.xml:11: <geom 'leg_geom'>: non-planar rotation quat"));
    CHECK_THAT(mjcf_error(two_link_with(kLegShape, "size=\"0.05 0.2\" axisangle=\"1 0 0 30\"")),
               StartsWith("t.xml:11: <geom 'leg_geom'>: non-planar rotation axisangle"));
    CHECK_THAT(mjcf_error(two_link_with("<body name=\"leg\" pos=\"0.2 0 0\"", "<body name=\"leg\" pos=\"0.2 0 0\" axisangle=\"0 1 0 30\"")),
               StartsWith("t.xml:9: <body 'leg'> is rotated"));
  }
  SECTION("range min > max") {
    CHECK_THAT(mjcf_error(two_link_with("range=\"-30 30\"", "range=\"10 -10\"")),
               StartsWith("t.xml:10: joint 'hip' has range min 10 > max -10"));
  }
  SECTION("zero and negative sizes") {
    CHECK_THAT(mjcf_error(two_link_with("size=\"0.05\"", "size=\"0\"")),
               StartsWith("t.xml:11: geom 'leg_geom' has radius 0: sizes must be > 0"));
    CHECK_THAT(mjcf_error(two_link_with("size=\"0.2\"", "size=\"-0.2\"")),
               StartsWith("t.xml:8: geom 'torso_geom' has radius -0.2: sizes must be > 0"));
    CHECK_THAT(mjcf_error(two_link_with("fromto=\"0 0 0 0.3 0 -0.3\"", "fromto=\"0 0 0 0 0 0\"")),
               StartsWith("t.xml:11: geom 'leg_geom' is a capsule of length 0"));
    CHECK_THAT(mjcf_error(two_link_with(kLegShape, "size=\"0.05 -0.1\"")),
               StartsWith("t.xml:11: <geom 'leg_geom'> has half-length -0.1: sizes must be > 0"));
    CHECK_THAT(mjcf_error(two_link_with("type=\"sphere\" size=\"0.2\"", "type=\"box\" size=\"0.2 0 0.1\"")),
               StartsWith("t.xml:8: geom 'torso_geom' has half size y 0: sizes must be > 0"));
  }
  SECTION("motor on a missing joint, on a root joint, twice on one joint") {
    CHECK_THAT(mjcf_error(two_link_with("joint=\"hip\"", "joint=\"knee\"")),
               StartsWith("t.xml:16: motor 'hip_motor' drives joint 'knee', which does not exist"));
    CHECK_THAT(mjcf_error(two_link_with("joint=\"hip\"", "joint=\"rooty\"")),
               StartsWith("t.xml:16: motor 'hip_motor' drives the root joint 'rooty'"));
    CHECK_THAT(mjcf_error(two_link_with("  </actuator>", "    <motor joint=\"hip\"/>\n  </actuator>")),
               StartsWith("t.xml:17: joint 'hip' has two motors (the first at line 16)"));
    CHECK_THAT(mjcf_error(two_link_with(" joint=\"hip\"", "")),
               StartsWith("t.xml:16: <motor 'hip_motor'> names no joint"));
  }
  SECTION("duplicate names name both lines") {
    CHECK_THAT(mjcf_error(two_link_with("<body name=\"leg\"", "<body name=\"torso\"")),
               StartsWith("t.xml:9: duplicate body name 'torso' (first used at line 4)"));
    CHECK_THAT(mjcf_error(two_link_with("<joint name=\"hip\"", "<joint name=\"rootz\"")),
               StartsWith("t.xml:10: duplicate joint name 'rootz'"));
    CHECK_THAT(mjcf_error(two_link_with("<geom name=\"leg_geom\"", "<geom name=\"torso_geom\"")),
               StartsWith("t.xml:11: duplicate geom name 'torso_geom' (first used at line 8)"));
    const std::string two_motors = two_link_with(
        "  </actuator>", "    <motor name=\"hip_motor\" joint=\"hip\"/>\n  </actuator>");
    CHECK_THAT(mjcf_error(two_motors), StartsWith("t.xml:17: duplicate motor name 'hip_motor' (first used at line 16)"));
  }
  SECTION("too many segments") {
    MorphLimits limits;
    limits.max_segments = 1;
    const std::string msg = input_error([&] { parse_morphology(morph_test::kTwoLink, "t.xml", limits); });
    CHECK_THAT(msg, StartsWith("t.xml:9: too many body segments: more than the limit of 1"));
    CHECK_THAT(msg, Contains("morph.max_segments"));
  }
  SECTION("missing or wrong root joints") {
    CHECK_THAT(mjcf_error(two_link_with("      <joint name=\"rooty\" type=\"hinge\" axis=\"0 1 0\" limited=\"false\"/>\n", "")),
               StartsWith("t.xml:4: the root body 'torso' lacks its planar root joints (a hinge about y") &&
                   Contains("<joint name=\"rooty\" type=\"hinge\" axis=\"0 1 0\""));
    CHECK_THAT(mjcf_error(two_link_with("name=\"rootx\" type=\"slide\" axis=\"1 0 0\"", "name=\"rootx\" type=\"slide\" axis=\"0 1 0\"")),
               StartsWith("t.xml:5: root joint 'rootx' (slide, axis \"0 1 0\") is not one of the three"));
    CHECK_THAT(mjcf_error(two_link_with("axis=\"0 0 1\" limited=\"false\"", "axis=\"0 0 1\" range=\"0 2\"")),
               StartsWith("t.xml:6: root joint 'rootz' is limited"));
    CHECK_THAT(mjcf_error(two_link_with("name=\"rooty\" type=\"hinge\"", "name=\"rooty\" type=\"ball\"")),
               StartsWith("t.xml:7: <joint 'rooty'> is a ball joint, which is not planar"));
    CHECK_THAT(mjcf_error(two_link_with("<geom name=\"torso_geom\"", "<freejoint/><geom name=\"torso_geom\"")),
               StartsWith("t.xml:8: <freejoint> is a free joint, which is not planar"));
  }
  SECTION("bad numbers") {
    CHECK_THAT(mjcf_error(two_link_with("size=\"0.05\"", "size=\"0,05\"")),
               StartsWith("t.xml:11: bad number in attribute 'size' of <geom 'leg_geom'>: \"0,05\""));
    CHECK_THAT(mjcf_error(two_link_with("gear=\"100\"", "gear=\"1e999\"")),
               StartsWith("t.xml:16: bad number in attribute 'gear'"));
    CHECK_THAT(mjcf_error(two_link_with("gear=\"100\"", "gear=\"nan\"")),
               StartsWith("t.xml:16: bad number in attribute 'gear'"));
    CHECK_THAT(mjcf_error(two_link_with("fromto=\"0 0 0 0.3 0 -0.3\"", "fromto=\"0 0 0 0.3 0\"")),
               StartsWith("t.xml:11: attribute 'fromto' of <geom 'leg_geom'> needs 6 numbers, got 5"));
    CHECK_THAT(mjcf_error(two_link_with("limited=\"false\"", "limited=\"no\"")),
               StartsWith("t.xml:5: attribute 'limited' of <joint 'rootx'> must be \"true\", \"false\" or \"auto\""));
  }
  SECTION("other refusals") {
    CHECK_THAT(mjcf_error(two_link_with("type=\"hinge\" axis=\"0 -1 0\"", "type=\"slide\" axis=\"0 -1 0\"")),
               StartsWith("t.xml:10: <joint 'hip'> is a slide joint"));
    CHECK_THAT(mjcf_error(two_link_with("range=\"-30 30\"", "range=\"-30 30\" ref=\"5\"")),
               StartsWith("t.xml:10: <joint 'hip'> has ref=\"5\""));
    CHECK_THAT(mjcf_error(two_link_with("range=\"-30 30\"", "limited=\"true\"")),
               StartsWith("t.xml:10: <joint 'hip'> is limited but has no range"));
    CHECK_THAT(mjcf_error(two_link_with("  <worldbody>", "  <worldbody>\n    <geom type=\"box\" size=\"1 1 1\"/>")),
               StartsWith("t.xml:4: <geom> stands in <worldbody> outside any body"));
    CHECK_THAT(mjcf_error(two_link_with("type=\"sphere\"", "type=\"cylinder\"")),
               StartsWith("t.xml:8: <geom 'torso_geom'> has type \"cylinder\", which erl2d does not support"));
    CHECK_THAT(mjcf_error(two_link_with("type=\"sphere\" size=\"0.2\"", "type=\"sphere\" size=\"0.2\" fromto=\"0 0 0 1 0 0\"")),
               StartsWith("t.xml:8: <geom 'torso_geom'> has fromto, which erl2d reads on capsules only"));
    CHECK_THAT(mjcf_error(two_link_with("<compiler angle=\"degree\"/>", "<compiler angle=\"degree\" coordinate=\"global\"/>")),
               StartsWith("t.xml:2: coordinate=\"global\" is not supported"));
    CHECK_THAT(mjcf_error(two_link_with("ctrlrange=\"-1 1\"", "ctrlrange=\"0 1\"")),
               StartsWith("t.xml:16: <motor 'hip_motor'> has the asymmetric ctrlrange \"0 1\""));
    CHECK_THAT(mjcf_error(two_link_with("<geom name=\"leg_geom\" type=\"capsule\" size=\"0.05\" fromto=\"0 0 0 0.3 0 -0.3\"/>", "")),
               StartsWith("t.xml:9: body 'leg' has no geom"));
    CHECK_THAT(mjcf_error(two_link_with("<body name=\"leg\" ", "<body ")),
               StartsWith("t.xml:9: <body> has no name"));
    CHECK_THAT(mjcf_error(two_link_with("  <worldbody>", "  <default>\n    <default class=\"a\"/>\n  </default>\n  <worldbody>")),
               StartsWith("t.xml:4: nested <default class=...> is not supported"));
    CHECK_THAT(mjcf_error(two_link_with("<body name=\"torso\"", "<body childclass=\"a\" name=\"torso\"")),
               StartsWith("t.xml:4: attribute 'childclass' on <body> is not supported"));
    CHECK_THAT(mjcf_error(std::string(morph_test::kTwoLink) + "<mujoco/>"),
               StartsWith("t.xml:19: a second top-level element <mujoco>"));
  }
}

TEST_CASE("reader follows MuJoCo's defaults and conventions", "[morph][reader]") {
  SECTION("top-level <default> supplies attributes; the element's own value wins") {
    const std::string xml = two_link_with(
        "  <worldbody>",
        "  <default>\n    <geom type=\"capsule\" density=\"500\" friction=\"0.7 0.1 0.1\"/>\n"
        "    <joint limited=\"true\" range=\"-10 10\" damping=\"3\"/>\n    <motor gear=\"42\" ctrlrange=\"-2 2\"/>\n"
        "  </default>\n  <worldbody>");
    std::vector<std::string> warnings;
    const Morphology m = parse_morphology(xml, "t.xml", {}, &warnings);
    CHECK(m.root.geoms[0].type == GeomType::kSphere);  // own type
    CHECK(m.root.geoms[0].density == 500);
    CHECK(m.root.geoms[0].friction == 0.7);
    const Joint& hip = *m.root.children[0].joint;
    CHECK(hip.range_lo == -30);  // own range
    CHECK(hip.limited);
    CHECK(m.motors[0].gear == 100);
    CHECK(m.motors[0].ctrl_max == 1);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], StartsWith("t.xml:5: attribute 'damping' (on <joint>) is accepted but ignored"));
  }
  SECTION("MuJoCo's default geom type is sphere, default gear 1, limited=auto follows range") {
    const std::string xml = two_link_with(" type=\"sphere\"", "");
    const std::string xml2 = two_link_with(" gear=\"100\"", "");
    CHECK(parse_morphology(xml, "t.xml").root.geoms[0].type == GeomType::kSphere);
    CHECK(parse_morphology(xml2, "t.xml").motors[0].gear == 1);
    CHECK(parse_morphology(morph_test::kTwoLink, "t.xml").root.children[0].joint->limited);
    const Morphology unlimited = parse_morphology(two_link_with(" range=\"-30 30\"", ""), "t.xml");
    CHECK_FALSE(unlimited.root.children[0].joint->limited);
    const Morphology off = parse_morphology(two_link_with("range=\"-30 30\"", "range=\"-30 30\" limited=\"false\""), "t.xml");
    CHECK_FALSE(off.root.children[0].joint->limited);
  }
  SECTION("capsule from pos + size + rotation about y, in degrees") {
    // axisangle "0 1 0 90": local +z turns to +x; quat for -90 deg about y turns it to -x.
    const Morphology a = parse_morphology(
        two_link_with(kLegShape, "size=\"0.05 0.2\" pos=\"0.1 0 -0.1\" axisangle=\"0 1 0 90\""), "t.xml");
    const Geom& g = a.root.children[0].geoms[0];
    CHECK(g.from.x == Approx(-0.1));
    CHECK(g.to.x == Approx(0.3));
    CHECK(g.from.z == Approx(-0.1));
    CHECK(g.to.z == Approx(-0.1));
    CHECK(g.radius == 0.05);
    const Morphology b = parse_morphology(
        two_link_with(kLegShape, "size=\"0.05 0.2\" axisangle=\"0 -1 0 90\""), "t.xml");
    CHECK(b.root.children[0].geoms[0].to.x == Approx(-0.2));
    const Morphology c = parse_morphology(
        two_link_with(kLegShape, "size=\"0.05 0.2\" zaxis=\"1 0 0\""), "t.xml");
    CHECK(c.root.children[0].geoms[0].to == Vec2{0.2, 0});
    const Morphology d = parse_morphology(two_link_with(kLegShape, "size=\"0.05 0.2\""), "t.xml");
    CHECK(d.root.children[0].geoms[0].from == Vec2{0, -0.2});
    CHECK(d.root.children[0].geoms[0].to == Vec2{0, 0.2});
  }
  SECTION("box with a rotation about y keeps its angle in the file's unit") {
    const Morphology m = parse_morphology(
        two_link_with("type=\"sphere\" size=\"0.2\"", "type=\"box\" size=\"0.2 0.1 0.05\" pos=\"0 0 0.1\" axisangle=\"0 -1 0 30\""), "t.xml");
    const Geom& g = m.root.geoms[0];
    CHECK(g.type == GeomType::kBox);
    CHECK(g.half_x == 0.2);
    CHECK(g.half_y == 0.1);
    CHECK(g.half_z == 0.05);
    CHECK(g.pos == Vec2{0, 0.1});
    CHECK(g.angle == -30);
    const Morphology q = parse_morphology(
        two_link_with("type=\"sphere\" size=\"0.2\"", "type=\"box\" size=\"0.2 0.1 0.05\" quat=\"0.9659258262890683 0 0.25881904510252074 0\""), "t.xml");
    CHECK(q.root.geoms[0].angle == Approx(30));
  }
  SECTION("cosmetic parts are skipped; the floor, solver details and sensors too") {
    const std::string xml = two_link_with(
        "  <worldbody>",
        "  <option timestep=\"0.01\"><flag contact=\"disable\"/></option>\n  <visual><map znear=\"0.1\"/></visual>\n"
        "  <asset><texture name=\"t\" builtin=\"flat\"/></asset>\n  <sensor><jointpos joint=\"hip\"/></sensor>\n"
        "  <contact><exclude body1=\"torso\" body2=\"leg\"/></contact>\n"
        "  <worldbody>\n    <light pos=\"0 0 3\"/>\n    <geom name=\"floor\" type=\"plane\" size=\"10 10 1\"/>");
    std::vector<std::string> warnings;
    const Morphology m = parse_morphology(xml, "t.xml", {}, &warnings);
    CHECK(count_segments(m.root) == 2);
    REQUIRE(warnings.size() == 3);
    CHECK_THAT(warnings[0], StartsWith("t.xml:3: attribute 'timestep' (on <option>)"));
    CHECK_THAT(warnings[1], StartsWith("t.xml:3: <flag> in <option> is accepted but ignored"));
    CHECK_THAT(warnings[2], StartsWith("t.xml:10: the plane <geom 'floor'> in <worldbody> is ignored"));
  }
  SECTION("radian models and settotalmass") {
    const Morphology m = parse_morphology(
        two_link_with("<compiler angle=\"degree\"/>", "<compiler angle=\"radian\" settotalmass=\"12.5\"/>"), "t.xml");
    CHECK_FALSE(m.degrees);
    CHECK(m.total_mass == 12.5);
    CHECK(to_radians(m, m.root.children[0].joint->range_hi) == 30);
  }
  SECTION("description: the comment before <mujoco>, trimmed") {
    const Morphology m = parse_morphology("<!--  \n  two links\n  of text \n\n-->\n<!-- not this -->\n" +
                                              std::string(morph_test::kTwoLink), "t.xml");
    CHECK(m.description == "two links\n  of text");
  }
  SECTION("numbers: locale-independent, leading '+' and exponents accepted") {
    const Morphology m = parse_morphology(two_link_with("pos=\"0 0 0.5\"", "pos=\"+1.5e-1 0 5E-1\""), "t.xml");
    CHECK(m.root.pos == Vec2{0.15, 0.5});
  }
}

TEST_CASE("read_morphology checks the file before parsing it", "[morph][reader][file]") {
  const std::string missing = morph_test::source_path("tests/data/morph/no_such_file.xml");
  CHECK(input_error([&] { read_morphology(missing); }) == missing + ": no such morphology file");
  const std::string dir = morph_test::source_path("tests/data/morph");
  CHECK_THAT(input_error([&] { read_morphology(dir); }), StartsWith(dir + ": not a regular file"));
  MorphLimits small;
  small.max_file_bytes = 100;
  const std::string big = morph_test::antwalker_path();
  CHECK_THAT(input_error([&] { read_morphology(big, small); }),
             StartsWith(big + ": the file is ") && Contains("more than the limit of 100 bytes") && Contains("morph.max_file_bytes"));
}
