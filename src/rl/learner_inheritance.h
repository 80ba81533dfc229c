#pragma once
// A trained learner moved onto a changed body: the core of Lamarckian inheritance
// (experiment.inheritance = "lamarckian", docs/evolution.md "Inheritance").
//
// A body's observation and action vectors list its hinges and motors; a child body keeps some
// of its parent's, loses some and gains some, and the ones it keeps may sit at other places.
// EntrySource says, for each entry of the child's vector, which entry of the parent's vector is
// the same signal (-1: a new one). inherit_learner then builds the child's learner from the
// parent's trained one, tensor by tensor:
//   - the first layer of actor and critic: column c is the parent's column source[c]; a new
//     input's column is the fresh learner's;
//   - the actor's last layer and log_std: row r is the parent's row action_source[r]; a new
//     motor's row is the fresh learner's; hidden layers and the critic's output are the parent's;
//   - Adam's moments move exactly as the parameters they belong to (new entries: the fresh
//     learner's zeros); its step count and beta powers are the parent's;
//   - the observation normaliser's mean and variance move by observation entry (new entries:
//     the fresh 0 and 1), its sample count is the parent's; the reward scaler is the parent's;
//   - the streams (actions, minibatches) and every part an algorithm adds (LearnerState::parts)
//     are the fresh learner's, so a child never replays its parent's noise; the episode count is
//     0, a new life.
// The fresh learner is the one the child would get without inheritance (its own streams), so a
// child that keeps nothing of its parent's signals gets its parent's hidden layers only.
#include <vector>

#include "rl/learner_state.h"

namespace erl2d::rl {

// One per entry of the child's vector: the parent's index of the same signal, or -1.
using EntrySource = std::vector<int>;

// The child's learner: `fresh` (made for the child's widths, by the same algorithm and config
// as `parent`) with the parent's trained values moved in as above. Throws std::invalid_argument
// when the sources do not fit the two states, or the hidden layers differ (another config).
LearnerState inherit_learner(const LearnerState& parent, const LearnerState& fresh, const EntrySource& obs_source,
                             const EntrySource& action_source);

}  // namespace erl2d::rl
