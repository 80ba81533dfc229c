#pragma once
// Pictures as files: the report's figures in every format (picture/figure_bytes.h), each written
// atomically, and where a picture goes when the command line names none.
#include <filesystem>
#include <string>
#include <vector>

#include "report/aggregate.h"
#include "report/figure.h"
#include "report/gait_summary.h"
#include "report/population.h"

namespace erl2d::cli {

// A picture's path: `out` when given, else out/`name` (out/ is ignored by git); its folder is
// created. RuntimeError when it cannot be.
std::string picture_path(const std::string& out, const std::string& name);

// Writes DIR/NAME.png and DIR/NAME.pdf of each figure, and DIR/NAME.svg when `svg`; the paths written.
std::vector<std::string> write_figure_files(const std::filesystem::path& dir, const std::vector<report::Figure>& figures,
                                            bool svg);

// What erl2d report adds to its SVG curves: report_return and report_fitness as PNG and PDF, and
// report_population, report_body_size and report_lineage as SVG, PNG and PDF; and report_gait as
// SVG, PNG and PDF when some group has gait measures (none otherwise: old runs, the old files).
std::vector<std::string> write_report_figures(const std::filesystem::path& dir, const report::Summary& summary,
                                              const report::PopulationSummary& population,
                                              const report::GaitSummary& gait);

}  // namespace erl2d::cli
