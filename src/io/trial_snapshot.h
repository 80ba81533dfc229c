#pragma once
// Everything the rest of a trial reads, as one plain value: what a snapshot file holds
// (docs/snapshots.md). Taken at an episode boundary: after every generation, and inside one (every
// K episodes, or on a stop request) with the episodes each individual has finished so far.
// Resuming from it and running on gives the same bits as a run that was never stopped.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "evo/individual.h"
#include "rl/learner_state.h"
#include "runfolder/controller_row.h"
#include "runfolder/episode_row.h"
#include "runfolder/failure_row.h"
#include "runfolder/generation_row.h"

namespace erl2d::io {

// One finished episode of the generation in progress: what its rows of generations.csv and
// episodes.csv need once the generation completes.
struct EpisodeDone {
  std::uint64_t episode = 0;       // index in the learner's life (0-based)
  double episode_return = 0;       // sum of unscaled rewards
  float final_x = 0;               // torso x after the last step, m
  std::uint64_t learner_hash = 0;  // hash of the learner state after the episode's update
  std::string failure;             // non-empty: the evaluation failed in this episode (NaN or infinity: where)
  runfolder::Gait gait = {};            // its gait measures (class version 2; version 1 reads as not measured)
};

// The learner of one of an individual's controllers (0 .. controllers_per_body - 1).
struct ControllerLearner {
  std::uint64_t individual = 0;  // individual id
  int controller = 0;            // 0 .. controllers_per_body - 1 (0: the only one of a one-controller trial)
  rl::LearnerState learner;      // its state
};

struct TrialSnapshot {
  std::string config_toml;                   // the resolved config, exactly as exp::to_toml writes it
  std::uint64_t config_hash = 0;             // exp::config_hash of that config (hash of config_toml)
  int trial = 0;                             // trial index within the experiment
  std::uint64_t seed = 0;                    // the trial's seed (seeds[trial])
  int next_generation = 0;                   // generations completed = the generation to run next
  std::uint64_t next_id = 0;                 // id the next new individual gets
  std::vector<evo::Individual> population;   // the individuals of the next generation, in order
  // Every controller's learner, ascending (individual, controller): K per individual (inside a
  // generation: after the episodes each has done). The file keeps controller 0's where
  // one-controller snapshots have it and the others after (snapshot_payload.cpp).
  std::vector<ControllerLearner> learners;
  std::vector<runfolder::GenerationRow> generation_rows;  // generations.csv's rows so far
  std::vector<runfolder::EpisodeRow> episode_rows;        // episodes.csv's rows so far
  std::vector<runfolder::FailureRow> failure_rows;        // failures.csv's rows so far
  // Inside generation next_generation: per evaluation (population index x controllers +
  // controller; with one controller per body, the population index), the episodes finished so
  // far (empty when the snapshot lies between generations).
  std::vector<std::vector<EpisodeDone>> generation_episodes;
  // Several controllers per body (experiment.controllers_per_body; format version 4, and only then):
  int controllers = 1;                                     // controllers per body, K; 1 = none of the below
  std::vector<runfolder::ControllerRow> controller_rows;   // controllers.csv's rows so far
};

// The order of TrialSnapshot::learners: ascending individual, then controller.
inline bool by_individual_and_controller(const ControllerLearner& a, const ControllerLearner& b) {
  return a.individual < b.individual || (a.individual == b.individual && a.controller < b.controller);
}

// The learner of `individual`'s controller `controller`, or null when the snapshot has none.
const rl::LearnerState* find_learner(const TrialSnapshot& s, std::uint64_t individual, int controller = 0);

// Episodes of the generation in progress that are done or will never run (those a failed
// evaluation skips): with `per_individual` episodes each.
std::size_t episodes_in_progress(const TrialSnapshot& s, int per_individual);

// Whether evaluation i (generation_episodes' index) of the generation in progress needs no more
// episodes (all done, or failed).
bool evaluation_finished(const TrialSnapshot& s, std::size_t i, int per_individual);

// Compares every field; fitness by its bits (NaN marks a failed evaluation and equals itself),
// morphologies with morph::Morphology's == (source file and line numbers included).
bool operator==(const TrialSnapshot& a, const TrialSnapshot& b);

}  // namespace erl2d::io
