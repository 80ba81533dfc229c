#pragma once
// An individual's last episode of generation G recomputed from the trial's saved state and checked
// against its record, as erl2d replay and the served trial page show it (exp/replay.h): the
// snapshot of the start of G (snapshots/gen_GGG.bin, or snapshot.prev.bin / snapshot.bin when one
// of them is that state), the individual's body and controller from it, the episode run again
// through the same code as the trial, and its final x, return, learner hash and gait measures
// compared with generations.csv (controllers.csv for a controller of several) as text of the
// shortest round-trip decimals: equal text is equal bits.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/replay.h"
#include "io/snapshot_file.h"
#include "runfolder/generation_row.h"
#include "viz/episode_svg.h"

namespace erl2d::picture {

struct ReplayRequest {
  std::string trial_dir;
  int generation = 0;
  std::int64_t individual = -1;  // -1: the generation's best
  int controller = -1;           // -1: the individual's best controller (the only one when K = 1)
  int every = 4;                 // a frame every `every` rollout steps (>= 1)
};

struct CheckedReplay {
  exp::Config config;            // the trial's, from the snapshot
  std::uint64_t seed = 0;        // the trial's
  std::string snapshot;          // the snapshot file replayed from
  runfolder::GenerationRow row;  // the individual's row of generations.csv
  int controller = 0, controllers = 1, episodes = 1;
  exp::Replay replay;
  // The recomputed last episode and the record, as text.
  std::string final_x, episode_return, learner_hash;
  std::string record_final_x, record_return, record_hash;
  std::string record;            // "generations.csv" or "controllers.csv"
  bool same_record = false;      // final x, return and hash equal the record bit for bit
  bool same_gait = true;         // the gait measures too (true when the record has none to compare)
  std::string gait;              // the recomputed measures in words
  std::string gait_check;        // what the gait comparison found, in words
  std::string episodes_note;     // with resets: how many environment episodes the rollout held ("" without)
  // The frames on the rollout's clock; resets: the frames that start a new environment episode;
  // terminals: the poses a health rule ended one at.
  std::vector<std::vector<sim::LinkState>> poses;
  std::vector<int> steps;
  std::vector<std::size_t> resets, terminals;
  std::vector<std::string> caption;  // what the pictures print under the episode

  bool same() const { return same_record && same_gait; }
};

// What a replay of generation G's individual starts from: its row of generations.csv, the snapshot
// of the start of G, the trial's config, the evaluation task (its body, controller and learner
// before G) and the record that task must reproduce (controllers.csv's row for a controller of
// several). InputError as checked_replay.
struct PreparedReplay {
  io::LoadedSnapshot loaded;
  exp::Config config;
  runfolder::GenerationRow row;
  exp::EvaluationTask task;
  int controllers = 1, best_controller = 0;
  float expect_x = 0;
  double expect_return = 0;
  std::uint64_t expect_hash = 0;
};
PreparedReplay prepare_replay(const ReplayRequest& request,
                              const std::function<void(const exp::Config&)>& before_replay = {});

// Replays `request` (InputError naming the file for a missing generation, individual, controller
// or snapshot). `before_replay`, when set, sees the config before the episode's seconds are
// spent (a caller checks its own options against it); `cancel`: exp/replay.h's.
CheckedReplay checked_replay(const ReplayRequest& request,
                             const std::function<void(const exp::Config&)>& before_replay = {},
                             const exp::PauseFlag* cancel = nullptr);

// The pictures' options for the episode: its clock, resets, final x and caption.
viz::EpisodeSvgOptions episode_options(const CheckedReplay& r);

// The episode as an animated SVG with its caption (erl2d replay -o walk.svg).
std::string replay_svg(const CheckedReplay& r);

}  // namespace erl2d::picture
