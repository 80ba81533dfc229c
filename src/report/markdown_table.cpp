#include "report/markdown_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace erl2d::report {

std::string mean_pm_std(const MeanStd& s) { return fmt::format("{:.3f} ± {:.3f}", s.mean, s.std); }

std::string final_table_markdown(const Summary& summary) {
  std::string out =
      "| Method | Trials | Generations | Fitness (final x, m) | Last-episode return |\n"
      "|---|---:|---:|---:|---:|\n";
  // Labelled groups (erl2d report --label) name their method in a column of its own.
  const bool labelled = std::any_of(summary.methods.begin(), summary.methods.end(),
                                    [](const MethodSummary& m) { return !m.kind.empty() && m.kind != m.method; });
  if (labelled)
    out = "| Label | Method | Trials | Generations | Fitness (final x, m) | Last-episode return |\n"
          "|---|---|---:|---:|---:|---:|\n";
  for (const MethodSummary& m : summary.methods) {
    const GenerationStats& f = m.final_stats();
    // Uneven trials: the count every trial reached, and how far the longest went.
    const std::string gens = m.common_generations == m.longest_generations
                                 ? std::to_string(m.common_generations)
                                 : fmt::format("{} (of up to {})", m.common_generations, m.longest_generations);
    out += fmt::format("| {} |{} {} | {} | {} | {} |\n", m.method, labelled ? fmt::format(" {} |", m.kind) : "",
                       m.trials.size(), gens, mean_pm_std(f.fitness), mean_pm_std(f.last_return));
  }
  return out;
}

std::string p_value_text(double p) { return p >= 0.001 || std::isnan(p) ? fmt::format("{:.4f}", p) : fmt::format("{:.2e}", p); }

std::string comparison_table_markdown(const Summary& summary) {
  if (summary.comparisons.empty()) return "";
  std::string out =
      "| Comparison | Quantity | Mean a | Mean b | a − b | Welch's t (df) | p (Welch) | Cohen's d | Mann-Whitney U | "
      "p (U) | Rank-biserial r |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  bool exact = false, approx = false, too_few = false;
  for (const MethodComparison& c : summary.comparisons) {
    too_few = too_few || c.fitness.n_a < 2 || c.fitness.n_b < 2;
    for (const auto& [name, t] : {std::pair<const char*, const TwoSampleTest&>{"Fitness (final x, m)", c.fitness},
                                  {"Last-episode return", c.last_return}}) {
      out += fmt::format("| {} vs {} (n = {}, {}) | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} ({:.1f}) | {} | {:.3f} | {:.1f} | "
                         "{} | {:.3f} |\n",
                         c.a, c.b, t.n_a, t.n_b, name, t.mean_a, t.mean_b, t.mean_diff, t.welch_t, t.welch_df,
                         p_value_text(t.welch_p), t.cohens_d, t.u, p_value_text(t.mwu_p), t.rank_biserial);
      (t.mwu_exact ? exact : approx) = true;
    }
  }
  out += "\nTwo-sided tests of a against b over the trials' final best agents. Welch's t-test does not assume equal "
         "variances; Cohen's d divides the difference by the pooled sample standard deviation. U counts the pairs "
         "(trial of a, trial of b) where a's value is larger, ties counting one half; the rank-biserial correlation is "
         "2U / (n_a n_b) − 1 (1: every trial of a above every trial of b). ";
  out += exact && approx ? "The U test's p-value is exact where a sample has at most 8 values and no ties, and otherwise "
                           "from the normal approximation with tie and continuity corrections."
         : exact ? "The U test's p-value is exact (a sample of at most 8 values, no ties)."
                 : "The U test's p-value is from the normal approximation with tie and continuity corrections.";
  if (too_few) out += " A test needs at least two trials of each method: with fewer, its entries are nan.";
  out += " Distributions from Boost.Math; the same numbers as SciPy's ttest_ind(a, b, equal_var=False) and "
         "mannwhitneyu(a, b).\n";
  out += paired_table_markdown(summary);
  return out;
}

std::string paired_table_markdown(const Summary& summary) {
  std::string rows;
  bool exact = false, approx = false;
  for (const MethodComparison& c : summary.comparisons) {
    if (!c.paired_fitness) continue;
    for (const auto& [name, t] : {std::pair<const char*, const PairedTest&>{"Fitness (final x, m)", *c.paired_fitness},
                                  {"Last-episode return", *c.paired_return}}) {
      rows += fmt::format("| {} vs {} | {} | {} | {:.3f} | {:.3f} ({}) | {} | {:.1f} | {} |\n", c.a, c.b, name, t.n,
                          t.mean_diff, t.t, t.df, p_value_text(t.t_p), t.w, p_value_text(t.w_p));
      (t.w_exact ? exact : approx) = true;
    }
  }
  if (rows.empty()) return "";
  std::string out =
      "\nPaired by seed: trial k of a and trial k of b ran from the same seed, so each trial of a has a twin in b "
      "that drew the same random numbers (for the two methods of one experiment, such as the thesis' ERL and RL only, "
      "the same generation 0), and the two can be compared trial by trial.\n\n"
      "| Paired comparison | Quantity | Pairs | Mean of a − b | Paired t (df) | p (t) | Wilcoxon W | p (W) |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|\n" +
      rows;
  out += "\nTwo-sided tests of the differences a − b, pair by pair. The paired t-test is the t-test of the differences "
         "against 0. W is the smaller of the sums of the ranks of the positive and of the negative differences (ranks "
         "of their sizes, ties averaged, zero differences left out). ";
  out += exact && approx ? "W's p-value is exact where there are at most 50 pairs and no zero difference, and otherwise "
                           "from the normal approximation with the tie correction."
         : exact ? "W's p-value is exact (at most 50 pairs, no zero difference)."
                 : "W's p-value is from the normal approximation with the tie correction.";
  out += " The same numbers as SciPy's ttest_rel(a, b) and wilcoxon(a, b).\n";
  return out;
}

std::string per_trial_table_markdown(const Summary& summary) {
  std::string out =
      "| Method | Trial | Generation | Best individual | Segments | Fitness (final x, m) | Last-episode return |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const MethodSummary& m : summary.methods)
    for (std::size_t i = 0; i < m.trials.size(); ++i) {
      const BestAgent& b = m.finals[i];
      out += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} |\n", m.method, m.trials[i], b.generation,
                         b.individual, b.segments, b.fitness, b.last_return);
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
