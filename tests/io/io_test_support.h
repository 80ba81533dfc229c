#pragma once
// A TrialSnapshot made of real parts (the AntWalker body, PPO learners, one of them trained for
// an episode) and scratch folders for the io tests.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/trial_snapshot.h"
#include "morph/mjcf_reader.h"
#include "rl/ppo_learner.h"
#include "support/bodies.h"

namespace erl2d::io_test {

using erl2d::test::kAntWalker;

inline rl::LearnerState fresh_learner(std::uint64_t seed) {
  rl::PpoLearner learner(24, 8, 100, rl::PpoParams{},
                         {Stream(seed, Purpose::kPolicyInit), Stream(seed, Purpose::kPolicySample),
                          Stream(seed, Purpose::kMinibatch)});
  return learner.state();
}

// A learner after one 100-step episode on synthetic observations: Adam moments, normalisers
// and streams all moved away from their initial values.
inline rl::LearnerState trained_learner(std::uint64_t seed) {
  rl::PpoLearner learner(24, 8, 100, rl::PpoParams{},
                         {Stream(seed, Purpose::kPolicyInit), Stream(seed, Purpose::kPolicySample),
                          Stream(seed, Purpose::kMinibatch)});
  Stream data(seed, Purpose::kTest);
  std::vector<float> obs(24);
  learner.begin_episode();
  for (int t = 0; t < 100; ++t) {
    for (float& o : obs) o = static_cast<float>(data.normal());
    learner.act(obs);
    learner.record(static_cast<float>(data.uniform(-1, 1)));
  }
  learner.end_episode(obs);
  return learner.state();
}

inline io::TrialSnapshot make_snapshot() {
  io::TrialSnapshot s;
  s.config_toml = "[experiment]\nmethod = \"erl\"\npopulation = 3\n";
  s.config_hash = 0x0123456789abcdefull;
  s.trial = 2;
  s.seed = 0xfeedfacecafebeefull;
  s.next_generation = 4;
  s.next_id = 7;
  const morph::Morphology ant = morph::read_morphology(kAntWalker);
  for (int i = 0; i < 3; ++i) {
    evo::Individual ind;
    ind.id = static_cast<std::uint64_t>(4 + i);
    ind.parent_id = i == 0 ? -1 : 1;
    ind.age = 3 - i;
    ind.morphology = ant;
    ind.fitness = i == 0 ? 1.25 : i == 1 ? -0.0 : std::numeric_limits<double>::quiet_NaN();
    s.population.push_back(ind);
  }
  s.population[1].morphology.description = "a mutant \"with\" quotes\nand a newline";
  s.population[2].morphology.root.children.pop_back();  // a different body
  s.learners.push_back({4, 0, trained_learner(11)});
  s.learners.push_back({5, 0, fresh_learner(12)});
  s.learners.push_back({6, 0, fresh_learner(13)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.generation_rows = {{0, 4, -1, 0, 13, 8, 1.25f, -0.0, "morphologies/ind_0004.xml", 0x5ea71189a61a917cull, 0x1234},
                       {0, 5, 4, 0, 10, 6, std::numeric_limits<float>::quiet_NaN(), nan, "morphologies/ind_0005.xml",
                        1, 2}};
  s.episode_rows = {{0, 4, 0, 0.75f, 12.5, 0x1234}, {0, 5, 0, -0.0f, -nan, 9}};
  s.failure_rows = {{0, 5, 0, "physics: the \"torso\" x, not finite"}};
  // Inside a generation: individual 4 has done two episodes, 5 one, 6 none yet.
  s.generation_episodes = {{{3, 12.5, 0.75f, 0x1234, ""}, {4, -3.0, -0.0f, 0x5678, ""}}, {{0, 1e300, 2.5f, 9, "physics: x"}}, {}};
  return s;
}

// An empty scratch folder for one test (recreated on each call).
inline std::string scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("erl2d_test_io_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

}  // namespace erl2d::io_test
