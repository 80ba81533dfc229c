// erl2d report DIR... [-o OUTDIR] [--trials LIST]: the thesis' Table 2.1 (Markdown), the
// statistical tests between methods and Figure 2.3 (SVG), from the trial folders a run wrote or
// from a golden set (golden/thesis/), which holds the same numbers.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "cli/commands.h"
#include "cli/figure_files.h"
#include "core/error.h"
#include "core/file_io.h"
#include "exp/seed_list.h"
#include "golden/golden_set.h"
#include "report/aggregate.h"
#include "report/curve_svg.h"
#include "report/markdown_table.h"
#include "report/population.h"
#include "report/report_markdown.h"
#include "report/trial_folders.h"
#include "report/trial_table.h"
#include "runfolder/run_plan.h"
#include "runfolder/trial_files.h"

namespace erl2d::cli {
namespace {

namespace fs = std::filesystem;

// The plan of a run folder (DIR/run.json), none for a trial folder or a run folder without one.
std::optional<runfolder::RunPlan> run_folder_plan(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(fs::path(dir) / runfolder::kManifestFile, ec) || !runfolder::has_run_plan(dir)) return std::nullopt;
  return runfolder::read_run_plan(dir);
}

std::string trial_dir(const std::string& dir, int trial) {
  return (fs::path(dir) / runfolder::trial_folder_name(trial)).string();
}

// Planned trials whose folder has a manifest, i.e. that have started.
int planned_present(const runfolder::RunPlan& plan, const std::string& dir) {
  std::error_code ec;
  return static_cast<int>(std::count_if(plan.trials.begin(), plan.trials.end(), [&](const runfolder::PlannedTrial& t) {
    return fs::exists(fs::path(trial_dir(dir, t.trial)) / runfolder::kManifestFile, ec);
  }));
}

// Trial indices as "0, 2, 5-7".
std::string index_ranges(const std::vector<int>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    out += fmt::format("{}{}", out.empty() ? "" : ", ", i == j ? fmt::format("{}", v[i]) : fmt::format("{}-{}", v[i], v[j]));
    i = j + 1;
  }
  return out;
}

// "RUN: 12 of 20 planned trials present (9 complete); not started: 12-19", from the plan and
// the trials read from RUN (trials[first..]).
std::string planned_line(const runfolder::RunPlan& plan, const std::string& dir, const std::vector<report::TrialTable>& trials,
                         std::size_t first) {
  std::vector<int> missing;
  int present = 0, complete = 0;
  for (const runfolder::PlannedTrial& t : plan.trials) {
    const auto it = std::find_if(trials.begin() + static_cast<std::ptrdiff_t>(first), trials.end(),
                                 [&](const report::TrialTable& r) { return r.manifest.trial == t.trial; });
    if (it == trials.end()) {
      missing.push_back(t.trial);
      continue;
    }
    ++present;
    complete += it->manifest.complete ? 1 : 0;
  }
  std::string line = fmt::format("{}: {} of {} planned trials present ({} complete)", dir, present, plan.trials.size(),
                                 complete);
  if (!missing.empty())
    line += fmt::format("; not started: {} (`erl2d resume {}` starts them)", index_ranges(missing), dir);
  return line;
}

struct ReportArgs {
  std::vector<std::string> dirs;  // trial or run folders
  std::string out;                // output folder; empty = the first of dirs
  std::string trials;             // trial indices to keep ("0-9"); empty = all
};

int run_report(const ReportArgs& a) {
  std::vector<report::TrialTable> trials;
  int sources = 0;                 // trial folders and golden trials read
  std::vector<std::string> plans;  // for each run folder with a run.json: how many planned trials it holds
  for (const std::string& d : a.dirs) {
    if (golden::is_golden_set(d)) {
      for (report::TrialTable& t : golden::golden_trial_tables(d)) trials.push_back(std::move(t));
    } else if (const std::optional<runfolder::RunPlan> plan = run_folder_plan(d)) {
      if (planned_present(*plan, d) == 0)
        throw InputError(fmt::format("{}: 0 of {} planned trials present ({} plans them; none has started): "
                                     "`erl2d resume {}` starts them",
                                     d, plan->trials.size(), runfolder::run_plan_path(d), d));
      const std::size_t first = trials.size();
      for (const std::string& f : report::find_trial_folders({d})) trials.push_back(report::read_trial(f));
      plans.push_back(planned_line(*plan, d, trials, first));
    } else {
      for (const std::string& f : report::find_trial_folders({d})) trials.push_back(report::read_trial(f));
    }
  }
  if (!a.trials.empty()) {
    const std::vector<int> keep = exp::parse_trial_set(a.trials, 1 << 20, "the report");
    std::erase_if(trials, [&](const report::TrialTable& t) {
      return std::find(keep.begin(), keep.end(), t.manifest.trial) == keep.end();
    });
    if (trials.empty()) throw InputError(fmt::format("--trials {}: none of the trials read is in the list", a.trials));
  }
  sources = static_cast<int>(trials.size());
  const report::PopulationSummary population = report::population_summary(trials);  // every individual
  const report::Summary summary = report::aggregate(std::move(trials));

  const fs::path out = a.out.empty() ? fs::path(a.dirs.front()) : fs::path(a.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create the output folder: {}", out.string(), ec.message()));
  report::ReportSources src;
  src.dirs = a.dirs;
  src.trials = sources;
  src.return_svg = "report_return.svg";
  src.fitness_svg = "report_fitness.svg";
  const std::string md = (out / "report.md").string(), ret = (out / src.return_svg).string(),
                    fit = (out / src.fitness_svg).string();
  write_file_atomically(ret, report::curve_svg(summary, report::Quantity::kLastReturn));
  write_file_atomically(fit, report::curve_svg(summary, report::Quantity::kFitness));
  write_file_atomically(md, report::report_markdown(summary, src));
  // PNG and PDF of the curves, and the population figures (cli/figure_files.h).
  const std::vector<std::string> pictures = write_report_figures(out, summary, population);

  fmt::print("{}", report::final_table_markdown(summary));
  if (!summary.comparisons.empty()) fmt::print("\n{}", report::comparison_table_markdown(summary));
  for (const std::string& n : summary.notes) fmt::print("note: {}\n", n);
  // On the terminal only: report.md stays what the same trials give from a golden set.
  for (const std::string& p : plans) fmt::print("{}\n", p);
  fmt::print("wrote {}, {}, {} ({} trials)\n", md, ret, fit, sources);
  fmt::print("wrote {} pictures: {}\n", pictures.size(), fmt::join(pictures, ", "));
  return 0;
}

}  // namespace

Run setup_report(CLI::App& sub) {
  auto a = std::make_shared<ReportArgs>();
  sub.add_option("dirs", a->dirs,
                 "Trial folders (with manifest.json), run folders (with trial_KK subfolders) or golden sets (a trial "
                 "golden file, or a folder of them such as golden/thesis)")
      ->required();
  sub.add_option("--trials", a->trials, "Only these trial indices, of every method: 3, 0-19, 0,2,5-7 (default: all)");
  sub.add_option("-o,--output", a->out,
                 "Folder for report.md, report_return.svg, report_fitness.svg (default: the first DIR)");
  return [a] { return run_report(*a); };
}

}  // namespace erl2d::cli
