#pragma once
// The report's numbers as tidy CSV for pandas, R or a spreadsheet (one observation per row,
// every float in its shortest round-trip decimal, "nan" for NaN):
//   report_curves.csv  label,generation,quantity,mean,std,n,min,max   (Figure 2.3's points)
//   report_table.csv   label,method,trials,generations,quantity,mean,std,n,min,max   (Table 2.1)
// quantity is "fitness" (the best agent's final torso x, m) or "last_return" (its last-episode
// return); the statistics are over trials, as in report.md. A group with gait measures
// (gait_summary.h) adds, after those two, rows of its best agent's gait: "torso_height" (m),
// "torso_contact", "upright" (fractions), "falls" and "terminations" (counts), n counting the
// trials with gait measures. Groups without them add nothing: old runs give the old files.
#include <string>

#include "report/aggregate.h"
#include "report/gait_summary.h"

namespace erl2d::report {

std::string curves_csv(const Summary& summary, const GaitSummary& gait = {});
std::string table_csv(const Summary& summary, const GaitSummary& gait = {});

}  // namespace erl2d::report
