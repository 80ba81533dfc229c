// erl2d resume DIR [--threads N] [--parallel-trials K] [--stop-after G] [--stop-after-episodes E]
//                  [--stop-after-seconds S] [--mpi [--mpi-timeout S]]:
// continue a trial folder from its newest good snapshot, or every planned trial of a run folder
// (DIR/run.json, runfolder/run_plan.h): those with a snapshot from it, those never started from
// generation 0 with the seed the plan records, as `erl2d run` would have. Exit 75 when a stop
// leaves one unfinished.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/evaluators.h"
#include "cli/trial_folder.h"
#include "cli/trial_runner.h"
#include "core/error.h"
#include "core/hash.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "runfolder/run_plan.h"
#include "runfolder/trial_files.h"

namespace erl2d::cli {
namespace {

namespace fs = std::filesystem;

struct ResumeArgs {
  std::string dir;
  int threads = 1;
  const CLI::Option* threads_option = nullptr;  // given on the command line: the resume command repeats it
  StopOptions stop;
  int parallel_trials = 0;  // 0: default_parallel_trials
  MpiOptions mpi;
};

// One trial to continue.
struct Work {
  int trial = 0;           // trial index
  std::string dir;         // its folder
  bool start = false;      // no snapshot yet: start it from generation 0
  std::uint64_t seed = 0;  // with start: the planned seed
};

int trial_index(const std::string& dir) {
  return runfolder::trial_index_of(fs::path(dir).filename().string()).value_or(0);
}

// The trial_KK subfolders of `dir` that hold a snapshot, in trial order.
std::vector<std::string> snapshot_folders(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("{}: cannot read the folder: no such folder", dir));
  std::vector<std::string> dirs = runfolder::trial_folders_in(dir);
  std::erase_if(dirs, [](const std::string& d) { return !io::has_snapshot(d); });
  return dirs;
}

// Every planned trial of the run folder; trial folders with a snapshot that the plan does not
// name are left alone, with a note.
std::vector<Work> planned_work(const std::string& dir, const runfolder::RunPlan& plan) {
  std::vector<Work> work;
  for (const runfolder::PlannedTrial& t : plan.trials) {
    const std::string trial_dir = (fs::path(dir) / runfolder::trial_folder_name(t.trial)).string();
    work.push_back({t.trial, trial_dir, !io::has_snapshot(trial_dir), t.seed});
  }
  for (const std::string& d : snapshot_folders(dir))
    if (std::none_of(work.begin(), work.end(), [&](const Work& w) { return fs::path(w.dir) == fs::path(d); }))
      fmt::print("note: {} holds a snapshot but is not a trial {} plans: left alone (resume it by its folder)\n", d,
                 runfolder::run_plan_path(dir));
  return work;
}

// The config that trials never started begin from: the planned file, unchanged since.
exp::Config planned_config(const std::string& dir, const runfolder::RunPlan& plan, const std::vector<Work>& work) {
  std::string never;  // the trials it is needed for, for messages
  for (const Work& w : work)
    if (w.start) never += fmt::format("{}{}", never.empty() ? "" : ", ", w.trial);
  const std::string file = runfolder::run_plan_path(dir);
  exp::Config config;
  try {
    config = exp::load_config(plan.config, plan.overrides);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: trial(s) {} never started and start from the planned config, which cannot be "
                                 "read: {}",
                                 file, never, e.what()));
  }
  if (exp::config_hash(config) != plan.config_hash)
    throw InputError(fmt::format("{}: trial(s) {} never started and start from {}, whose config hash is now {}, not "
                                 "the planned {} (edited since `erl2d run`?); restore the file to continue the run "
                                 "exactly",
                                 file, never, plan.config, hex64(exp::config_hash(config)), hex64(plan.config_hash)));
  return config;
}

// Individuals per generation, for the default --parallel-trials: the first trial's config (its
// folder's config.toml, else the planned config); 0 when neither reads.
// Evaluation tasks per generation: the population times its controllers per body.
int population_of(const std::vector<Work>& work, const exp::Config& planned) {
  if (work.empty()) return 0;
  auto tasks = [](const exp::ExperimentParams& ex) { return ex.population * ex.controllers_per_body; };
  if (!work.front().start) {
    try {
      return tasks(trial_config(work.front().dir).experiment);
    } catch (const InputError&) {
      return 0;  // the trial's own resume reports what is wrong with its folder
    }
  }
  return tasks(planned.experiment);
}

int run_resume(const ResumeArgs& a) {
  Evaluators evaluators(a.mpi, a.threads);  // first: every rank of an MPI job gets here
  if (evaluators.worker()) return evaluators.serve();
  std::vector<Work> work;
  exp::Config config;  // for the trials to start (only read when there are some)
  if (io::has_snapshot(a.dir)) {  // one trial folder
    work.push_back({trial_index(a.dir), a.dir});
  } else if (runfolder::has_run_plan(a.dir)) {
    const runfolder::RunPlan plan = runfolder::read_run_plan(a.dir);
    work = planned_work(a.dir, plan);
    if (std::any_of(work.begin(), work.end(), [](const Work& w) { return w.start; }))
      config = planned_config(a.dir, plan, work);
  } else {
    for (const std::string& d : snapshot_folders(a.dir)) work.push_back({trial_index(d), d});
    if (work.empty())
      throw InputError(fmt::format("{}: no snapshot here (expected {} in a trial folder, or {} or trial_KK folders "
                                   "with a snapshot in a run folder)",
                                   a.dir, io::kSnapshotFile, runfolder::kRunPlanFile));
    fmt::print("note: {} has no {} (a run folder of an erl2d before run plans): resuming its trial folders that hold a "
               "snapshot; trials that never started are not known here\n",
               a.dir, runfolder::kRunPlanFile);
  }
  const std::string resume = resume_command(a.dir, a.threads, a.threads_option->count() > 0, evaluators.ranks());
  evaluators.set_resume_command(resume);
  const exp::StopRule stop = stop_rule(a.stop);
  exp::EvaluationDispatcher& dispatcher = evaluators.dispatcher();
  const int count = static_cast<int>(work.size());
  const int population = population_of(work, config);
  const int parallel = a.parallel_trials > 0 ? a.parallel_trials
                       : population > 0      ? default_parallel_trials(evaluators.threads(), population, count)
                                             : 1;
  if (parallel > 1)
    fmt::print("{} trials at a time share the {} worker threads (--parallel-trials)\n", parallel,
               evaluators.threads());
  std::vector<char> complete(work.size(), 0);
  RunProgress run_progress(count);
  RunProgress* whole = count > 1 ? &run_progress : nullptr;
  run_concurrently(count, parallel, [&](int k) {
    const Work& w = work[static_cast<std::size_t>(k)];
    if (stop.interrupted()) return;  // a signal or the deadline: the trials not reached stay as they are
    exp::TrialSummary s;
    if (w.start) {
      fmt::print("trial {:2}: planned, not started yet: starting it from generation 0\n", w.trial);
      s = run_displayed(
          w.trial, w.dir,
          [&](const exp::TrialProgressFn& show) {
            return exp::run_trial(config, w.trial, w.seed, w.dir, dispatcher, show, stop);
          },
          parallel == 1, whole);
    } else {
      s = resume_displayed(w.trial, w.dir, dispatcher, stop, parallel == 1, whole);
    }
    complete[static_cast<std::size_t>(k)] = s.complete;
  });
  const int done = static_cast<int>(std::count(complete.begin(), complete.end(), 1));
  if (done < count) throw_stopped(done, count, resume);
  return 0;
}

}  // namespace

Run setup_resume(CLI::App& sub) {
  auto a = std::make_shared<ResumeArgs>();
  sub.add_option("dir", a->dir,
                 "A trial folder with snapshot.bin, or a run folder: every trial its run.json plans (those never "
                 "started too), or without run.json its trial_KK folders with a snapshot")
      ->required();
  a->threads_option =
      add_decimal_option(sub, "--threads", a->threads, "Worker threads (may differ from the original run)", 1, 1024);
  add_decimal_option(sub, "--parallel-trials", a->parallel_trials,
                     "Trials continued at the same time, sharing the worker threads (default: as `erl2d run` chooses "
                     "for the first trial's population); never changes results",
                     0, 1024);
  add_stop_options(sub, a->stop);
  add_mpi_options(sub, a->mpi);
  return [a] { return run_resume(*a); };
}

}  // namespace erl2d::cli
