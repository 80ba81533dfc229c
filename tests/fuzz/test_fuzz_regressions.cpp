// Every fuzz target's inputs through the code the target runs (fuzz_inputs.h), in both of CI's
// passes: the inputs the fuzzers found (tests/data/regressions/TARGET/, README.md there says what
// each broke) and the whole seed corpus (tests/fuzz/corpus/TARGET/). Each must be accepted or
// refused with an erl2d error, never crash, throw anything else or break a round trip. So a stale
// invariant (one a real file of today breaks) fails here, not only in an occasional tools/fuzz;
// and a target without seeds, or one targets.txt and the harness disagree on, fails too.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "exp/evaluation.h"
#include "exp/task_codec.h"
#include "fuzz/fuzz_inputs.h"
#include "morph/mjcf_reader.h"
#include "morph/without_locations.h"
#include "support/configs.h"
#include "support/files.h"
#if ERL2D_FUZZ_MPI
#include "mpi/message.h"
#endif

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> inputs;
  if (!fs::is_directory(dir)) return inputs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

}  // namespace

TEST_CASE("targets.txt and the harness name the same fuzz targets, each with a seed corpus", "[fuzz][regression]") {
  std::set<std::string> listed, harnessed;
  std::istringstream in(erl2d::test::slurp(ERL2D_SOURCE_DIR "/tests/fuzz/targets.txt"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) listed.insert(line);
  for (const auto& t : erl2d::fuzz::kTargets) harnessed.insert(t.name);
  CHECK(listed == harnessed);
  for (const auto& t : erl2d::fuzz::kTargets) {
    INFO("tests/fuzz/corpus/" << t.name);
    CHECK(inputs_in(fs::path(ERL2D_SOURCE_DIR) / "tests/fuzz/corpus" / t.name).size() >= 2);
  }
}

TEST_CASE("every seed and every input the fuzzers found is read without a crash", "[fuzz][regression]") {
  int files = 0, accepted = 0;
  for (const auto& t : erl2d::fuzz::kTargets)
    for (const char* root : {"tests/data/regressions", "tests/fuzz/corpus"})
      for (const fs::path& p : inputs_in(fs::path(ERL2D_SOURCE_DIR) / root / t.name)) {
        INFO(p.string());
        bool ok = false;
        CHECK_NOTHROW(ok = t.run(erl2d::test::slurp(p)));  // an abort or a sanitizer report ends the binary instead
        ++files;
        accepted += ok ? 1 : 0;
      }
  CHECK(accepted > 0);
  WARN(files << " fuzz inputs replayed, " << accepted << " accepted");
}

// Hidden (not run by ctest): writes the evaluation target's seeds from real encoders, a task of the
// smoke config with a fresh and with a trained controller, the result of one episode and, in a
// build with MPI, messages around them. How tests/fuzz/corpus/evaluation/ was made:
//   ERL2D_FUZZ_SEED_DIR=tests/fuzz/corpus/evaluation build/tests/erl2d_tests '[fuzz-seeds]'
TEST_CASE("write the evaluation target's seed corpus", "[.][fuzz-seeds]") {
  const char* dir = std::getenv("ERL2D_FUZZ_SEED_DIR");
  if (!dir) FAIL("set ERL2D_FUZZ_SEED_DIR to the folder to write");
  fs::create_directories(dir);
  const erl2d::exp::Config c = erl2d::test::smoke_config();
  erl2d::exp::EvaluationTask task;
  task.trial_seed = 0x1234;
  task.individual = 7;
  task.morphology = erl2d::morph::without_locations(erl2d::morph::read_morphology(c.experiment.morphology_path(), c.morph));
  task.episodes = 1;
  const erl2d::exp::EvaluationResult result = erl2d::exp::evaluate(task, c, 0, {});
  erl2d::exp::EvaluationTask trained = task;
  trained.learner = result.learner;
  trained.controller = 1;
  std::vector<std::pair<std::string, std::string>> seeds = {{"task_fresh.bin", erl2d::exp::encode_task(task)},
                                                            {"task_trained.bin", erl2d::exp::encode_task(trained)},
                                                            {"result_one_episode.bin", erl2d::exp::encode_result(result)}};
#if ERL2D_FUZZ_MPI
  namespace mpi = erl2d::mpi;
  seeds.push_back({"message_heartbeat.bin", mpi::encode_message({})});
  seeds.push_back({"message_task.bin", mpi::encode_message({mpi::Kind::task, 3, 2, 1, false, erl2d::exp::encode_task(task)})});
  seeds.push_back({"message_episode.bin", mpi::encode_message({mpi::Kind::episode, 3, 2, 0, true, ""})});
#endif
  for (const auto& [name, bytes] : seeds) erl2d::test::spit(fs::path(dir) / name, bytes);
}
