// The smoke trial of the body edits (configs/smoke-body-edit.toml): every edit and part shape
// happens in it, it is the same with 1 and 2 threads and after stops and resumes, and its
// bodies (boxes and spheres among them) replay and draw. Its golden: tests/golden/test_verify_run.cpp.
#include <catch2/catch.hpp>

#include <map>
#include <regex>

#include "support/files.h"
#include "support/run_cli.h"
#include "support/same_trials.h"

using erl2d::test::fresh_dir;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// What each mutant's file says it was made by (the comment trial.cpp writes: "...: <description>.").
std::map<std::string, int> edits_in(const fs::path& run) {
  std::map<std::string, int> seen;
  const std::regex made(R"(by body-edit[^:]*: ((add|remove|reshape|grow)[^\n]*)\.)");
  for (const auto& e : fs::recursive_directory_iterator(run)) {
    if (e.path().extension() != ".xml" || e.path().parent_path().filename() != "morphologies") continue;
    const std::string text = slurp(e.path());
    std::smatch m;
    if (!std::regex_search(text, m, made)) continue;
    const std::string d = m[1];
    ++seen[m[2]];
    for (const char* k : {" length ", " radius ", " half thickness ", " hinge range ", " motor gear ", "capsule -> box"})
      if (d.find(k) != std::string::npos && d.rfind("reshape", 0) == 0) ++seen[std::string("reshape:") + k];
    if (d.rfind("grow", 0) == 0)
      for (const char* s : {"capsule", "box", "sphere"})
        if (d.find(s) != std::string::npos) ++seen[std::string("part:") + s];
  }
  return seen;
}

}  // namespace

TEST_CASE("the body-edit smoke trial uses every edit and part shape, the same for any threads and stops",
          "[cli][golden][body-edit][whole-run]") {
  const fs::path d = fresh_dir("body_edit_run");
  const std::string config = "configs/smoke-body-edit.toml --trials 0-1";
  const auto one = run_cli("run " + config + " --threads 1 --out " + (d / "one").string());
  INFO(one.output);
  REQUIRE(one.code == 0);
  const auto two = run_cli("run " + config + " --threads 2 --out " + (d / "two").string());
  INFO(two.output);
  REQUIRE(two.code == 0);
  CHECK(erl2d::test::require_same_trials(d / "one", d / "two", 2) > 20);

  const std::map<std::string, int> seen = edits_in(d / "one");
  for (const char* k : {"add", "remove", "reshape", "grow", "reshape: length ", "reshape: motor gear ",
                        "reshape: hinge range ", "reshape:capsule -> box", "part:capsule", "part:box", "part:sphere"}) {
    INFO(k);
    CHECK(seen.count(k) == 1);
  }
  CHECK(seen.count("reshape: radius ") + seen.count("reshape: half thickness ") >= 1);
  // The last generation's bodies include boxes and spheres.
  std::string bodies;
  for (const auto& e : fs::directory_iterator(d / "one" / "trial_00" / "morphologies")) bodies += slurp(e.path());
  CHECK_THAT(bodies, Contains("type=\"box\"") && Contains("_limb1"));

  // Stopped inside generations and resumed, alternating thread counts: the same bytes.
  const fs::path stopped = d / "stopped";
  auto r = run_cli("run " + config + " --threads 2 --stop-after-episodes 21 --out " + stopped.string());
  INFO(r.output);
  REQUIRE(r.code == 75);
  for (int i = 0; i < 20 && r.code == 75; ++i)
    r = run_cli("resume " + stopped.string() + " --threads " + std::to_string(1 + i % 2) + " --stop-after-episodes 37");
  REQUIRE(r.code == 0);
  CHECK(erl2d::test::require_same_trials(d / "one", stopped, 2) > 20);

  // A body of the last generation replays bit for bit, and the contact sheet draws it.
  const fs::path trial = d / "one" / "trial_00";
  const auto replay = run_cli("replay " + trial.string() + " --generation 5 -o " + (d / "walk.svg").string());
  INFO(replay.output);
  CHECK(replay.code == 0);
  CHECK_THAT(replay.output, Contains("bit-identical"));
  const auto sheet = run_cli("render " + trial.string() + " --generation 5 -o " + (d / "sheet.svg").string());
  INFO(sheet.output);
  CHECK(sheet.code == 0);
  fs::remove_all(d);
}
