#pragma once
// The exp-level determinism check every trial feature gets: one trial of a config run on 1
// thread, on 2 threads, and on 2 threads stopped inside a generation then resumed on 1, with the
// given files of the three trial folders byte for byte the same.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/trial.h"
#include "support/files.h"

namespace erl2d::test {

// Into root/one, root/two and root/resumed; the stop comes after `stop_after_episodes` episodes.
inline void require_same_trial_three_ways(const exp::Config& config, int trial, std::uint64_t seed,
                                          const std::filesystem::path& root, std::size_t stop_after_episodes,
                                          std::initializer_list<const char*> files) {
  exp::ThreadDispatcher one(1), two(2);
  exp::run_trial(config, trial, seed, (root / "one").string(), one, {});
  exp::run_trial(config, trial, seed, (root / "two").string(), two, {});
  exp::StopRule inside;
  inside.after_episodes = stop_after_episodes;
  CHECK(exp::run_trial(config, trial, seed, (root / "resumed").string(), two, {}, inside).stopped);
  std::string warning;
  CHECK(exp::resume_trial((root / "resumed").string(), one, {}, {}, warning).complete);
  for (const char* f : files) {
    INFO(f);
    const std::string ref = slurp(root / "one" / f);
    REQUIRE(!ref.empty());
    CHECK(slurp(root / "two" / f) == ref);
    CHECK(slurp(root / "resumed" / f) == ref);
  }
}

}  // namespace erl2d::test
