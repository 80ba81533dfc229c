#pragma once
// Markdown tables of a summary: the thesis' Table 2.1 and the per-generation numbers behind
// Figure 2.3. Every value is "mean ± std" with 3 decimals.
#include <string>

#include "report/aggregate.h"

namespace erl2d::report {

// | Method | Trials | Generations | Fitness (final x, m) | Last-episode return |, one row per
// method in summary order, at each method's final generation (the last every trial reached).
std::string final_table_markdown(const Summary& summary);

// | Generation | Trials | Fitness (final x, m) | Last-episode return |, one row per generation.
std::string curve_table_markdown(const MethodSummary& method);

// Per pair of methods, per quantity: both means, their difference, Welch's t-test and the
// Mann-Whitney U test (two-sided p-values), Cohen's d and the rank-biserial correlation; then a
// line saying which form of the U test was used; then the paired table where methods pair by seed.
// "" when the summary has no comparison.
std::string comparison_table_markdown(const Summary& summary);

// The comparisons whose methods pair by seed (MethodComparison::paired_*): per quantity the number
// of pairs, the mean difference, the paired t-test and Wilcoxon's signed-rank test, with what they
// are. "" when no comparison pairs.
std::string paired_table_markdown(const Summary& summary);

// | Method | Trial | Best individual | Segments | Fitness | Last-episode return |: each trial's
// best agent at its method's final generation.
std::string per_trial_table_markdown(const Summary& summary);

// A p-value as printed: 4 decimals, or 3 significant digits in scientific form below 0.001.
std::string p_value_text(double p);

// "mean ± std" with 3 decimals ("nan ± nan" when a value is missing).
std::string mean_pm_std(const MeanStd& s);

}  // namespace erl2d::report
