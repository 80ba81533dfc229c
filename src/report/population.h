#pragma once
// Population-level pictures of a report: every individual of every generation, not only the
// best. Per method and generation over the individuals of all its trials (pooled): the median
// and quartiles of fitness and the best; the mean body size (segments, motors). And the lineage
// of the final best body: its ancestors back to the initial population, with their fitness.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/figure.h"
#include "report/trial_table.h"

namespace erl2d::report {

struct PopulationPoint {
  int generation = 0;
  int trials = 0;       // trials that reached this generation
  int individuals = 0;  // individuals with a fitness (failed evaluations, NaN, left out)
  int failed = 0;       // individuals whose evaluation failed
  double q1 = 0, median = 0, q3 = 0, best = 0;  // fitness, m (linear-interpolated quartiles); NaN when individuals == 0
  double segments = 0, motors = 0;              // means over every individual (failed ones too)
  int min_segments = 0, max_segments = 0;
};

struct MethodPopulation {
  std::string method;  // the group's name: its trials' label, or their method
  std::string kind;    // the method of its trials
  int trials = 0;
  std::vector<PopulationPoint> curve;  // generation 0 .. longest - 1
};

struct Ancestor {
  std::uint64_t individual = 0;
  std::int64_t parent = -1;
  int born = 0;                       // first generation it appears in
  int segments = 0, motors = 0;
  std::vector<int> generations;       // every generation it was evaluated in, ascending
  std::vector<double> fitness;        // its fitness there (NaN: failed)
};

struct Lineage {
  std::string folder, method;
  int trial = 0;
  int generation = 0;               // the trial's last generation
  std::vector<Ancestor> ancestors;  // oldest first; the last is the final best itself
  std::vector<int> others_generation;    // every other individual of the trial (the grey cloud)
  std::vector<double> others_fitness;
};

struct PopulationSummary {
  std::vector<MethodPopulation> methods;  // in the report's method order
  std::optional<Lineage> lineage;         // of the best final body over all trials; none without a finite fitness
};

PopulationSummary population_summary(const std::vector<TrialTable>& trials);

// report_population: fitness median, quartile band and best per generation, per method.
Figure population_figure(const PopulationSummary& p);
// report_body_size: mean segments (solid) and motors (dashed) per generation, per method.
Figure body_size_figure(const PopulationSummary& p);
// report_lineage: the final best body's ancestors, each with its fitness over the generations it lived.
Figure lineage_figure(const PopulationSummary& p);

}  // namespace erl2d::report
