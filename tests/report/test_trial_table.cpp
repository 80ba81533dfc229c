#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "runfolder/csv_table.h"
#include "runfolder/manifest.h"
#include "report/trial_table.h"
#include "report_fixtures.h"
#include "support/input_error.h"

using erl2d::InputError;
using erl2d::test::report_data;
namespace report = erl2d::report;

using erl2d::test::input_error;

TEST_CASE("a trial folder reads into manifest and rows", "[report]") {
  const report::TrialTable t = report::read_trial(report_data("run_erl/trial_00"));
  CHECK(t.manifest.method == "erl");
  CHECK(t.manifest.trial == 0);
  CHECK(t.manifest.seed == "00000000000000a1");
  CHECK(t.manifest.planned_generations == 3);
  CHECK(t.manifest.population == 3);
  CHECK(t.manifest.complete);
  REQUIRE(t.rows.size() == 9);
  CHECK(t.generations == 3);
  CHECK(t.notes.empty());
  const report::TrialRow& r = t.rows[3];
  CHECK(r.generation == 1);
  CHECK(r.individual == 4);
  CHECK(r.parent == 2);
  CHECK(r.segments == 14);
  CHECK(r.motors == 9);
  CHECK(r.fitness == 2.5);
  CHECK(r.last_return == 30.0);
  CHECK(r.morphology_file == "morphologies/ind_0004.xml");
  CHECK(r.morphology_hash == 0x4444444444444444ull);
  CHECK(t.lines[3] == 5);
  CHECK(std::isnan(t.rows[5].fitness));
  CHECK(std::isnan(t.rows[5].last_return));
}

TEST_CASE("generations.csv errors name FILE:LINE and what is wrong", "[report]") {
  const auto msg = [](const char* folder) { return input_error([&] { report::read_trial(report_data(folder)); }); };
  const std::string header = msg("bad_header");
  CHECK(header.find("bad_header/generations.csv:1: header is") != std::string::npos);
  CHECK(header.find("last_reward") != std::string::npos);
  const std::string columns = msg("bad_columns");
  CHECK(columns.find("bad_columns/generations.csv:3: 10 columns, expected 11") != std::string::npos);
  const std::string number = msg("bad_number");
  CHECK(number.find("bad_number/generations.csv:3: column fitness: '2.0x' is not a number") != std::string::npos);
  const std::string order = msg("bad_generation");
  CHECK(order.find("bad_generation/generations.csv:4: generation 2 after 0 (expected 1)") != std::string::npos);
  const std::string size = msg("short_generation");
  CHECK(size.find("short_generation/generations.csv:3: generation 0 has 1 rows, expected 2") != std::string::npos);
  const std::string manifest = msg("bad_manifest");
  CHECK(manifest.find("bad_manifest/manifest.json:10: key \"seed\" must be a string") != std::string::npos);
  CHECK(msg("no_such_trial").find("no_such_trial/manifest.json: no such manifest") != std::string::npos);
}

TEST_CASE("rows are checked column by column", "[report]") {
  report::Manifest m;
  m.method = "erl";
  m.population = 1;
  m.complete = true;
  const std::string h = erl2d::runfolder::header_line<report::TrialRow>(1) + "\n";  // files as erl2d 0.1 writes them
  const auto msg = [&](const std::string& row) {
    return input_error([&] { report::parse_generations_csv(h + row + "\n", "g.csv", m); });
  };
  const std::string ok = "0,0,-1,0,13,8,1.5,-2.25e3,m/a.xml,0123456789abcdef,fedcba9876543210";
  CHECK(msg(ok).empty());
  CHECK(report::parse_generations_csv(h + ok + "\n", "g.csv", m).rows.at(0).last_return == -2250.0);
  CHECK(msg("0,0,-1,0,13,8,inf,1,m/a.xml,0123456789abcdef,fedcba9876543210") ==
        "g.csv:2: column fitness: 'inf' is not a number (a decimal number, or nan for a failed individual)");
  CHECK(msg("0,0,-2,0,13,8,1,1,m/a.xml,0123456789abcdef,fedcba9876543210") == "g.csv:2: column parent: -2 is below -1");
  CHECK(msg("0,x,-1,0,13,8,1,1,m/a.xml,0123456789abcdef,fedcba9876543210") ==
        "g.csv:2: column individual: 'x' is not an integer");
  CHECK(msg("0,0,-1,0,13,8,1,1,m/a.xml,0123456789abcdeg,fedcba9876543210") ==
        "g.csv:2: column morphology_hash: '0123456789abcdeg' is not 16 hex digits");
  CHECK(msg("0,0,-1,0,13,8,1,1,,0123456789abcdef,fedcba9876543210") == "g.csv:2: column morphology_file is empty");
  CHECK(msg("1,0,-1,0,13,8,1,1,m/a.xml,0123456789abcdef,fedcba9876543210") ==
        "g.csv:2: first row is of generation 1, expected 0");
  CHECK(msg(ok + "\n" + ok) == "g.csv:3: generation 0 has more than 1 rows (population in manifest.json)");
  CHECK(input_error([&] { report::parse_generations_csv("", "g.csv", m); }).find("g.csv:1: empty file") == 0);
  CHECK(input_error([&] { report::parse_generations_csv(h + ok + "\n\n" + ok + "\n", "g.csv", m); }) ==
        "g.csv:3: empty line");
}

TEST_CASE("a running trial's partly written last generation is left out with a note", "[report]") {
  report::Manifest m;
  m.method = "erl";
  m.population = 2;
  const std::string h = erl2d::runfolder::header_line<report::TrialRow>(1) + "\n";  // files as erl2d 0.1 writes them
  const std::string rows =
      "0,0,-1,0,13,8,1,1,m/a.xml,0123456789abcdef,fedcba9876543210\n"
      "0,1,-1,0,13,8,2,2,m/b.xml,0123456789abcdef,fedcba9876543210\n"
      "1,0,-1,1,13,8,3,3,m/a.xml,0123456789abcdef,fedcba9876543210\n";
  m.complete = false;
  const report::TrialTable t = report::parse_generations_csv(h + rows, "g.csv", m);
  CHECK(t.generations == 1);
  CHECK(t.rows.size() == 2);
  REQUIRE(t.notes.size() == 1);
  CHECK(t.notes[0] == "g.csv: generation 1 has 1 of 2 rows (the trial is still running); left out");
  m.complete = true;
  CHECK(input_error([&] {
          report::parse_generations_csv(h + rows, "g.csv", m);
        }).find("g.csv:4: last generation 1 has 1 rows, expected 2") == 0);
}

TEST_CASE("the manifest reader accepts a JSON object and refuses what is not", "[report]") {
  using Catch::Matchers::Contains;
  using Catch::Matchers::StartsWith;
  const std::string dir = std::filesystem::temp_directory_path() / "erl2d_test_report_manifest";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/manifest.json";
  const auto read = [&](const std::string& text) {
    erl2d::write_file_atomically(path, text);
    return input_error([&] { erl2d::runfolder::read_manifest(path); });
  };
  const std::string good = R"({"method": "rl-only", "trial": 12, "seed": "ABCDEF0123456789", "generations": 50,
    "population": 10, "complete": false, "flags": "a \"quoted\" \\ flag \u00e9", "build": {"x": [1, "}"]}})";
  CHECK(read(good).empty());
  const erl2d::runfolder::Manifest m = erl2d::runfolder::read_manifest(path);
  CHECK(m.method == "rl-only");
  CHECK(m.trial == 12);
  CHECK(m.planned_generations == 50);
  CHECK(m.population == 10);
  CHECK_FALSE(m.complete);
  CHECK(read(R"({"method": "erl", "trial": 1})") == path + ": missing key \"seed\"");
  CHECK(read("{\"method\": \"erl\",\n\"trial\": -1}") == path + ":2: key \"trial\" must be an integer >= 0, not -1");
  CHECK(read("{\"method\": \"erl\",\n\"trial\": 1.5}") == path + ":2: key \"trial\" must be an integer >= 0, not 1.5");
  CHECK(read("{\"method\": \"e rl\"}").find("is not a method name") != std::string::npos);
  CHECK(read("{\"method\": \"erl\", \"method\": \"erl\"}") == path + ":1: key \"method\" appears twice");
  CHECK(read("{\"method\": \"erl\"\n\"trial\": 1}") ==
        path + ":2: malformed JSON: syntax error while parsing object - unexpected string literal; expected '}'");
  CHECK(read("[1]") == path + ":1: a manifest is one JSON object, not array");
  CHECK_THAT(read("{\"method\": \"erl\"} x"), StartsWith(path + ":1: malformed JSON: ") && Contains("expected end of input"));
  CHECK_THAT(read("{\"trial\": tru}"), StartsWith(path + ":1: malformed JSON: ") && Contains("invalid literal"));
  CHECK_THAT(read("{\"method\": \"erl\",\n\n  \"trial\": 1e999}"), StartsWith(path + ":3: malformed JSON: number overflow"));
  CHECK_THAT(read("{\"method\": \"erl"), StartsWith(path + ":1: malformed JSON: ") && Contains("missing closing quote"));
  std::filesystem::remove_all(dir);
}
