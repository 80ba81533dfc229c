// The learner registry: experiment.learner picks the algorithm; "ppo" (the default) is the
// thesis' PPO, stating it changes no config hash, and an unknown name is refused naming the key.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "exp/config.h"
#include "exp/learner_registry.h"
#include "rl/ppo_learner.h"

using namespace erl2d;
using Catch::Contains;

TEST_CASE("experiment.learner names the algorithm, ppo is the default and changes no hash", "[exp][learner]") {
  CHECK(exp::learner_names() == std::vector<std::string>{"ppo", "es"});
  const exp::Config plain = exp::parse_config("[experiment]\nmethod = \"erl\"\n", "a.toml");
  const exp::Config stated = exp::parse_config("[experiment]\nmethod = \"erl\"\nlearner = \"ppo\"\n", "b.toml");
  CHECK(plain.experiment.learner == "ppo");
  CHECK(exp::config_hash(plain) == exp::config_hash(stated));
  CHECK(exp::to_toml(stated).find("learner") == std::string::npos);  // omitted when default
  const auto learner = exp::make_learner(plain, 27, 8, 1, 2, std::nullopt);
  REQUIRE(learner);
  CHECK(dynamic_cast<const rl::PpoLearner*>(learner.get()) != nullptr);
  CHECK(learner->obs_dim() == 27);
  CHECK(learner->act_dim() == 8);
  // Continued from its state, it is the same learner bit for bit.
  const auto again = exp::make_learner(plain, 27, 8, 1, 2, learner->state());
  CHECK(again->state() == learner->state());
  CHECK(again->hash() == learner->hash());
}

TEST_CASE("an unknown learner is refused naming the file, the key and the known names", "[exp][learner]") {
  try {
    exp::parse_config("[experiment]\nlearner = \"sac\"\n", "c.toml");
    FAIL("no error for an unknown learner");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("c.toml") && Contains("experiment.learner") && Contains("unknown learner 'sac'") &&
                             Contains("known learners: ppo"));
  }
}

TEST_CASE("a learner state carries its algorithm, and only that algorithm continues it", "[exp][learner]") {
  const exp::Config c = exp::parse_config("[experiment]\nmethod = \"erl\"\n", "a.toml");
  rl::LearnerState s = exp::make_learner(c, 5, 2, 1, 2, std::nullopt)->state();
  CHECK(s.algorithm == "ppo");
  const std::uint64_t hash = rl::hash_learner_state(s);
  s.algorithm = "other";
  CHECK(rl::hash_learner_state(s) == hash);  // in no hash: the config names the algorithm
  CHECK_FALSE(s == exp::make_learner(c, 5, 2, 1, 2, std::nullopt)->state());
  try {
    exp::make_learner(c, 5, 2, 1, 2, s);
    FAIL("no error for a state of another algorithm");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("made by learner 'other'") && Contains("experiment.learner 'ppo'"));
  }
}
