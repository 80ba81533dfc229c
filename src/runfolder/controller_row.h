#pragma once
// One row of controllers.csv (written only when experiment.controllers_per_body > 1): one
// training episode of one of an individual's controllers, and whether that controller was the
// individual's best in its generation (the one generations.csv and episodes.csv report).
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "runfolder/column.h"

namespace erl2d::runfolder {

struct ControllerRow {
  int generation = 0;             // generation the episode belongs to
  std::uint64_t individual = 0;   // individual id
  int controller = 0;             // which of its controllers, 0 .. controllers_per_body - 1
  std::uint64_t episode = 0;      // index in that controller's life, from 0
  float final_x = 0;              // torso x after the last step, m; NaN for a failed episode
  double episode_return = 0;      // sum of unscaled rewards
  std::uint64_t learner_hash = 0; // hash of the controller's learner after the episode's update
  int best = 0;                   // 1 when this controller was the individual's best in the generation, else 0
};

inline constexpr int kControllerRowVersion = 1;  // the highest `since` below

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, ControllerRow>  // ControllerRow or const ControllerRow
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "generation", .min = 0}, r.generation);
  v(Column{.name = "individual"}, r.individual);
  v(Column{.name = "controller", .min = 0}, r.controller);
  v(Column{.name = "episode"}, r.episode);
  v(Column{.name = "final_x"}, r.final_x);
  v(Column{.name = "episode_return"}, r.episode_return);
  v(Column{.name = "learner_hash", .format = CellFormat::kHex64}, r.learner_hash);
  v(Column{.name = "best", .min = 0}, r.best);
}

}  // namespace erl2d::runfolder
