#include "cli/figure_files.h"

#include "core/file_io.h"
#include "raster/cairo_canvas.h"
#include "report/curve_svg.h"
#include "report/gait_figure.h"

namespace erl2d::cli {

std::vector<std::string> write_figure_files(const std::filesystem::path& dir, const std::vector<report::Figure>& figures,
                                            bool svg) {
  std::vector<std::string> written;
  for (const report::Figure& f : figures) {
    const std::filesystem::path stem = dir / f.name;
    if (svg) {
      written.push_back(stem.string() + ".svg");
      write_file_atomically(written.back(), report::figure_svg(f));
    }
    written.push_back(stem.string() + ".png");
    write_file_atomically(written.back(), raster::render_png(f.width, f.height, f.draw, kPngScale));
    written.push_back(stem.string() + ".pdf");
    write_file_atomically(written.back(), raster::render_pdf(f.width, f.height, f.draw));
  }
  return written;
}

std::vector<std::string> write_report_figures(const std::filesystem::path& dir, const report::Summary& summary,
                                              const report::PopulationSummary& population,
                                              const report::GaitSummary& gait) {
  std::vector<std::string> written =
      write_figure_files(dir,
                         {report::curve_figure(summary, report::Quantity::kLastReturn),
                          report::curve_figure(summary, report::Quantity::kFitness)},
                         false);
  for (std::string& p : write_figure_files(dir,
                                           {report::population_figure(population), report::body_size_figure(population),
                                            report::lineage_figure(population)},
                                           true))
    written.push_back(std::move(p));
  if (!gait.methods.empty())
    for (std::string& p : write_figure_files(dir, {report::gait_figure(gait)}, true)) written.push_back(std::move(p));
  return written;
}

}  // namespace erl2d::cli
