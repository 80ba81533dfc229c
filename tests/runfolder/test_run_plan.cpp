// The run folder's plan (runfolder/run_plan.h): its text reads back to the same plan; bad plans are
// refused naming the file, the line and what is wrong; runs of other trials of the same config
// add up, another config is refused unless replaced.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "exp/config.h"
#include "exp/seed_list.h"
#include "runfolder/run_plan.h"
#include "support/files.h"
#include "support/configs.h"

namespace fs = std::filesystem;
using namespace erl2d;
using Catch::Matchers::Contains;
using erl2d::test::fresh_dir;
using erl2d::test::slurp;

namespace {

using erl2d::test::kSmokeConfig;

runfolder::RunPlan smoke_plan(const std::vector<int>& trials) {
  const exp::Config c = exp::load_config(kSmokeConfig);
  return runfolder::make_run_plan(kSmokeConfig, exp::config_hash(c), config_name(c.experiment.method),
                                  c.experiment.generations, trials, exp::read_seed_list(c.experiment.seeds_path()));
}

// The message parse_run_plan gives for `text`.
std::string refusal(const std::string& text) {
  try {
    runfolder::parse_run_plan(text, "RUN/run.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kGood = R"({"format": "erl2d run plan", "version": 1, "config": "/c.toml",
"config_hash": "0123456789abcdef", "trials": [{"trial": 0, "seed": "00000000000000ff"}, {"trial": 2, "seed": "00000000000000aa"}]})";

}  // namespace

TEST_CASE("a run plan's text reads back to the same plan", "[runfolder][run_plan]") {
  const runfolder::RunPlan p = smoke_plan({2, 0, 1});
  REQUIRE(p.trials.size() == 3);
  CHECK(p.trials[0].trial == 0);  // sorted
  CHECK(p.trials[2].trial == 2);
  CHECK(fs::path(p.config).is_absolute());
  CHECK(p.method == "erl");
  CHECK(p.generations == 3);
  const std::string text = runfolder::run_plan_text(p);
  CHECK_THAT(text, Contains("\"format\": \"erl2d run plan\""));
  CHECK_THAT(text, Contains("{\"trial\": 1, \"seed\": \""));
  const runfolder::RunPlan q = runfolder::parse_run_plan(text, "run.json");
  CHECK(q.config == p.config);
  CHECK(q.config_hash == p.config_hash);
  REQUIRE(q.trials.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(q.trials[i].trial == p.trials[i].trial);
    CHECK(q.trials[i].seed == p.trials[i].seed);
  }
  CHECK(runfolder::run_plan_text(q) == text);
  CHECK(refusal(kGood) == "accepted");
}

TEST_CASE("a bad run plan is refused naming the file, the line and what is wrong", "[runfolder][run_plan]") {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kGood;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  CHECK_THAT(refusal("[1, 2]"), Contains("RUN/run.json:1: a run plan is one JSON object, not array"));
  CHECK_THAT(refusal("{\"format\": \"erl2d run plan\""), Contains("RUN/run.json:1: malformed JSON"));
  CHECK_THAT(refusal(with("erl2d run plan", "a manifest")), Contains("format \"a manifest\" is not \"erl2d run plan\""));
  CHECK_THAT(refusal(with("\"version\": 1", "\"version\": 2")), Contains("written by a newer erl2d (version 2"));
  CHECK_THAT(refusal(with("\"config\": \"/c.toml\",", "")), Contains("missing key \"config\""));
  CHECK_THAT(refusal(with("0123456789abcdef", "0123")), Contains("RUN/run.json:2: key \"config_hash\" must be 16 hex digits"));
  CHECK_THAT(refusal(with("\"trial\": 2", "\"trial\": 0")), Contains("RUN/run.json:2: trial 0 is listed twice"));
  CHECK_THAT(refusal(with("\"trial\": 2", "\"trial\": -1")), Contains("key \"trial\" must be an integer >= 0, not -1"));
  CHECK_THAT(refusal(with("\"trial\": 2", "\"trial\": 1.5")), Contains("key \"trial\" must be an integer, not 1.5"));
  CHECK_THAT(refusal(with("\"seed\": \"00000000000000aa\"", "\"seed\": 170")), Contains("key \"seed\" must be a string"));
  CHECK_THAT(refusal(with("{\"trial\": 0, \"seed\": \"00000000000000ff\"}, ", "7, ")), Contains("a planned trial is an object"));
  CHECK_THAT(refusal(R"({"format": "erl2d run plan", "version": 1, "config": "/c.toml", "config_hash": "0123456789abcdef", "trials": []})"),
             Contains("key \"trials\" lists no trial"));
}

TEST_CASE("record_run_plan adds the trials of one config and refuses another's folder", "[runfolder][run_plan]") {
  const fs::path dir = fresh_dir("run_plan_record");
  const std::string run = (dir / "run").string();
  runfolder::record_run_plan(run, smoke_plan({0, 2}), false);
  const runfolder::RunPlan merged = runfolder::record_run_plan(run, smoke_plan({1, 2}), false);
  REQUIRE(merged.trials.size() == 3);
  CHECK(runfolder::read_run_plan(run).trials.size() == 3);
  CHECK(runfolder::read_run_plan(run).trials[1].trial == 1);

  runfolder::RunPlan other = smoke_plan({0});
  other.config_hash ^= 1;  // another config
  other.config = "/elsewhere/other.toml";
  CHECK_THROWS_WITH(runfolder::record_run_plan(run, other, false),
                    Contains("run.json: the run was planned with ") && Contains("not /elsewhere/other.toml") &&
                        Contains("--force"));
  CHECK(runfolder::read_run_plan(run).trials.size() == 3);  // untouched
  CHECK(runfolder::record_run_plan(run, other, true).trials.size() == 1);
  CHECK(runfolder::read_run_plan(run).config == "/elsewhere/other.toml");

  std::ofstream(dir / "run" / "run.json") << "{\"format\": 3}";
  CHECK_THROWS_WITH(runfolder::record_run_plan(run, smoke_plan({0}), false), Contains("run.json:1: key \"format\" must be a string"));
  fs::remove_all(dir);
}
