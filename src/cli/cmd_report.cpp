// erl2d report DIR... [--label NAME=DIR ...] [-o OUTDIR] [--trials LIST]: the thesis' Table 2.1
// (Markdown), the statistical tests between every two groups and Figure 2.3 (SVG), with the same
// numbers as tidy CSV (report_curves.csv, report_table.csv), and the gait of the best agents
// (a table, and report_gait.svg/.png/.pdf) where the runs measured it, from the trial folders a run wrote
// or from a golden set (golden/thesis/), which holds the same numbers. Trials group by method;
// --label names a folder's group, so two variants of one method compare (and when one method
// comes from several folders without labels, each folder is labelled by its config's name, or
// its own name when that does not tell them apart).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "cli/commands.h"
#include "cli/figure_files.h"
#include "core/error.h"
#include "core/file_io.h"
#include "exp/seed_list.h"
#include "golden/golden_set.h"
#include "report/aggregate.h"
#include "report/curve_svg.h"
#include "report/gait_summary.h"
#include "report/gait_table.h"
#include "report/markdown_table.h"
#include "report/report_csv.h"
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
  if (runfolder::is_trial_folder(dir) || !runfolder::has_run_plan(dir)) return std::nullopt;
  return runfolder::read_run_plan(dir);
}

std::string trial_dir(const std::string& dir, int trial) {
  return (fs::path(dir) / runfolder::trial_folder_name(trial)).string();
}

// Planned trials whose folder has a manifest, i.e. that have started.
int planned_present(const runfolder::RunPlan& plan, const std::string& dir) {
  return static_cast<int>(std::count_if(plan.trials.begin(), plan.trials.end(), [&](const runfolder::PlannedTrial& t) {
    return runfolder::is_trial_folder(trial_dir(dir, t.trial));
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
  std::vector<std::string> dirs;    // trial or run folders
  std::vector<std::string> labels;  // --label NAME=DIR, in order
  std::string out;                  // output folder; empty = the first of dirs
  std::string trials;               // trial indices to keep ("0-9"); empty = all
};

// A folder named on the command line, with the label of its trials (empty: their method).
struct Source {
  std::string dir;
  std::string label;
  bool labelled = false;    // --label gave it
  std::string config_name;  // the stem of the config its run.json plans ("" without one)
};

std::vector<Source> sources_of(const ReportArgs& a) {
  std::vector<Source> out;
  for (const std::string& d : a.dirs) out.push_back({d, "", false, ""});
  for (const std::string& l : a.labels) {
    const auto eq = l.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == l.size())
      throw InputError(fmt::format("--label {}: expected NAME=DIR, e.g. --label mine=runs/mine", l));
    out.push_back({l.substr(eq + 1), l.substr(0, eq), true, ""});
  }
  if (out.empty()) throw InputError("report: name at least one folder (DIR or --label NAME=DIR)");
  return out;
}

// The default labels of unlabelled folders whose method another folder holds too: their config's
// name, else their own name.
std::string config_name_of(const Source& s) { return s.config_name; }
std::string folder_name_of(const Source& s) {
  fs::path p = fs::path(s.dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// Unlabelled folders that share a method get labels that tell them apart.
void label_collisions(std::vector<Source>& sources, std::vector<std::vector<report::TrialTable*>>& read) {
  std::map<std::string, std::vector<std::size_t>> by_method;  // method -> unlabelled sources holding it
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (sources[i].labelled) continue;
    std::set<std::string> methods;
    for (const report::TrialTable* t : read[i]) methods.insert(t->manifest.method);
    for (const std::string& m : methods) by_method[m].push_back(i);
  }
  for (const auto& [method, idx] : by_method) {
    if (idx.size() < 2) continue;
    for (auto name : {config_name_of, folder_name_of}) {
      std::set<std::string> names;
      for (std::size_t i : idx) names.insert(name(sources[i]));
      if (names.size() == idx.size() && !names.count("")) {
        for (std::size_t i : idx) sources[i].label = name(sources[i]);
        break;
      }
    }
    for (std::size_t i : idx)
      if (sources[i].label.empty()) sources[i].label = sources[i].dir;  // as given: the last resort
  }
  for (std::size_t i = 0; i < sources.size(); ++i)
    for (report::TrialTable* t : read[i]) t->label = sources[i].label;
}

int run_report(const ReportArgs& a) {
  std::vector<Source> sources = sources_of(a);
  std::vector<report::TrialTable> trials;
  std::vector<std::size_t> source_of;  // per trial: its index in `sources`
  int read_count = 0;              // trial folders and golden trials read
  std::vector<std::string> plans;  // for each run folder with a run.json: how many planned trials it holds
  for (std::size_t si = 0; si < sources.size(); ++si) {
    const std::string& d = sources[si].dir;
    if (golden::is_golden_set(d)) {
      for (report::TrialTable& t : golden::golden_trial_tables(d)) trials.push_back(std::move(t));
    } else if (const std::optional<runfolder::RunPlan> plan = run_folder_plan(d)) {
      sources[si].config_name = fs::path(plan->config).stem().string();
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
    source_of.resize(trials.size(), si);
  }
  {
    std::vector<std::vector<report::TrialTable*>> read(sources.size());
    for (std::size_t i = 0; i < trials.size(); ++i) read[source_of[i]].push_back(&trials[i]);
    label_collisions(sources, read);
  }
  if (!a.trials.empty()) {
    const std::vector<int> keep = exp::parse_trial_set(a.trials, 1 << 20, "the report");
    std::erase_if(trials, [&](const report::TrialTable& t) {
      return std::find(keep.begin(), keep.end(), t.manifest.trial) == keep.end();
    });
    if (trials.empty()) throw InputError(fmt::format("--trials {}: none of the trials read is in the list", a.trials));
  }
  read_count = static_cast<int>(trials.size());
  const report::PopulationSummary population = report::population_summary(trials);  // every individual
  const report::Summary summary = report::aggregate(std::move(trials));
  const report::GaitSummary gait = report::gait_summary(summary);  // empty for runs made before gait measures

  const fs::path out = a.out.empty() ? fs::path(sources.front().dir) : fs::path(a.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw RuntimeError(fmt::format("{}: cannot create the output folder: {}", out.string(), ec.message()));
  report::ReportSources src;
  for (const Source& so : sources)
    src.dirs.push_back(so.label.empty() ? so.dir : fmt::format("{} (label {})", so.dir, so.label));
  src.trials = read_count;
  src.return_svg = "report_return.svg";
  src.fitness_svg = "report_fitness.svg";
  src.population_svg = "report_population.svg";  // written by write_report_figures below
  src.body_size_svg = "report_body_size.svg";
  src.lineage_svg = "report_lineage.svg";
  if (!gait.methods.empty()) src.gait_svg = "report_gait.svg";
  const std::string md = (out / "report.md").string(), ret = (out / src.return_svg).string(),
                    fit = (out / src.fitness_svg).string();
  write_file_atomically(ret, report::curve_svg(summary, report::Quantity::kLastReturn));
  write_file_atomically(fit, report::curve_svg(summary, report::Quantity::kFitness));
  write_file_atomically(md, report::report_markdown(summary, src, gait));
  const std::string curves = (out / "report_curves.csv").string(), table = (out / "report_table.csv").string();
  write_file_atomically(curves, report::curves_csv(summary, gait));
  write_file_atomically(table, report::table_csv(summary, gait));
  // PNG and PDF of the curves, and the population figures (cli/figure_files.h).
  const std::vector<std::string> pictures = write_report_figures(out, summary, population, gait);

  fmt::print("{}", report::final_table_markdown(summary));
  if (!summary.comparisons.empty()) fmt::print("\n{}", report::comparison_table_markdown(summary));
  if (!gait.methods.empty()) fmt::print("\nGait of the final best agents:\n\n{}", report::gait_table_markdown(gait));
  for (const std::string& n : summary.notes) fmt::print("note: {}\n", n);
  for (const std::string& n : gait.notes) fmt::print("note: {}\n", n);
  if (gait.methods.empty()) fmt::print("{}\n", report::kGaitNotMeasured);
  // On the terminal only: report.md stays what the same trials give from a golden set.
  for (const std::string& p : plans) fmt::print("{}\n", p);
  fmt::print("wrote {}, {}, {}, {}, {} ({} trials)\n", md, ret, fit, curves, table, read_count);
  fmt::print("wrote {} pictures: {}\n", pictures.size(), fmt::join(pictures, ", "));
  return 0;
}

}  // namespace

Run setup_report(CLI::App& sub) {
  auto a = std::make_shared<ReportArgs>();
  sub.add_option("dirs", a->dirs,
                 "Trial folders (with manifest.json), run folders (with trial_KK subfolders) or golden sets (a trial "
                 "golden file, or a folder of them such as golden/thesis)");
  sub.add_option("--label", a->labels,
                 "NAME=DIR: report DIR's trials as the group NAME (repeatable), so that variants of one method "
                 "compare, e.g. --label baseline=runs/course --label tournament=runs/mine")
      ->allow_extra_args(false)
      ->take_all();
  sub.add_option("--trials", a->trials, "Only these trial indices, of every method: 3, 0-19, 0,2,5-7 (default: all)");
  sub.add_option("-o,--output", a->out,
                 "Folder for report.md, report_return.svg, report_fitness.svg, report_curves.csv, report_table.csv "
                 "(default: the first DIR)");
  return [a] { return run_report(*a); };
}

}  // namespace erl2d::cli
