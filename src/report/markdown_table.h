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

// "mean ± std" with 3 decimals ("nan ± nan" when a value is missing).
std::string mean_pm_std(const MeanStd& s);

}  // namespace erl2d::report
