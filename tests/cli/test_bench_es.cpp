// erl2d bench es: the OpenAI-ES learner's figures (no speed is asserted: these machines are
// noisy), the PyTorch anchor skipped with its reason when asked or absent, and the JSON a script
// reads.
#include <catch2/catch.hpp>

#include <string>

#include "core/json.h"
#include "support/run_cli.h"

using erl2d::test::run_cli;
using Catch::Matchers::Contains;

TEST_CASE("erl2d bench es --json prints the ES learner's figures", "[cli][bench][es]") {
  const auto r = run_cli("bench es --json --no-torch --repetitions 1");
  INFO(r.output);
  REQUIRE(r.code == 0);
  const erl2d::Json j = erl2d::parse_json(r.output.substr(r.output.find('{')), "bench output").value;
  CHECK(j["es_parameters"].get<long>() == 6280);  // the AntWalker's 24 -> 64 -> 64 -> 8 network
  CHECK(j["es_updates_per_s"].get<double>() > 0);
  CHECK(j["es_infer_steps_per_s"].get<double>() > 0);
  CHECK_FALSE(j.contains("torch_es_updates_per_s"));
  const auto missing = run_cli("bench es --repetitions 1 --es-anchor /nonexistent/anchor.py");
  INFO(missing.output);
  CHECK(missing.code == 0);
  CHECK_THAT(missing.output, Contains("torch_es_skipped") && Contains("/nonexistent/anchor.py not found"));
}
