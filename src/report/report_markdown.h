#pragma once
// The whole report.md: Table 2.1, what its numbers are, notes, links to the figures, and the
// per-generation numbers behind Figure 2.3.
#include <string>
#include <vector>

#include "report/aggregate.h"

namespace erl2d::report {

struct ReportSources {
  std::vector<std::string> dirs;  // the folders named on the command line, as given
  int trials = 0;                 // trials read from them (trial folders or golden trials)
  std::string return_svg;         // file name of the return figure, relative to report.md
  std::string fitness_svg;        // file name of the fitness figure, relative to report.md
  std::string population_svg;     // the population figures (report/population.h), relative; empty = none
  std::string body_size_svg;
  std::string lineage_svg;
};

std::string report_markdown(const Summary& summary, const ReportSources& sources);

}  // namespace erl2d::report
