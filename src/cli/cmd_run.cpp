// erl2d run CONFIG [--trials 0-19] [--threads N] [--parallel-trials K] [--out DIR] [--resume | --force]
//           [--stop-after G] [--stop-after-episodes E] [--stop-after-seconds S] [--mpi [--mpi-timeout S]]
// Records the planned trials in DIR/run.json (runfolder/run_plan.h) before any starts; exit 75 when a
// stop leaves one of them unfinished.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/evaluators.h"
#include "cli/trial_runner.h"
#include "core/error.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/seed_list.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "morph/mjcf_reader.h"
#include "runfolder/run_plan.h"
#include "runfolder/trial_files.h"

namespace erl2d::cli {
namespace {

struct RunArgs {
  std::string config;
  std::string trials = "0";
  std::string out;
  int threads = 1;
  const CLI::Option* threads_option = nullptr;  // given on the command line: the resume command repeats it
  StopOptions stop;
  bool force = false;
  bool resume = false;
  int parallel_trials = 0;  // 0: default_parallel_trials
  std::vector<std::string> overrides;  // --set SECTION.KEY=VALUE, in order
  MpiOptions mpi;
};

int run_run(const RunArgs& a) {
  namespace fs = std::filesystem;
  Evaluators evaluators(a.mpi, a.threads);  // first: every rank of an MPI job gets here
  if (evaluators.worker()) return evaluators.serve();
  if (a.force && a.resume) throw InputError("--force and --resume exclude each other: choose one");
  const exp::Config config = exp::load_config(a.config, a.overrides);
  const auto seeds = exp::read_seed_list(config.experiment.seeds_path());
  const std::vector<int> trials =
      exp::parse_trial_set(a.trials, static_cast<int>(seeds.size()), config.experiment.seeds_path());
  const std::string out = a.out.empty() ? (fs::path("runs") / fs::path(a.config).stem()).string() : a.out;
  auto trial_dir = [&](int t) { return (fs::path(out) / runfolder::trial_folder_name(t)).string(); };
  for (int t : trials) {
    const std::string dir = trial_dir(t);
    std::error_code ec;
    const bool used = fs::exists(dir, ec) && !fs::is_empty(dir, ec);
    if (!used || a.force) continue;
    if (a.resume && io::has_snapshot(dir)) continue;
    throw InputError(io::has_snapshot(dir)
                         ? fmt::format("{}: holds a trial snapshot; continue it with `erl2d resume {}` (or run "
                                       "--resume), or pass --force to delete it and start again",
                                       dir, dir)
                         : fmt::format("{}: already holds results; choose another --out, or pass --force to delete "
                                       "them and run again",
                                       dir));
  }
  // The starting body must read before the plan records trials that could then never start.
  morph::read_morphology(config.experiment.morphology_path(), config.morph);
  // The plan before --force deletes anything: it refuses a folder planned with another config.
  runfolder::record_run_plan(out, runfolder::make_run_plan(a.config, exp::config_hash(config), config_name(config.experiment.method),
                                                 config.experiment.generations, trials, seeds, a.overrides),
                             a.force);
  if (a.force)
    for (int t : trials) {
      std::error_code ec;
      fs::remove_all(trial_dir(t), ec);
      if (ec) throw RuntimeError(fmt::format("{}: cannot remove the old trial folder: {}", trial_dir(t), ec.message()));
    }
  const exp::ExperimentParams& ex = config.experiment;
  fmt::print("erl2d run {}: {} x {} generations x {} individuals{} x {} episodes of {} steps, {}, into {}\n",
             a.config, config_name(ex.method), ex.generations, ex.population,
             ex.controllers_per_body > 1 ? fmt::format(" x {} controllers", ex.controllers_per_body) : "",
             ex.episodes_per_generation, config.env.episode_steps, evaluators.describe(), out);
  const std::string resume = resume_command(out, a.threads, a.threads_option->count() > 0, evaluators.ranks());
  evaluators.set_resume_command(resume);
  const exp::StopRule stop = stop_rule(a.stop);
  exp::EvaluationDispatcher& dispatcher = evaluators.dispatcher();
  const int parallel = a.parallel_trials > 0 ? a.parallel_trials
                                             : default_parallel_trials(evaluators.threads(),
                                                                       ex.population * ex.controllers_per_body,  // tasks per generation
                                                                       static_cast<int>(trials.size()));
  if (parallel > 1)
    fmt::print("{} trials at a time share the {} worker threads (--parallel-trials)\n", parallel,
               evaluators.threads());
  std::vector<char> complete(trials.size(), 0);  // per trial of this command: complete at its end
  RunProgress run_progress(static_cast<int>(trials.size()));
  RunProgress* whole = trials.size() > 1 ? &run_progress : nullptr;  // one trial: its own ETA is the run's
  run_concurrently(static_cast<int>(trials.size()), parallel, [&](int k) {
    const int t = trials[static_cast<std::size_t>(k)];
    if (stop.interrupted()) return;  // a signal or the deadline: the trials not started stay so
    const std::string dir = trial_dir(t);
    const exp::TrialSummary s =
        a.resume && io::has_snapshot(dir)
            ? resume_displayed(t, dir, dispatcher, stop, parallel == 1, whole)
            : run_displayed(
                  t, dir,
                  [&](const exp::TrialProgressFn& show) {
                    return exp::run_trial(config, t, seeds[t], dir, dispatcher, show, stop);
                  },
                  parallel == 1, whole);
    complete[static_cast<std::size_t>(k)] = s.complete;
  });
  const int done = static_cast<int>(std::count(complete.begin(), complete.end(), 1));
  if (done < static_cast<int>(trials.size()))
    throw_stopped(done, static_cast<int>(trials.size()), resume);
  return 0;
}

}  // namespace

Run setup_run(CLI::App& sub) {
  auto a = std::make_shared<RunArgs>();
  sub.add_option("config", a->config, "Experiment config (TOML), e.g. configs/smoke.toml")->required();
  sub.add_option("--trials", a->trials,
                 "Trials to run: 3, 0-19, 0,2,5-7 (trial k uses the k-th seed of the seed list, from 0)");
  a->threads_option = add_decimal_option(sub, "--threads", a->threads,
                                         "Worker threads evaluating individuals; never changes results", 1, 1024);
  sub.add_option("--out", a->out,
                 "Run folder (default runs/<config name>); trial k goes to trial_KK/, the planned trials to run.json");
  sub.add_flag("--force", a->force,
               "Delete the chosen trials' folders if they hold results, then run (a run folder planned with another "
               "config is planned anew)");
  sub.add_flag("--resume", a->resume, "Continue trials whose folders hold a snapshot; start the others");
  sub.add_option("--set", a->overrides,
                 "Override a config key, SECTION.KEY=VALUE (repeatable; VALUE in TOML: 20, 0.5, true, \"afpo\", "
                 "[64, 64]; a bare word is a string), e.g. --set experiment.population=20; it enters the trial's "
                 "config.toml and config hash")
      ->allow_extra_args(false)  // one SECTION.KEY=VALUE per --set: a following positional is the config
      ->take_all();
  add_decimal_option(sub, "--parallel-trials", a->parallel_trials,
                     "Trials run at the same time, sharing the worker threads (default: 1 when the threads divide the "
                     "population, else enough to keep every thread busy); never changes results",
                     0, 1024);
  add_stop_options(sub, a->stop);
  add_mpi_options(sub, a->mpi);
  return [a] { return run_run(*a); };
}

}  // namespace erl2d::cli
