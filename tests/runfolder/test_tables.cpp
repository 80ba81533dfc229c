// The run-folder schema: every results file writes, reads back and writes again to the same
// bytes; the headers are pinned (published runs and goldens are read with them); bad cells are
// refused naming FILE:LINE and the column.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/csv_table.h"
#include "runfolder/episode_row.h"
#include "runfolder/failure_row.h"
#include "runfolder/generation_row.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"
#include "support/files.h"
#include "support/input_error.h"

using namespace erl2d;
using namespace erl2d::runfolder;
using Catch::Contains;

using erl2d::test::input_error;


namespace erl2d::runfolder::test_rows {

// A row type whose second column came in version 2 (as a new column of generations.csv would).
struct Grown {
  int a = 0;
  int b = -7;  // the default rows of version-1 files get
};

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, Grown>
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "a"}, r.a);
  v(Column{.name = "b", .since = 2}, r.b);
}

}  // namespace erl2d::runfolder::test_rows

TEST_CASE("a file written before a column was added still reads, the column at its default", "[runfolder]") {
  using test_rows::Grown;
  CHECK(newest_version<Grown>() == 2);
  CHECK(header_line<Grown>() == "a,b");
  CHECK(header_line<Grown>(1) == "a");
  const ParsedTable<Grown> old = parse_table<Grown>("a\n4\n5\n", "old.csv");
  CHECK(old.version == 1);
  REQUIRE(old.rows.size() == 2);
  CHECK(old.rows[1].a == 5);
  CHECK(old.rows[1].b == -7);
  const ParsedTable<Grown> now = parse_table<Grown>("a,b\n4,9\n", "new.csv");
  CHECK(now.version == 2);
  CHECK(now.rows.at(0).b == 9);
  CHECK(table_text(old.rows) == "a,b\n4,-7\n5,-7\n");  // written back in the newest version
  CHECK(input_error([] { parse_table<Grown>("a\n4,9\n", "old.csv"); }) == "old.csv:2: 2 columns, expected 1 (as the header)");
  CHECK(input_error([] { parse_table<Grown>("b,a\n", "x.csv"); }) == "x.csv:1: header is 'b,a', expected 'a,b'");
}

TEST_CASE("each row's class version is the newest version of its columns", "[runfolder]") {
  CHECK(kGenerationRowVersion == newest_version<GenerationRow>());
  CHECK(kEpisodeRowVersion == newest_version<EpisodeRow>());
  CHECK(kFailureRowVersion == newest_version<FailureRow>());
}

// Version 1 of each file is what every run so far wrote: its header is pinned here for good (a
// new column changes the newest header only; files of version 1 stay readable).
TEST_CASE("the results files' headers are the published ones", "[runfolder]") {
  CHECK(header_line<GenerationRow>(1) ==
        "generation,individual,parent,age,segments,motors,fitness,last_return,morphology_file,morphology_hash,"
        "learner_hash");
  CHECK(header_line<EpisodeRow>(1) == "generation,individual,episode,final_x,episode_return,learner_hash");
  CHECK(header_line<FailureRow>(1) == "generation,individual,episode,reason");
}

TEST_CASE("rows write as erl2d always wrote them and read back to the same bits", "[runfolder]") {
  const float nan_f = std::numeric_limits<float>::quiet_NaN();
  const double nan_d = std::numeric_limits<double>::quiet_NaN();
  const std::vector<GenerationRow> gens = {
      {0, 0, -1, 0, 13, 8, 0.1f, 109.07887011766434, morphology_file(0), 0x5ea71189a61a917cull, 0x60718250a04501fdull},
      {3, 12, 7, 2, 10, 6, nan_f, -nan_d, morphology_file(12), 1, 0xffffffffffffffffull},
      {3, 13, 7, 0, 10, 6, -0.0f, 1e300, morphology_file(13), 0, 2, Gait{0.75, 0.125, 1, 0, 3}}};
  const std::string text = table_text(gens);
  // Version 1's columns as they always were, then version 2's gait columns (nan and -1: not measured).
  CHECK(text ==
        "generation,individual,parent,age,segments,motors,fitness,last_return,morphology_file,morphology_hash,"
        "learner_hash,torso_height,torso_contact,upright,falls,terminations\n"
        "0,0,-1,0,13,8,0.1,109.07887011766434,morphologies/ind_0000.xml,5ea71189a61a917c,60718250a04501fd,"
        "nan,nan,nan,-1,-1\n"
        "3,12,7,2,10,6,nan,-nan,morphologies/ind_0012.xml,0000000000000001,ffffffffffffffff,nan,nan,nan,-1,-1\n"
        "3,13,7,0,10,6,-0,1e+300,morphologies/ind_0013.xml,0000000000000000,0000000000000002,0.75,0.125,1,0,3\n");
  const ParsedTable<GenerationRow> back = parse_table<GenerationRow>(text, "g.csv");
  CHECK(same_rows(back.rows, gens));
  CHECK(back.lines == std::vector<int>{2, 3, 4});
  CHECK(table_text(back.rows) == text);
  CHECK(std::signbit(back.rows[1].last_return));  // -nan keeps its sign: the text says it
  CHECK(std::bit_cast<std::uint32_t>(back.rows[0].fitness) == std::bit_cast<std::uint32_t>(0.1f));

  const std::vector<FailureRow> failures = {{4, 9, 41, "physics: the \"torso\" x is not finite, step 12"}};
  const std::string ftext = table_text(failures);
  CHECK(ftext == "generation,individual,episode,reason\n4,9,41,\"physics: the \"\"torso\"\" x is not finite, step 12\"\n");
  CHECK(same_rows(parse_table<FailureRow>(ftext, "f.csv").rows, failures));

  const std::vector<EpisodeRow> eps = {
      {1, 4, 10, 0.8378206f, 172.16339695453644, 0x066c25886c4e1ef0ull, Gait{0.6277823053598404, 0, 0.995, 1, 2}}};
  const std::string etext = table_text(eps);
  CHECK(etext == "generation,individual,episode,final_x,episode_return,learner_hash,torso_height,torso_contact,"
                 "upright,falls,terminations\n"
                 "1,4,10,0.8378206,172.16339695453644,066c25886c4e1ef0,0.6277823053598404,0,0.995,1,2\n");
  CHECK(same_rows(parse_table<EpisodeRow>(etext + "\r\n\n", "e.csv").rows, eps));  // blank lines at the end
  // A file written before the gait measures (version 1) still reads: its rows are not measured.
  const ParsedTable<EpisodeRow> old = parse_table<EpisodeRow>(
      "generation,individual,episode,final_x,episode_return,learner_hash\n1,4,10,0.8378206,172.16339695453644,"
      "066c25886c4e1ef0\n", "old.csv");
  CHECK(old.version == 1);
  REQUIRE(old.rows.size() == 1);
  CHECK(old.rows[0].learner_hash == 0x066c25886c4e1ef0ull);
  CHECK(std::isnan(old.rows[0].gait.torso_height));
  CHECK(old.rows[0].gait.falls == -1);
  CHECK(old.rows[0].gait.terminations == -1);
}

TEST_CASE("bad results files are refused naming FILE:LINE and the column", "[runfolder]") {
  const std::string h = header_line<GenerationRow>(1) + "\n";
  auto msg = [&](const std::string& row) { return input_error([&] { parse_table<GenerationRow>(h + row + "\n", "g.csv"); }); };
  CHECK(msg("0,0,-1,0,13,8,1,1,m.xml,0123456789abcdef") == "g.csv:2: 10 columns, expected 11 (as the header)");
  CHECK(msg("0,0,-2,0,13,8,1,1,m.xml,0123456789abcdef,0123456789abcdef") == "g.csv:2: column parent: -2 is below -1");
  CHECK(msg("x,0,-1,0,13,8,1,1,m.xml,0123456789abcdef,0123456789abcdef") ==
        "g.csv:2: column generation: 'x' is not an integer");
  CHECK(msg("0,-3,-1,0,13,8,1,1,m.xml,0123456789abcdef,0123456789abcdef") ==
        "g.csv:2: column individual: '-3' is not an integer");
  CHECK(msg("0,0,-1,0,13,8,inf,1,m.xml,0123456789abcdef,0123456789abcdef") ==
        "g.csv:2: column fitness: 'inf' is not a number (a decimal number, or nan for a failed individual)");
  CHECK(msg("0,0,-1,0,13,8,1,1,,0123456789abcdef,0123456789abcdef") == "g.csv:2: column morphology_file is empty");
  CHECK(msg("0,0,-1,0,13,8,1,1,m.xml,0123456789abcdeg,0123456789abcdef") ==
        "g.csv:2: column morphology_hash: '0123456789abcdeg' is not 16 hex digits");
  CHECK(input_error([&] { parse_table<GenerationRow>("", "g.csv"); }).rfind("g.csv:1: empty file", 0) == 0);
  CHECK(input_error([&] { parse_table<EpisodeRow>(h, "e.csv"); }).rfind("e.csv:1: header is 'generation,", 0) == 0);
  CHECK(input_error([&] { parse_table<FailureRow>("generation,individual,episode,reason\n\n0,1,2,x\n", "f.csv"); }) ==
        "f.csv:2: empty line");
}

TEST_CASE("trial folders are named trial_KK and found in index order", "[runfolder]") {
  CHECK(trial_folder_name(3) == "trial_03");
  CHECK(trial_folder_name(123) == "trial_123");
  CHECK(trial_index_of("trial_07") == 7);
  CHECK(trial_index_of("trial_123") == 123);
  CHECK_FALSE(trial_index_of("trial_7"));
  CHECK_FALSE(trial_index_of("trial_007"));  // one name per trial
  CHECK_FALSE(trial_index_of("trial_x1"));
  CHECK_FALSE(trial_index_of("trials_01"));
  CHECK(morphology_file(12) == "morphologies/ind_0012.xml");
  CHECK(best_body_file(4) == "best/gen_004.xml");
  CHECK(history_snapshot_file(4) == "snapshots/gen_004.bin");
  const auto dir = test::fresh_dir("runfolder_names");
  for (const char* sub : {"trial_100", "trial_02", "trial_10", "trial_notes", "other"})
    std::filesystem::create_directories(dir / sub);
  const std::vector<std::string> found = trial_folders_in(dir.string());
  REQUIRE(found.size() == 3);
  CHECK(std::filesystem::path(found[0]).filename() == "trial_02");
  CHECK(std::filesystem::path(found[1]).filename() == "trial_10");
  CHECK(std::filesystem::path(found[2]).filename() == "trial_100");  // by index, not by name
  std::filesystem::remove_all(dir);
}

TEST_CASE("a float cell's value as a reader of the text gets it", "[runfolder]") {
  CHECK(decimal_double(0.1f) == 0.1);  // not 0.10000000149011612, the float widened
  CHECK(decimal_double(-169.21234f) == -169.21234);
  CHECK(std::signbit(decimal_double(-std::numeric_limits<float>::quiet_NaN())));
  CHECK(std::isnan(decimal_double(std::numeric_limits<float>::quiet_NaN())));
}

TEST_CASE("the best of a generation: highest fitness, NaN below every number, ties to the lower id",
          "[runfolder]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto row = [](std::uint64_t id, float f) { return GenerationRow{.individual = id, .fitness = f, .morphology_file = {}}; };
  CHECK(best_of_generation(std::vector{row(4, 1.0f), row(2, 3.0f), row(7, -1.0f)}) == 1);
  CHECK(best_of_generation(std::vector{row(4, 2.5f), row(1, 2.5f)}) == 1);
  CHECK(best_of_generation(std::vector{row(4, nan), row(9, -100.0f)}) == 1);
  CHECK(best_of_generation(std::vector{row(5, nan), row(3, nan), row(8, nan)}) == 1);  // every one failed
}

TEST_CASE("a manifest writes every field and reads back", "[runfolder]") {
  Manifest m;
  m.erl2d_version = "0.1.0";
  m.git_commit = "506c3dc";
  m.compiler = "GNU 12.2.0";
  m.build_type = "Release";
  m.flags = "-O3 -DNDEBUG";
  m.box2d = "2.4.1";
  m.eigen = "3.4.0";
  m.sleef = "3.5.1";
  m.isa = "sse2";
  m.method = "rl-only";
  m.trial = 4;
  m.seed = "00000000000000a1";
  m.config_hash = "05e161a2a14b070e";
  m.planned_generations = 50;
  m.population = 10;
  m.generations_done = 12;
  const std::string text = manifest_json(m);
  CHECK(text.rfind("{\n  \"erl2d_version\": \"0.1.0\",\n  \"git_commit\": \"506c3dc\",\n  \"compiler\": \"GNU 12.2.0\",", 0) == 0);
  CHECK_THAT(text, Contains("\"generations\": 50,\n  \"population\": 10,\n  \"generations_done\": 12,\n  \"complete\": false\n}\n"));
  const auto dir = test::fresh_dir("runfolder_manifest");
  const std::string path = (dir / kManifestFile).string();
  std::ofstream(path) << text;
  const Manifest r = read_manifest(path);
  CHECK(manifest_json(r) == text);
  CHECK(r.build == "GNU 12.2.0 -O3 -DNDEBUG");
  std::filesystem::remove_all(dir);
}
