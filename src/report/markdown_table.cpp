#include "report/markdown_table.h"

#include <fmt/format.h>

namespace erl2d::report {

std::string mean_pm_std(const MeanStd& s) { return fmt::format("{:.3f} ± {:.3f}", s.mean, s.std); }

std::string final_table_markdown(const Summary& summary) {
  std::string out =
      "| Method | Trials | Generations | Fitness (final x, m) | Last-episode return |\n"
      "|---|---:|---:|---:|---:|\n";
  for (const MethodSummary& m : summary.methods) {
    const GenerationStats& f = m.final_stats();
    // Uneven trials: the count every trial reached, and how far the longest went.
    const std::string gens = m.common_generations == m.longest_generations
                                 ? std::to_string(m.common_generations)
                                 : fmt::format("{} (of up to {})", m.common_generations, m.longest_generations);
    out += fmt::format("| {} | {} | {} | {} | {} |\n", m.method, m.trials.size(), gens, mean_pm_std(f.fitness),
                       mean_pm_std(f.last_return));
  }
  return out;
}

std::string curve_table_markdown(const MethodSummary& method) {
  std::string out =
      "| Generation | Trials | Fitness (final x, m) | Last-episode return |\n"
      "|---:|---:|---:|---:|\n";
  for (const GenerationStats& g : method.curve)
    out += fmt::format("| {} | {} | {} | {} |\n", g.generation, g.trials, mean_pm_std(g.fitness),
                       mean_pm_std(g.last_return));
  return out;
}

}  // namespace erl2d::report
