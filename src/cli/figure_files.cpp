#include "cli/figure_files.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/file_io.h"
#include "picture/figure_bytes.h"
#include "report/curve_svg.h"
#include "report/gait_figure.h"

namespace erl2d::cli {

std::vector<std::string> write_figure_files(const std::filesystem::path& dir, const std::vector<report::Figure>& figures,
                                            bool svg) {
  std::vector<std::string> written;
  for (const report::Figure& f : figures)
    for (const picture::FigureFormat format : {picture::FigureFormat::kSvg, picture::FigureFormat::kPng,
                                               picture::FigureFormat::kPdf}) {
      if (format == picture::FigureFormat::kSvg && !svg) continue;
      written.push_back((dir / f.name).string() + picture::figure_extension(format));
      write_file_atomically(written.back(), picture::figure_bytes(f, format));
    }
  return written;
}

std::string picture_path(const std::string& out, const std::string& name) {
  const std::string path = out.empty() ? "out/" + name : out;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create the folder {}: {}", path, parent.string(), ec.message()));
  return path;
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
