// Evaluation tasks and results as bytes (what an MPI dispatcher sends between ranks): every bit
// survives the round trip, a decoded task evaluates to the same result as the original, and
// damaged bytes are refused with a message naming the source.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>

#include "core/error.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/task_codec.h"
#include "morph/mjcf_reader.h"
#include "morph/without_locations.h"
#include "rl/learner_state.h"
#include "sim/model.h"
#include "support/input_error.h"
#include "support/configs.h"

using namespace erl2d;
using Catch::Contains;

using erl2d::test::input_error;

namespace {

using erl2d::test::smoke_config;

exp::EvaluationTask baseline_task(const exp::Config& c, int episodes) {
  exp::EvaluationTask t;
  t.trial_seed = 0x1234;
  t.individual = 7;
  t.morphology = morph::without_locations(morph::read_morphology(c.experiment.morphology_path(), c.morph));
  t.episodes = episodes;
  return t;
}

void require_same(const exp::EvaluationResult& a, const exp::EvaluationResult& b) {
  CHECK(a.failed == b.failed);
  CHECK(a.learner == b.learner);
  REQUIRE(a.episodes.size() == b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e) {
    const exp::EpisodeRecord &x = a.episodes[e], &y = b.episodes[e];
    CHECK(x.episode == y.episode);
    CHECK(std::bit_cast<std::uint64_t>(x.episode_return) == std::bit_cast<std::uint64_t>(y.episode_return));
    CHECK(std::bit_cast<std::uint32_t>(x.final_x) == std::bit_cast<std::uint32_t>(y.final_x));
    CHECK(x.learner_hash == y.learner_hash);
    CHECK(std::bit_cast<std::uint64_t>(x.update.approx_kl) == std::bit_cast<std::uint64_t>(y.update.approx_kl));
    CHECK(x.update.minibatches == y.update.minibatches);
    CHECK(x.update.fault == y.update.fault);
    CHECK(x.failure == y.failure);
  }
}


}  // namespace

TEST_CASE("a task sent as bytes evaluates to the same result, and the result survives as bytes",
          "[exp][codec]") {
  sim::initialize_box2d_globals();
  const exp::Config c = smoke_config();
  exp::EvaluationTask task = baseline_task(c, 1);
  const exp::EvaluationResult first = exp::evaluate(task, c, 0, {});
  REQUIRE(first.episodes.size() == 1);
  // The task continues with its learner: the part a rank receives.
  task.learner = first.learner;
  task.episodes = 1;
  const std::string bytes = exp::encode_task(task);
  const exp::EvaluationTask back = exp::decode_task(bytes, "rank 1");
  CHECK(back.trial_seed == task.trial_seed);
  CHECK(back.individual == task.individual);
  CHECK(back.morphology == task.morphology);
  REQUIRE(back.learner.has_value());
  CHECK(*back.learner == *task.learner);
  CHECK(exp::encode_task(back) == bytes);

  const exp::EvaluationResult here = exp::evaluate(task, c, 0, {});
  const exp::EvaluationResult there = exp::evaluate(back, c, 0, {});
  require_same(here, there);
  const std::string result_bytes = exp::encode_result(there);
  const exp::EvaluationResult received = exp::decode_result(result_bytes, "rank 1");
  require_same(here, received);
  CHECK(exp::encode_result(received) == result_bytes);

  // A failed evaluation's result (no learner, a failure text) and a fresh task (no learner).
  exp::EvaluationResult failed;
  failed.failed = true;
  exp::EpisodeRecord record;  // member by member: an aggregate temporary here draws GCC 12's -Wmaybe-uninitialized
  record.episode = 3;
  record.episode_return = -std::nan("");
  record.final_x = std::nanf("");
  record.learner_hash = 9;
  record.failure = "physics: the torso x is not finite";
  failed.episodes.push_back(record);
  require_same(exp::decode_result(exp::encode_result(failed), "rank 2"), failed);
  const exp::EvaluationTask fresh = baseline_task(c, 2);
  CHECK_FALSE(exp::decode_task(exp::encode_task(fresh), "rank 2").learner.has_value());

  // Another controller than 0 (several controllers per body): layout version 2, which carries it;
  // controller 0's tasks keep version 1's bytes.
  CHECK(exp::encode_task(fresh)[1] == 1);
  exp::EvaluationTask second = fresh;
  second.controller = 1;
  const std::string second_bytes = exp::encode_task(second);
  CHECK(second_bytes[1] == 2);
  const exp::EvaluationTask second_back = exp::decode_task(second_bytes, "rank 2");
  CHECK(second_back.controller == 1);
  CHECK(exp::encode_task(second_back) == second_bytes);
  const exp::EvaluationResult second_here = exp::evaluate(second, c, 0, {});
  require_same(second_here, exp::evaluate(second_back, c, 0, {}));
  REQUIRE(!second_here.episodes.empty());
  CHECK(second_here.episodes[0].learner_hash != exp::evaluate(fresh, c, 0, {}).episodes[0].learner_hash);
}

TEST_CASE("damaged task and result bytes are refused naming the source", "[exp][codec]") {
  const exp::Config c = smoke_config();
  const std::string bytes = exp::encode_task(baseline_task(c, 2));
  CHECK_THAT(input_error([&] { exp::decode_task(bytes.substr(0, bytes.size() / 2), "rank 3"); }),
             Contains("rank 3: corrupt"));
  CHECK_THAT(input_error([&] { exp::decode_task(bytes + "xx", "rank 3"); }),
             Contains("rank 3: corrupt value: 2 bytes left after the last value"));
  CHECK_THAT(input_error([&] { exp::decode_task("", "rank 3"); }), Contains("rank 3: corrupt value"));
  std::string newer = bytes;
  newer[1] = 4;  // the layout version (u64 after the endianness flag)
  CHECK_THAT(input_error([&] { exp::decode_task(newer, "rank 3"); }),
             Contains("rank 3: an evaluation task of layout version 4, this build reads versions 1 to 3"));
  // Version 2 (a controller other than 0) with a controller out of range.
  exp::EvaluationTask other = baseline_task(c, 2);
  other.controller = 3;
  std::string bad = exp::encode_task(other);
  bad[bad.size() - 4] = 0;  // the controller (i32, last) becomes 0, which version 2 never carries
  CHECK_THAT(input_error([&] { exp::decode_task(bad, "rank 5"); }),
             Contains("rank 5: corrupt value: a task's controller is 0"));
  CHECK_THAT(input_error([&] { exp::decode_result(bytes, "rank 4"); }), Contains("rank 4:"));
}
