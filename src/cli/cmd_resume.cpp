// erl2d resume DIR [--threads N] [--parallel-trials K] [--stop-after G] [--stop-after-episodes E]
//                  [--stop-after-seconds S] [--mpi [--mpi-timeout S]]:
// continue a trial folder from its newest good snapshot, or every planned trial of a run folder
// (DIR/run.json, runfolder/run_plan.h): those with a snapshot from it, those never started from
// generation 0 with the seed the plan records, as `erl2d run` would have. Exit 75 when a stop
// leaves one unfinished.
#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/evaluation_backend.h"
#include "cli/run_display.h"
#include "cli/run_options.h"
#include "exp/run.h"

namespace erl2d::cli {
namespace {

struct ResumeArgs {
  exp::ResumeRequest request;
  int threads = 1;
  const CLI::Option* threads_option = nullptr;  // given on the command line: the resume command repeats it
  exp::StopAfter stop;
  MpiOptions mpi;
};

int run_resume(const ResumeArgs& a) {
  EvaluationBackend backend(a.mpi, a.threads);  // first: every rank of an MPI job gets here
  if (backend.worker()) return backend.serve();
  const exp::RunSchedule schedule = exp::prepare_resume(a.request, backend.threads());
  const std::string resume =
      resume_command(a.request.dir, a.threads, a.threads_option->count() > 0, backend.ranks());
  backend.set_resume_command(resume);
  if (schedule.parallel > 1)
    fmt::print("{} trials at a time share the {} worker threads (--parallel-trials)\n", schedule.parallel,
               backend.threads());
  RunDisplay display(schedule.parallel == 1, schedule.trials.size() > 1);
  const exp::RunOutcome o =
      exp::execute_run(schedule, backend.dispatcher(), exp::stop_rule_with_signals(a.stop), display);
  if (o.complete < o.total) throw_stopped(o.complete, o.total, resume);
  return 0;
}

}  // namespace

Run setup_resume(CLI::App& sub) {
  auto a = std::make_shared<ResumeArgs>();
  sub.add_option("dir", a->request.dir,
                 "A trial folder with snapshot.bin, or a run folder: every trial its run.json plans (those never "
                 "started too), or without run.json its trial_KK folders with a snapshot")
      ->required();
  a->threads_option =
      add_decimal_option(sub, "--threads", a->threads, "Worker threads (may differ from the original run)", 1, 1024);
  add_decimal_option(sub, "--parallel-trials", a->request.parallel_trials,
                     "Trials continued at the same time, sharing the worker threads (default: as `erl2d run` chooses "
                     "for the first trial's population); never changes results",
                     0, 1024);
  add_stop_options(sub, a->stop);
  add_mpi_options(sub, a->mpi);
  return [a] { return run_resume(*a); };
}

}  // namespace erl2d::cli
