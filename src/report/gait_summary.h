#pragma once
// The gait of the best agents ("Robots that walk"): per group, over its trials, the mean ± std of
// the best agent's gait measures (runfolder/gait_cells.h: the individual's last episode, as its
// fitness is) at the final generation and at every generation. The best agent is Table 2.1's
// (aggregate.h: highest fitness, NaN lowest, ties to the lower id), so the gait describes the
// agents whose fitness the report compares. A best agent read from a file written before erl2d
// measured gaits (NaN and -1) counts in no gait statistic; a group with no measured best agent
// has no entry here, so a report of old runs stays the report it was.
#include <span>
#include <string>
#include <vector>

#include "report/aggregate.h"
#include "report/sample_stats.h"
#include "runfolder/gait_cells.h"

namespace erl2d::report {

// True for a row written since the gait columns (falls, a count, is -1 only when not measured;
// a failed episode can still have a NaN height).
bool gait_measured(const runfolder::Gait& g);

// Each measure over the values given, in their order (mean_std: the fixed summation order).
struct GaitStats {
  MeanStd torso_height;   // mean torso height above the ground, m
  MeanStd torso_contact;  // fraction of steps the torso touches the ground
  MeanStd upright;        // fraction of steps the torso is upright
  MeanStd falls;          // upright -> not upright transitions, count
  MeanStd terminations;   // episodes the health rule ended inside the rollout, count
};
GaitStats gait_stats(std::span<const runfolder::Gait> gaits);

// One generation of a group: over the trials whose best agent there has gait measures (the n).
struct GaitPoint {
  int generation = 0;
  GaitStats stats;
};

struct MethodGait {
  std::string method;             // the group (MethodSummary::method)
  std::string kind;               // its trials' method
  std::size_t index = 0;          // its colour_index among Summary::methods: method_colour(method, index), as every figure
  int group_trials = 0;           // trials in the group, measured or not
  int generations = 0;            // the group's final values are at generation `generations - 1`
  std::vector<int> trials;        // trials whose final best agent has gait measures, ascending
  std::vector<BestAgent> finals;  // those agents, in the order of `trials`
  GaitStats final;                // over `finals`
  std::vector<GaitPoint> curve;   // generation 0 .. longest - 1; points without a measured trial have n 0
};

struct GaitSummary {
  std::vector<MethodGait> methods;      // the groups with a measured final best agent, in summary order
  std::vector<std::string> unmeasured;  // the other groups
  std::vector<std::string> notes;       // groups measured in only some trials
  const MethodGait* find(const std::string& method) const;  // nullptr when the group has no entry
};

GaitSummary gait_summary(const Summary& summary);

// What a report says when no group has gait measures (printed on the terminal only, so that a
// report of old runs writes the files it always wrote).
inline constexpr const char* kGaitNotMeasured =
    "gait: not measured in these runs (made before erl2d measured gaits); no gait table or figure";

}  // namespace erl2d::report
