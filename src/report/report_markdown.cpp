#include "report/report_markdown.h"

#include <fmt/format.h>

#include "report/gait_table.h"
#include "report/markdown_table.h"

namespace erl2d::report {

namespace {

// The gait section: the final best agents' gait per group and per trial, and the figure.
std::string gait_section(const GaitSummary& gait, const std::string& svg) {
  std::string out = "\n## Gait of the final best agents\n\n";
  out += gait_table_markdown(gait);
  out +=
      "\nThe best agents of Table 2.1 (same generation, same rule), described by their last episode, as their fitness "
      "is: the mean torso height above the ground over the episode's steps (m), the fraction of steps the torso "
      "touches the ground, the fraction of steps it is upright, the falls (upright to not upright) and the episodes "
      "the health rule ended inside the rollout. Mean ± sample standard deviation over the trials with gait "
      "measures (Trials counts them). The same numbers per generation are in report_curves.csv.\n";
  if (!gait.notes.empty()) {
    out += "\nNotes:\n\n";
    for (const std::string& n : gait.notes) out += fmt::format("- {}\n", n);
  }
  out += "\n### Per trial\n\n";
  out += gait_per_trial_markdown(gait);
  if (!svg.empty()) out += fmt::format("\n![Best agent's torso height and upright fraction per generation]({})\n", svg);
  return out;
}

}  // namespace

std::string report_markdown(const Summary& summary, const ReportSources& sources, const GaitSummary& gait) {
  std::string dirs;
  for (std::size_t i = 0; i < sources.dirs.size(); ++i) dirs += fmt::format("{}`{}`", i ? ", " : "", sources.dirs[i]);
  std::string out = "# ERL vs RL only: results (thesis Table 2.1 and Figure 2.3)\n\n";
  out += fmt::format("Read from {} ({} trial{}).\n\n", dirs, sources.trials,
                     sources.trials == 1 ? "" : "s");
  out += "## Table 2.1: final results\n\n";
  out += final_table_markdown(summary);
  out +=
      "\nEach value is the mean ± sample standard deviation (n − 1 denominator; 0 for one trial) over the "
      "trials of a method, at the method's final generation (the last one every trial reached), of the best "
      "agent's value. The best agent of a generation is the individual with the highest fitness (failed "
      "individuals, nan, rank lowest; ties go to the lower individual id). Fitness is its final torso x in "
      "metres; the last-episode return is the cumulative reward of its last PPO episode. For rl-only a "
      "generation is a block of as many PPO episodes as an ERL generation has (10 in the thesis). Trials are summed in "
      "order of their index.\n";
  if (!summary.notes.empty()) {
    out += "\nNotes:\n\n";
    for (const std::string& n : summary.notes) out += fmt::format("- {}\n", n);
  }
  if (!summary.comparisons.empty()) {
    out += "\n## Statistical tests\n\n";
    out += comparison_table_markdown(summary);
  }
  out += "\n## Per trial: the best agent at the final generation\n\n";
  out += per_trial_table_markdown(summary);
  if (!gait.methods.empty()) out += gait_section(gait, sources.gait_svg);
  out += "\n## Figure 2.3: per generation, mean ± 1 std over trials\n\n";
  out += fmt::format("![Best agent's last-episode return per generation]({})\n\n", sources.return_svg);
  out += fmt::format("![Best agent's fitness per generation]({})\n", sources.fitness_svg);
  if (!sources.population_svg.empty()) {
    out += "\n## The population\n\n";
    out += "Every individual of every trial, pooled per generation: the median fitness, its quartiles and the best; "
           "the mean body size (segments, motors); and the ancestors of the final best body, each with its fitness "
           "over the generations it lived. Each figure is also written as PNG and PDF beside the SVG.\n\n";
    out += fmt::format("![Population fitness per generation]({})\n\n", sources.population_svg);
    out += fmt::format("![Body size per generation]({})\n\n", sources.body_size_svg);
    out += fmt::format("![Lineage of the final best body]({})\n", sources.lineage_svg);
  }
  out += "\n## Per generation\n";
  for (const MethodSummary& m : summary.methods) {
    out += fmt::format("\n### {} ({} trial{})\n\n", m.method, m.trials.size(), m.trials.size() == 1 ? "" : "s");
    out += curve_table_markdown(m);
  }
  return out;
}

}  // namespace erl2d::report
