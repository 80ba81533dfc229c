#include <catch2/catch.hpp>

#include <bit>

#include <fmt/format.h>

#include "core/hash.h"
#include "io/io_test_support.h"
#include "io/snapshot_format.h"
#include "io/snapshot_json.h"
#include "morph/mjcf_writer.h"
#include "runfolder/csv_table.h"

using namespace erl2d;
using Catch::Contains;

TEST_CASE("the JSON dump names counters, individuals and hashes", "[io][snapshot][json]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  const std::string bytes = io::encode_snapshot(s);
  io::SnapshotInfo info;
  io::decode_snapshot(bytes, "x", &info);
  const std::string json = io::snapshot_to_json(s, &info);

  CHECK_THAT(json, Contains("\"header\": {\"format_version\": 1, \"erl2d_version\": \"" + info.erl2d_version + "\""));
  CHECK_THAT(json, Contains("\"same_build_as_this_erl2d\": true"));
  CHECK_THAT(json, Contains("\"trial\": 2,\n  \"seed\": \"feedfacecafebeef\",\n  \"config_hash\": \"0123456789abcdef\""));
  CHECK_THAT(json, Contains("\"next_generation\": 4,\n  \"next_id\": 7,\n  \"population\": 3,\n  \"learners\": 3"));
  CHECK_THAT(json, Contains(fmt::format("\"generations_csv\": {{\"bytes\": {}, \"rows\": 2}}",
                                         runfolder::table_text(s.generation_rows).size())));
  CHECK_THAT(json, Contains("\"failures_csv\": {\"bytes\": 82, \"rows\": 1}"));
  CHECK_THAT(json, Contains("\"config_toml\": \"[experiment]\\nmethod = \\\"erl\\\"\\npopulation = 3\\n\""));
  // Fitness exactly; NaN (a failed evaluation) as null with its bits beside it.
  CHECK_THAT(json, Contains("{\"id\": 4, \"parent\": -1, \"age\": 3, \"fitness\": 1.25, \"fitness_bits\": \"3ff4000000000000\""));
  CHECK_THAT(json, Contains("\"fitness\": -0.0, \"fitness_bits\": \"8000000000000000\""));
  CHECK_THAT(json, Contains("\"fitness\": null, \"fitness_bits\": \"7ff8000000000000\""));
  CHECK_THAT(json, Contains("\"segments\": 13, \"motors\": 8, \"morphology_hash\": \"" +
                            hex64(morph::morphology_hash(s.population[0].morphology)) + "\""));
  const rl::LearnerState& l = s.learners[0].learner;
  CHECK_THAT(json, Contains("\"learner\": {\"algorithm\": \"ppo\", \"hash\": \"" + hex64(rl::hash_learner_state(l)) + "\", \"episodes\": 1, " +
                            "\"obs_dim\": 24, \"act_dim\": 8"));
  CHECK_THAT(json, Contains("\"learners_without_individual\": []\n}\n"));
  CHECK(json.size() < 10000);  // sizes and hashes, no weight arrays

  io::TrialSnapshot orphan = s;
  orphan.population.pop_back();
  const std::string j2 = io::snapshot_to_json(orphan);
  CHECK_THAT(j2, !Contains("\"header\""));
  CHECK_THAT(j2, Contains("\"learners_without_individual\": [6]"));
}
