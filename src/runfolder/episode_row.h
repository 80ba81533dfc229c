#pragma once
// One row of episodes.csv: one training episode of one individual.
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "runfolder/column.h"
#include "runfolder/gait_cells.h"

namespace erl2d::runfolder {

struct EpisodeRow {
  int generation = 0;             // generation the episode belongs to
  std::uint64_t individual = 0;   // individual id
  std::uint64_t episode = 0;      // index in the learner's life, from 0
  float final_x = 0;              // torso x after the last step, m; NaN for a failed episode
  double episode_return = 0;      // sum of unscaled rewards
  std::uint64_t learner_hash = 0; // hash of the learner after the episode's update
  // Gait measures over the episode's steps (version 2; gait_cells.h).
  Gait gait = {};
};

inline constexpr int kEpisodeRowVersion = 2;  // the highest `since` below

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, EpisodeRow>  // EpisodeRow or const EpisodeRow
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "generation", .min = 0}, r.generation);
  v(Column{.name = "individual"}, r.individual);
  v(Column{.name = "episode"}, r.episode);
  v(Column{.name = "final_x"}, r.final_x);
  v(Column{.name = "episode_return"}, r.episode_return);
  v(Column{.name = "learner_hash", .format = CellFormat::kHex64}, r.learner_hash);
  visit_gait_columns(r.gait, 2, v);
}

}  // namespace erl2d::runfolder
