#pragma once
// From trials to the thesis' numbers: per trial and generation the best agent (highest
// fitness), then per method and generation the mean and sample std over trials.
#include <optional>
#include <string>
#include <vector>

#include "report/paired_test.h"
#include "report/sample_stats.h"
#include "report/trial_table.h"
#include "report/two_sample_test.h"

namespace erl2d::report {

// The best agent of one generation of one trial.
struct BestAgent {
  int generation = 0;      // generation index
  int individual = 0;      // its id
  int segments = 0;        // its body's segments
  double fitness = 0;      // its fitness, final torso x, m (NaN when every individual failed)
  double last_return = 0;  // its last episode's cumulative reward
  runfolder::Gait gait;    // its last episode's gait measures (NaN and -1: not measured, a file before them)
};

// Highest fitness wins; NaN ranks below every number; ties go to the lower individual id.
std::vector<BestAgent> best_per_generation(const TrialTable& trial);

// One point of a method's curve.
struct GenerationStats {
  int generation = 0;   // generation index
  int trials = 0;       // trials that reached this generation (the n of both statistics)
  MeanStd fitness;      // over those trials, of the best agent's fitness, m
  MeanStd last_return;  // over those trials, of the best agent's last-episode return
};

struct MethodSummary {
  std::string method;                  // the group's name: its trials' label, or their method when unlabelled
  std::string kind;                    // the method of its trials (erl, rl-only, ...) from the manifests
  std::vector<int> trials;             // trial indices that count, ascending (the summation order)
  std::vector<std::string> seeds;      // per trial (order of `trials`), its seed as its manifest writes it
  std::vector<int> incomplete;         // those of them whose manifest says complete false
  std::vector<GenerationStats> curve;  // generation 0 .. longest - 1
  std::vector<BestAgent> finals;       // per trial (order of `trials`), its best agent at generation common - 1
  std::vector<std::vector<BestAgent>> bests;  // per trial (order of `trials`), its best agent of every generation
  int common_generations = 0;          // generations every trial reached: final values are at common - 1
  int longest_generations = 0;         // generations the longest trial reached
  const GenerationStats& final_stats() const { return curve[static_cast<std::size_t>(common_generations - 1)]; }
};

// Two methods' final values compared (the thesis' question: does a beat b?).
struct MethodComparison {
  std::string a, b;           // method names, a before b in summary order
  TwoSampleTest fitness;      // best agent's final fitness, a vs b
  TwoSampleTest last_return;  // best agent's final last-episode return, a vs b
  // When the two pair by seed (the same trial indices, each trial's seed the same in both, at
  // least two trials): trial k of a against trial k of b. Otherwise empty.
  std::optional<PairedTest> paired_fitness, paired_return;
};

struct Summary {
  std::vector<MethodSummary> methods;  // "erl", "rl-only", then others alphabetically
  std::vector<MethodComparison> comparisons;  // every pair of methods (i < j in `methods`) whose finals have no NaN
  std::vector<std::string> notes;      // what a reader must know: uneven lengths, running trials, left-out rows
};

// Groups by label (TrialTable::label, else the method), orders trials by index, and aggregates.
// InputError when one (group, trial) appears twice (naming both folders), when one label holds
// trials of two methods, or when there is no trial with a finished generation.
Summary aggregate(std::vector<TrialTable> trials);

}  // namespace erl2d::report
