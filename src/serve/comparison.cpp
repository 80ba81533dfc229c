#include "serve/comparison.h"

#include <cmath>
#include <limits>
#include <filesystem>
#include <span>
#include <map>
#include <set>

#include "report/curve_svg.h"
#include "runfolder/best_of_generation.h"
#include "report/gait_figure.h"

namespace erl2d::serve {
namespace {

Figures figures_of(std::vector<report::TrialTable> trials) {
  Figures f;
  std::erase_if(trials, [](const report::TrialTable& t) { return t.generations == 0; });
  if (trials.empty()) {
    f.error = "no trial has finished a generation yet";
    return f;
  }
  try {
    f.population = report::population_summary(trials);
    f.summary = report::aggregate(std::move(trials));
    f.gait = report::gait_summary(*f.summary);
  } catch (const std::exception& e) {
    f.summary.reset();
    f.error = e.what();
  }
  return f;
}

std::string folder_name(const std::string& dir) {
  std::filesystem::path p = std::filesystem::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

Figures comparison_of(const CatalogState& state) {
  // Unlabelled runs that share a method are told apart by their folder's name.
  std::map<std::string, std::set<int>> runs_of_method;
  for (const RunView& r : state.runs)
    if (r.label.empty())
      for (const TrialView& t : r.trials)
        if (t.table) runs_of_method[t.table->manifest.method].insert(r.index);
  std::vector<report::TrialTable> trials;
  for (const RunView& r : state.runs)
    for (const TrialView& t : r.trials) {
      if (!t.table) continue;
      report::TrialTable copy = *t.table;
      if (!r.label.empty())
        copy.label = r.label;
      else if (runs_of_method[copy.manifest.method].size() > 1)
        copy.label = folder_name(r.dir);
      trials.push_back(std::move(copy));
    }
  return figures_of(std::move(trials));
}

Figures trial_figures(const TrialView& trial) {
  if (!trial.table) {
    Figures f;
    f.error = "the trial has no readable results";
    return f;
  }
  return figures_of({*trial.table});
}

std::optional<report::Figure> figure_of(const Figures& f, std::string_view name) {
  if (!f.summary) return std::nullopt;
  if (name == "report_fitness") return report::curve_figure(*f.summary, report::Quantity::kFitness);
  if (name == "report_return") return report::curve_figure(*f.summary, report::Quantity::kLastReturn);
  if (name == "report_population") return report::population_figure(f.population);
  if (name == "report_body_size") return report::body_size_figure(f.population);
  if (name == "report_lineage") return report::lineage_figure(f.population);
  if (name == "report_gait" && !f.gait.methods.empty()) return report::gait_figure(f.gait);
  return std::nullopt;
}

std::vector<GenerationBest> generation_bests(const report::TrialTable& table) {
  std::vector<GenerationBest> out;
  const std::vector<runfolder::GenerationRow>& rows = table.rows;
  for (std::size_t begin = 0; begin < rows.size();) {
    std::size_t end = begin;
    while (end < rows.size() && rows[end].generation == rows[begin].generation) ++end;
    const std::span<const runfolder::GenerationRow> gen(rows.data() + begin, end - begin);
    double sum = 0;
    int finite = 0;
    for (const runfolder::GenerationRow& r : gen)
      if (std::isfinite(r.fitness)) {
        sum += r.fitness;
        ++finite;
      }
    out.push_back({gen[runfolder::best_of_generation(gen)], finite ? sum / finite : std::numeric_limits<double>::quiet_NaN()});
    begin = end;
  }
  return out;
}

std::vector<std::string> figure_names(const Figures& f) {
  if (!f.summary) return {};
  std::vector<std::string> out = {"report_fitness", "report_return", "report_population", "report_body_size",
                                  "report_lineage"};
  if (!f.gait.methods.empty()) out.push_back("report_gait");
  return out;
}

}  // namespace erl2d::serve
