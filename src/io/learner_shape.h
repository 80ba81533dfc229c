#pragma once
// The shape check of a learner read from bytes (private to io): a learner whose parts disagree
// in shape would fail deep inside nn later, so a reader refuses it at once.
#include <string>

#include "rl/learner_state.h"

namespace erl2d::io {

// What is wrong with the shapes of `s` (its actor, critic, log_std, Adam moments and running
// statistics against its observation and action widths), or "" when nothing is.
std::string learner_shape_problem(const rl::LearnerState& s);

}  // namespace erl2d::io
