// erl2d report DIR... [-o OUTDIR]: the thesis' Table 2.1 (Markdown) and Figure 2.3 (SVG) from
// the trial folders a run wrote.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.h"
#include "core/error.h"
#include "core/file_io.h"
#include "report/aggregate.h"
#include "report/curve_svg.h"
#include "report/markdown_table.h"
#include "report/report_markdown.h"
#include "report/trial_folders.h"
#include "report/trial_table.h"

namespace erl2d::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> dirs;  // trial or run folders
  std::string out;                // output folder; empty = the first of dirs
};

int run_report(const ReportArgs& a) {
  namespace fs = std::filesystem;
  const std::vector<std::string> folders = report::find_trial_folders(a.dirs);
  std::vector<report::TrialTable> trials;
  for (const std::string& f : folders) trials.push_back(report::read_trial(f));
  const report::Summary summary = report::aggregate(std::move(trials));

  const fs::path out = a.out.empty() ? fs::path(a.dirs.front()) : fs::path(a.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create the output folder: {}", out.string(), ec.message()));
  report::ReportSources src;
  src.dirs = a.dirs;
  src.trial_folders = static_cast<int>(folders.size());
  src.return_svg = "report_return.svg";
  src.fitness_svg = "report_fitness.svg";
  const std::string md = (out / "report.md").string(), ret = (out / src.return_svg).string(),
                    fit = (out / src.fitness_svg).string();
  write_file_atomically(ret, report::curve_svg(summary, report::Quantity::kLastReturn));
  write_file_atomically(fit, report::curve_svg(summary, report::Quantity::kFitness));
  write_file_atomically(md, report::report_markdown(summary, src));

  fmt::print("{}", report::final_table_markdown(summary));
  for (const std::string& n : summary.notes) fmt::print("note: {}\n", n);
  fmt::print("wrote {}, {}, {} ({} trial folders)\n", md, ret, fit, folders.size());
  return 0;
}

}  // namespace

Run setup_report(CLI::App& sub) {
  auto a = std::make_shared<ReportArgs>();
  sub.add_option("dirs", a->dirs, "Trial folders (with manifest.json) or run folders (with trial_* subfolders)")
      ->required();
  sub.add_option("-o,--output", a->out,
                 "Folder for report.md, report_return.svg, report_fitness.svg (default: the first DIR)");
  return [a] { return run_report(*a); };
}

}  // namespace erl2d::cli
