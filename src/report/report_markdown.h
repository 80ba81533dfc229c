#pragma once
// The whole report.md: Table 2.1, what its numbers are, notes, links to the figures, and the
// per-generation numbers behind Figure 2.3; and, when some group has gait measures, the gait
// of the final best agents (gait_table.h) with its figure. Without gait measures the document
// is, byte for byte, what erl2d wrote before it measured gaits.
#include <string>
#include <vector>

#include "report/aggregate.h"
#include "report/gait_summary.h"

namespace erl2d::report {

struct ReportSources {
  std::vector<std::string> dirs;  // the folders named on the command line, as given
  int trials = 0;                 // trials read from them (trial folders or golden trials)
  std::string return_svg;         // file name of the return figure, relative to report.md
  std::string fitness_svg;        // file name of the fitness figure, relative to report.md
  std::string population_svg;     // the population figures (report/population.h), relative; empty = none
  std::string body_size_svg;
  std::string lineage_svg;
  std::string gait_svg;           // the gait figure (report/gait_figure.h), relative; empty = none
};

std::string report_markdown(const Summary& summary, const ReportSources& sources, const GaitSummary& gait = {});

}  // namespace erl2d::report
