#include "report/gait_table.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/markdown_table.h"

namespace erl2d::report {

std::string gait_table_markdown(const GaitSummary& gait) {
  if (gait.methods.empty()) return "";
  const bool labelled = std::any_of(gait.methods.begin(), gait.methods.end(),
                                    [](const MethodGait& m) { return !m.kind.empty() && m.kind != m.method; });
  std::string out =
      labelled ? "| Label | Method | Trials | Generations | Torso height (m) | Torso contact | Upright | Falls | "
                 "Terminations |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n"
               : "| Method | Trials | Generations | Torso height (m) | Torso contact | Upright | Falls | Terminations |\n"
                 "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const MethodGait& m : gait.methods) {
    const std::string trials = static_cast<int>(m.trials.size()) == m.group_trials
                                   ? std::to_string(m.trials.size())
                                   : fmt::format("{} of {}", m.trials.size(), m.group_trials);
    const GaitStats& s = m.final;
    out += fmt::format("| {} |{} {} | {} | {} | {} | {} | {} | {} |\n", m.method,
                       labelled ? fmt::format(" {} |", m.kind) : "", trials, m.generations,
                       mean_pm_std(s.torso_height), mean_pm_std(s.torso_contact), mean_pm_std(s.upright),
                       mean_pm_std(s.falls), mean_pm_std(s.terminations));
  }
  return out;
}

std::string gait_per_trial_markdown(const GaitSummary& gait) {
  if (gait.methods.empty()) return "";
  std::string out =
      "| Method | Trial | Generation | Best individual | Torso height (m) | Torso contact | Upright | Falls | "
      "Terminations |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const MethodGait& m : gait.methods)
    for (std::size_t i = 0; i < m.trials.size(); ++i) {
      const BestAgent& b = m.finals[i];
      out += fmt::format("| {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {} | {} |\n", m.method, m.trials[i],
                         b.generation, b.individual, b.gait.torso_height, b.gait.torso_contact, b.gait.upright,
                         b.gait.falls, b.gait.terminations);
    }
  return out;
}

}  // namespace erl2d::report
