#pragma once
// Markdown tables of the best agents' gait (gait_summary.h), in the style of Table 2.1: every
// statistic "mean ± std" with 3 decimals over the group's trials with gait measures.
#include <string>

#include "report/gait_summary.h"

namespace erl2d::report {

// | Method | Trials | Generations | Torso height (m) | Torso contact | Upright | Falls | Terminations |,
// one row per measured group at its final generation (the one Table 2.1 reports); Trials is
// "n of N" when only n of the group's N trials have gait measures. A Label column first when a
// group is labelled, as in Table 2.1. "" when no group has gait measures.
std::string gait_table_markdown(const GaitSummary& gait);

// | Method | Trial | Generation | Best individual | Torso height (m) | ... |: each measured
// trial's final best agent. "" when no group has gait measures.
std::string gait_per_trial_markdown(const GaitSummary& gait);

}  // namespace erl2d::report
