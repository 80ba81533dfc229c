#pragma once
// Which of an individual's K controllers is its best (experiment.controllers_per_body): the one
// whose fitness (torso x at the end of its last episode) is highest; a failed controller (NaN)
// ranks below every number; equal fitnesses (+0 and -0 included) go to the lower controller
// index. The individual's fitness, its row of generations.csv and what it carries into the next
// generation are that controller's.
#include <span>

namespace erl2d::exp {

// Index of the best of `fitness` (one value per controller, at least one; NaN = failed).
int best_controller(std::span<const double> fitness);

}  // namespace erl2d::exp
