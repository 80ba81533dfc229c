// The course kit's commands: mutate, replay, render of a generation, grade.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_cli.h"
#include "support/files.h"

using erl2d::test::slurp;
using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

using erl2d::test::count;

namespace {


}  // namespace

TEST_CASE("mutate applies one mutation with a seed, deterministically, and says what it did", "[cli][course][mutate]") {
  const fs::path d = fresh_dir("mutate");
  const auto a = run_cli("mutate morphologies/antwalker.xml --seed 7 -o " + (d / "a.xml").string());
  INFO(a.output);
  REQUIRE(a.code == 0);
  CHECK_THAT(a.output, Contains("add-remove-segment: ") && Contains("parent ") && Contains("child "));
  const auto b = run_cli("mutate morphologies/antwalker.xml --seed 7 -o " + (d / "b.xml").string());
  CHECK(slurp(d / "a.xml").find("erl2d mutate: ") != std::string::npos);
  CHECK(run_cli("check " + (d / "a.xml").string()).code == 0);
  // Same seed, same child (the comment names the output file, so compare the printed hashes).
  CHECK(a.output.substr(a.output.find("child")).substr(a.output.substr(a.output.find("child")).find("hash")) ==
        b.output.substr(b.output.find("child")).substr(b.output.substr(b.output.find("child")).find("hash")));
  const auto m = run_cli("mutate morphologies/antwalker.xml --seed 0x10 --mutation motor-strength -o " +
                         (d / "m.xml").string());
  INFO(m.output);
  CHECK(m.code == 0);
  CHECK_THAT(m.output, Contains("motor-strength: motor ") && Contains(" gear "));
  CHECK(run_cli("mutate morphologies/antwalker.xml --seed 1 --mutation crossover -o " + (d / "x.xml").string()).code == 2);
  CHECK(run_cli("mutate morphologies/antwalker.xml --seed -1 -o " + (d / "x.xml").string()).code == 2);
}

TEST_CASE("replay recomputes an episode bit for bit from the snapshot, render draws a generation",
          "[cli][course][replay]") {
  const fs::path d = fresh_dir("replay");
  const auto run = run_cli("run configs/smoke.toml --trials 0 --threads 2 --stop-after 2 --out " + d.string());
  INFO(run.output);
  REQUIRE(run.code == 75);  // two of three generations: stopped, resumable
  const fs::path trial = d / "trial_00";
  // snapshot.prev.bin is the start of generation 1: every individual of generation 1 replays.
  for (const char* who : {"", " --individual 1", " --individual 5"}) {
    const auto r = run_cli("replay " + trial.string() + " --generation 1" + who + " -o " + (d / "ep.svg").string());
    INFO(r.output);
    CHECK(r.code == 0);
    CHECK_THAT(r.output, Contains("bit-identical"));
    const std::string svg = slurp(d / "ep.svg");
    CHECK(svg.rfind("<svg", 0) == 0);
    CHECK(count(svg, "<animateTransform") >= 3);
    CHECK_THAT(svg, Contains("equal to generations.csv bit for bit"));
  }
  const auto none = run_cli("replay " + trial.string() + " --generation 0 -o " + (d / "ep0.svg").string());
  CHECK(none.code == 2);
  CHECK_THAT(none.output, Contains("no snapshot of the start of generation 0") && Contains("keep = \"all\""));
  CHECK(run_cli("replay " + trial.string() + " --generation 1 --individual 99 -o " + (d / "x.svg").string()).code == 2);

  const auto sheet = run_cli("render " + d.string() + " --generation 1 -o " + (d / "sheet.svg").string());
  INFO(sheet.output);
  CHECK(sheet.code == 0);
  const std::string svg = slurp(d / "sheet.svg");
  CHECK(count(svg, "fitness ") == 4);  // smoke: 4 individuals
  CHECK_THAT(svg, Contains("(best)"));
  CHECK(run_cli("render " + d.string() + " -o " + (d / "x.svg").string()).code == 2);
}

TEST_CASE("grade passes a trial against its own golden and names the first difference", "[cli][course][grade]") {
  const fs::path d = fresh_dir("grade");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0 --threads 2 --out " + d.string()).code == 0);
  const fs::path trial = d / "trial_00", golden = d / "golden.csv";
  REQUIRE(run_cli("grade " + trial.string() + " --write-golden " + golden.string() + " --note test").code == 0);
  const std::string text = slurp(golden);
  CHECK(text.rfind("# test\n# config_hash ", 0) == 0);
  CHECK_THAT(text, Contains(",fitness,fitness_hex,last_return,last_return_hex,"));
  const auto pass = run_cli("grade " + trial.string() + " --golden " + golden.string());
  INFO(pass.output);
  CHECK(pass.code == 0);
  CHECK_THAT(pass.output, Contains("PASS: generations 0-2 (12 rows)"));
  // Change the parent of the 3rd individual of generation 1 in the golden.
  std::istringstream in(text);
  std::string line, edited;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == 3 + 4 + 2) {  // 2 comments + header, generation 0, then the 3rd row
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
      line = line.substr(0, c2 + 1) + "77" + line.substr(c3);
    }
    edited += line + "\n";
  }
  std::ofstream(golden, std::ios::binary) << edited;
  const auto fail = run_cli("grade " + trial.string() + " --golden " + golden.string());
  INFO(fail.output);
  CHECK(fail.code == 1);
  CHECK_THAT(fail.output, Contains("first difference in generation 1, at the 3rd individual") &&
                              Contains("parent id: your run ") && Contains("the golden 77") &&
                              Contains("Generation 0 matches"));
  CHECK(run_cli("grade " + trial.string() + " --golden " + golden.string() + " --generations 1").code == 0);
  CHECK(run_cli("grade " + trial.string() + " --golden " + (d / "missing.csv").string()).code == 2);
  CHECK(run_cli("grade " + d.string() + " --golden " + golden.string()).code == 2);  // a run folder, not one trial
}
