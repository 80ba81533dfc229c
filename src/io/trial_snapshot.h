#pragma once
// Everything the next generation of a trial reads, as one plain value: what a snapshot file
// holds (docs/snapshots.md). Taken after a generation completes; resuming from it and running on
// gives the same bits as a run that was never stopped.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "evo/individual.h"
#include "rl/learner_state.h"

namespace erl2d::io {

struct TrialSnapshot {
  std::string config_toml;                   // the resolved config, exactly as exp::to_toml writes it
  std::uint64_t config_hash = 0;             // exp::config_hash of that config (hash of config_toml)
  int trial = 0;                             // trial index within the experiment
  std::uint64_t seed = 0;                    // the trial's seed (seeds[trial])
  int next_generation = 0;                   // generations completed = the generation to run next
  std::uint64_t next_id = 0;                 // id the next new individual gets
  std::vector<evo::Individual> population;   // the individuals of the next generation, in order
  std::vector<std::pair<std::uint64_t, rl::LearnerState>> learners;  // controllers by individual id, ascending ids
  std::string generations_csv;               // generations.csv as written so far (header included)
};

// Compares every field; fitness by its bits (NaN marks a failed evaluation and equals itself),
// morphologies with morph::Morphology's == (source file and line numbers included).
bool operator==(const TrialSnapshot& a, const TrialSnapshot& b);

}  // namespace erl2d::io
