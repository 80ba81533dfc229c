// Boxes and spheres as segments end to end (tests/data/bodies/parts.xml: a box torso, box and
// sphere segments beside capsules): read, written back byte-stable, validated, `erl2d check`,
// simulated (the same hash twice), rendered, and mutated by the shape operators.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <fstream>

#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/validate.h"
#include "support/files.h"
#include "support/run_cli.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
const std::string kParts = std::string(ERL2D_SOURCE_DIR) + "/tests/data/bodies/parts.xml";
}

TEST_CASE("a body of boxes and spheres reads, writes back byte-stable and validates", "[cli][morph][parts]") {
  const erl2d::morph::Morphology m = erl2d::morph::read_morphology(kParts);
  CHECK_NOTHROW(erl2d::morph::validate(m, {}));
  const std::string text = erl2d::morph::write_morphology(m);
  CHECK_THAT(text, Contains("type=\"box\"") && Contains("type=\"sphere\"") && Contains("axisangle=\"0 1 0 10\""));
  const erl2d::morph::Morphology back = erl2d::morph::parse_morphology(text, "parts.written.xml");
  CHECK(erl2d::morph::write_morphology(back) == text);
  CHECK(erl2d::morph::morphology_hash(back) == erl2d::morph::morphology_hash(m));
}

TEST_CASE("a body of boxes and spheres checks, simulates and renders", "[cli][parts][pictures]") {
  const fs::path d = fresh_dir("parts");
  const auto check = run_cli("check " + kParts);
  INFO(check.output);
  CHECK(check.code == 0);
  CHECK_THAT(check.output, Contains("6 segments in 6 links, 5 hinges, 5 motors"));
  const std::string sim = "simulate " + kParts + " --steps 600 --actions sine --seed 2 --json";
  const auto a = run_cli(sim), b = run_cli(sim);
  INFO(a.output);
  REQUIRE(a.code == 0);
  CHECK(a.output == b.output);
  const auto render = run_cli("render " + kParts + " -o " + (d / "parts.svg").string());
  INFO(render.output);
  REQUIRE(render.code == 0);
  const std::string svg = slurp(d / "parts.svg");
  CHECK_THAT(svg, Contains("<polygon") && Contains("<circle"));
  // Each shape operator mutates it; the mutant checks too.
  const fs::path config = d / "shapes.toml";
  std::ofstream(config) << "[mutation]\npart_box_weight = 1\npart_sphere_weight = 1\nreshape_box_weight = 1\n";
  for (const char* op : {"reshape", "grow-limb", "body-edit"}) {
    for (int seed = 0; seed < 4; ++seed) {
      const fs::path out = d / fmt::format("{}_{}.xml", op, seed);
      const auto r = run_cli(fmt::format("mutate {} --seed {} --mutation {} --config {} -o {}", kParts, seed, op,
                                         config.string(), out.string()));
      INFO(r.output);
      REQUIRE(r.code == 0);
      CHECK_THAT(r.output, Contains(std::string(op) + ": "));
      const auto c = run_cli("check " + out.string());
      INFO(c.output);
      CHECK(c.code == 0);
    }
  }
  fs::remove_all(d);
}
