#pragma once
// The numbers and figures a page shows, from the trials the catalogue read: per trial (its best
// agent's curves, its population, body size, lineage and gait) and across every group of trials
// (the report's Table 2.1, its tests and figures, erl2d report's numbers exactly).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/aggregate.h"
#include "report/figure.h"
#include "report/gait_summary.h"
#include "report/population.h"
#include "serve/catalog.h"

namespace erl2d::serve {

struct Figures {
  std::optional<report::Summary> summary;  // absent when no trial has a finished generation
  report::PopulationSummary population;
  report::GaitSummary gait;
  std::string error;                       // why there is no summary
};

// The trials of every run, grouped as erl2d report groups them: a run given with --label NAME
// under NAME, the others by their method (by their folder's name when two runs share one).
Figures comparison_of(const CatalogState& state);

// One trial alone.
Figures trial_figures(const TrialView& trial);

// The figure `name` (request_path.h's is_figure_name) of `f`, nullopt when it has none (no gait
// measures, no summary).
std::optional<report::Figure> figure_of(const Figures& f, std::string_view name);

// Per generation of a trial (index = generation): its best row (runfolder/best_of_generation.h)
// and the mean of its finite fitnesses (NaN when none is). One pass over the rows, which a trial
// table holds generation by generation.
struct GenerationBest {
  runfolder::GenerationRow best;
  double mean_fitness = 0;
};
std::vector<GenerationBest> generation_bests(const report::TrialTable& table);

// Which figures `f` has, in the order a page shows them.
std::vector<std::string> figure_names(const Figures& f);

}  // namespace erl2d::serve
