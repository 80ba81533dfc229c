#include <catch2/catch.hpp>

#include <limits>

#include "morph/mjcf_reader.h"
#include "morph/validate.h"
#include "morph_test_support.h"

using namespace erl2d::morph;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using morph_test::input_error;

namespace {

// A valid two-body tree as code (not a file) would build it: every line 0, no source.
Morphology tree() {
  Morphology m;
  m.root.name = "torso";
  Geom ball;
  ball.type = GeomType::kSphere;
  ball.name = "torso_geom";
  ball.radius = 0.2;
  m.root.geoms.push_back(ball);
  Body leg;
  leg.name = "leg";
  leg.pos = {0.2, 0};
  Joint hip;
  hip.name = "hip";
  leg.joint = hip;
  Geom stick;
  stick.name = "leg_geom";
  stick.to = {0.3, -0.3};
  leg.geoms.push_back(stick);
  m.root.children.push_back(leg);
  Motor mo;
  mo.name = "hip_motor";
  mo.joint = "hip";
  m.motors.push_back(mo);
  return m;
}

Body& leg(Morphology& m) { return m.root.children[0]; }

std::string validation_error(const Morphology& m, const MorphLimits& limits = {}) {
  return input_error([&] { validate(m, limits); });
}

}  // namespace

TEST_CASE("a well-formed tree passes", "[morph][validate]") {
  CHECK(validation_error(tree()).empty());
}

TEST_CASE("validate names the source and line when the tree has them", "[morph][validate]") {
  Morphology m = tree();
  leg(m).geoms[0].radius = 0;
  CHECK(validation_error(m) == "morphology: geom 'leg_geom' has radius 0: sizes must be > 0");
  m.source = "robot.xml";
  leg(m).geoms[0].line = 12;
  CHECK(validation_error(m) == "robot.xml:12: geom 'leg_geom' has radius 0: sizes must be > 0");
}

TEST_CASE("validate refuses bad sizes", "[morph][validate]") {
  Morphology m = tree();
  SECTION("zero radius") {
    m.root.geoms[0].radius = 0;
    CHECK_THAT(validation_error(m), Contains("geom 'torso_geom' has radius 0: sizes must be > 0"));
  }
  SECTION("negative radius, unnamed geom") {
    leg(m).geoms[0].name.clear();
    leg(m).geoms[0].radius = -0.1;
    CHECK_THAT(validation_error(m), Contains("a geom of body 'leg' has radius -0.1: sizes must be > 0"));
  }
  SECTION("zero-length capsule") {
    leg(m).geoms[0].to = leg(m).geoms[0].from;
    CHECK_THAT(validation_error(m), Contains("is a capsule of length 0"));
  }
  SECTION("box half sizes") {
    Geom& g = m.root.geoms[0];
    g.type = GeomType::kBox;
    g.half_x = 0.1;
    g.half_y = 0.1;
    g.half_z = -0.1;
    CHECK_THAT(validation_error(m), Contains("has half size z -0.1: sizes must be > 0"));
    g.half_z = 0.1;
    CHECK(validation_error(m).empty());
  }
  SECTION("density and friction") {
    leg(m).geoms[0].density = 0;
    CHECK_THAT(validation_error(m), Contains("has density 0: it must be > 0"));
    leg(m).geoms[0].density = 1000;
    leg(m).geoms[0].friction = -1;
    CHECK_THAT(validation_error(m), Contains("has friction -1: it must be >= 0"));
  }
}

TEST_CASE("validate refuses an inverted joint range", "[morph][validate]") {
  Morphology m = tree();
  leg(m).joint->range_lo = 40;
  leg(m).joint->line = 7;
  CHECK(validation_error(m) == "morphology:7: joint 'hip' has range min 40 > max 30: swap the two numbers");
  leg(m).joint->limited = false;  // even an unused range must make sense
  CHECK_THAT(validation_error(m), Contains("range min 40 > max 30"));
}

TEST_CASE("validate refuses non-finite numbers", "[morph][validate]") {
  Morphology m = tree();
  leg(m).pos.z = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(validation_error(m), Contains("body 'leg' pos z is not a finite number"));
  m = tree();
  m.motors[0].gear = std::numeric_limits<double>::infinity();
  CHECK_THAT(validation_error(m), Contains("motor 'hip_motor' gear is not a finite number"));
}

TEST_CASE("validate requires unique names", "[morph][validate]") {
  Morphology m = tree();
  SECTION("bodies, naming both lines") {
    leg(m).name = "torso";
    m.root.line = 4;
    leg(m).line = 9;
    CHECK(validation_error(m) == "morphology:9: duplicate body name 'torso' (first used at line 4): body names must be unique");
  }
  SECTION("joints, the root joints included") {
    leg(m).joint->name = "rooty";
    m.motors[0].joint = "rooty";
    CHECK_THAT(validation_error(m), Contains("duplicate joint name 'rooty'"));
  }
  SECTION("geoms") {
    leg(m).geoms[0].name = "torso_geom";
    CHECK_THAT(validation_error(m), Contains("duplicate geom name 'torso_geom'"));
  }
  SECTION("motors") {
    Body second = leg(m);
    second.name = "leg2";
    second.joint->name = "hip2";
    second.geoms[0].name = "leg2_geom";
    m.root.children.push_back(second);
    Motor mo = m.motors[0];
    mo.joint = "hip2";
    m.motors.push_back(mo);
    CHECK_THAT(validation_error(m), Contains("duplicate motor name 'hip_motor'"));
  }
  SECTION("missing names") {
    leg(m).name.clear();
    CHECK_THAT(validation_error(m), Contains("a body has no name"));
  }
}

TEST_CASE("validate checks what motors drive", "[morph][validate]") {
  Morphology m = tree();
  SECTION("a missing joint") {
    m.motors[0].joint = "knee";
    CHECK_THAT(validation_error(m), Contains("motor 'hip_motor' drives joint 'knee', which does not exist"));
  }
  SECTION("a root joint") {
    m.motors[0].joint = "rootz";
    CHECK_THAT(validation_error(m), Contains("drives the root joint 'rootz': root joints are passive"));
  }
  SECTION("one joint twice") {
    Motor again;
    again.joint = "hip";
    again.line = 20;
    m.motors[0].line = 19;
    m.motors.push_back(again);
    CHECK(validation_error(m) == "morphology:20: joint 'hip' has two motors (the first at line 19): a hinge takes at most one motor; remove one");
  }
  SECTION("gear and control bound") {
    m.motors[0].gear = 0;
    CHECK_THAT(validation_error(m), Contains("has gear 0: it must be > 0"));
    m.motors[0].gear = 10;
    m.motors[0].ctrl_max = 0;
    CHECK_THAT(validation_error(m), Contains("has ctrlrange \"-0 0\": the bound must be > 0"));
  }
}

TEST_CASE("validate enforces the segment cap", "[morph][validate]") {
  Morphology m = tree();
  MorphLimits limits;
  limits.max_segments = 2;
  CHECK(validation_error(m, limits).empty());
  limits.max_segments = 1;
  leg(m).line = 9;
  const std::string msg = validation_error(m, limits);
  CHECK_THAT(msg, StartsWith("morphology:9: too many body segments: more than the limit of 1"));
  CHECK_THAT(msg, Contains("morph.max_segments"));
}

TEST_CASE("validate requires a geom on every body and no hinge on the root", "[morph][validate]") {
  Morphology m = tree();
  leg(m).geoms.clear();
  CHECK_THAT(validation_error(m), Contains("body 'leg' has no geom"));
  m = tree();
  Joint j;
  j.name = "bad";
  m.root.joint = j;
  CHECK_THAT(validation_error(m), Contains("the root body 'torso' cannot have a hinge"));
}

TEST_CASE("validate refuses a description an XML comment cannot hold", "[morph][validate]") {
  Morphology m = tree();
  m.description = "a -- b";
  CHECK_THAT(validation_error(m), Contains("the description contains '--'"));
  m.description = "-starts and ends with-";  // fine: the writer puts newlines around it
  CHECK(validation_error(m).empty());
}

TEST_CASE("read and validate agree on a file's tree", "[morph][validate]") {
  // parse_morphology validates before returning, so a parsed tree always passes again.
  const Morphology m = read_morphology(morph_test::antwalker_path());
  CHECK_NOTHROW(validate(m, {}));
  MorphLimits limits;
  limits.max_segments = 12;
  CHECK_THAT(input_error([&] { validate(m, limits); }),
             StartsWith(morph_test::antwalker_path() + ":") && Contains("more than the limit of 12"));
}
