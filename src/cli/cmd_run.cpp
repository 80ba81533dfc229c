// erl2d run CONFIG [--trials 0-19] [--threads N] [--parallel-trials K] [--out DIR] [--resume | --force]
//           [--stop-after G] [--stop-after-episodes E] [--stop-after-seconds S] [--mpi [--mpi-timeout S]]
// Records the planned trials in DIR/run.json (runfolder/run_plan.h) before any starts; exit 75 when a
// stop leaves one of them unfinished.
#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/evaluation_backend.h"
#include "cli/run_display.h"
#include "cli/run_options.h"
#include "exp/run.h"

namespace erl2d::cli {
namespace {

struct RunArgs {
  exp::RunRequest request;
  int threads = 1;
  const CLI::Option* threads_option = nullptr;  // given on the command line: the resume command repeats it
  exp::StopAfter stop;
  MpiOptions mpi;
};

int run_run(const RunArgs& a) {
  EvaluationBackend backend(a.mpi, a.threads);  // first: every rank of an MPI job gets here
  if (backend.worker()) return backend.serve();
  const exp::RunSchedule schedule = exp::prepare_run(a.request, backend.threads());
  const exp::ExperimentParams& ex = schedule.config.experiment;
  fmt::print("erl2d run {}{}: {} x {} generations x {} individuals{} x {} episodes of {} steps, {}, into {}\n",
             a.request.config,
             a.request.overrides.empty() ? "" : fmt::format(" --set {}", fmt::join(a.request.overrides, " --set ")),
             config_name(ex.method), ex.generations, ex.population,
             ex.controllers_per_body > 1 ? fmt::format(" x {} controllers", ex.controllers_per_body) : "",
             ex.episodes_per_generation, schedule.config.env.episode_steps, backend.describe(), schedule.out);
  const std::string resume = resume_command(schedule.out, a.threads, a.threads_option->count() > 0, backend.ranks());
  backend.set_resume_command(resume);
  if (schedule.parallel > 1)
    fmt::print("{} trials at a time share the {} worker threads (--parallel-trials)\n", schedule.parallel,
               backend.threads());
  RunDisplay display(schedule.parallel == 1, schedule.trials.size() > 1);  // one trial: its own ETA is the run's
  const exp::RunOutcome o =
      exp::execute_run(schedule, backend.dispatcher(), exp::stop_rule_with_signals(a.stop), display);
  if (o.complete < o.total) throw_stopped(o.complete, o.total, resume);
  return 0;
}

}  // namespace

Run setup_run(CLI::App& sub) {
  auto a = std::make_shared<RunArgs>();
  sub.add_option("config", a->request.config, "Experiment config (TOML), e.g. configs/smoke.toml")->required();
  sub.add_option("--trials", a->request.trials,
                 "Trials to run: 3, 0-19, 0,2,5-7 (trial k uses the k-th seed of the seed list, from 0)");
  a->threads_option = add_decimal_option(sub, "--threads", a->threads,
                                         "Worker threads evaluating individuals; never changes results", 1, 1024);
  sub.add_option("--out", a->request.out,
                 "Run folder (default runs/<config name>); trial k goes to trial_KK/, the planned trials to run.json");
  sub.add_flag("--force", a->request.force,
               "Delete the chosen trials' folders if they hold results, then run (a run folder planned with another "
               "config is planned anew)");
  sub.add_flag("--resume", a->request.resume, "Continue trials whose folders hold a snapshot; start the others");
  sub.add_option("--set", a->request.overrides,
                 "Override a config key, SECTION.KEY=VALUE (repeatable; VALUE in TOML: 20, 0.5, true, \"afpo\", "
                 "[64, 64]; a bare word is a string), e.g. --set experiment.population=20; it enters the trial's "
                 "config.toml and config hash")
      ->allow_extra_args(false)  // one SECTION.KEY=VALUE per --set: a following positional is the config
      ->take_all();
  add_decimal_option(sub, "--parallel-trials", a->request.parallel_trials,
                     "Trials run at the same time, sharing the worker threads (default: 1 when the threads divide the "
                     "population, else enough to keep every thread busy); never changes results",
                     0, 1024);
  add_stop_options(sub, a->stop);
  add_mpi_options(sub, a->mpi);
  return [a] { return run_run(*a); };
}

}  // namespace erl2d::cli
