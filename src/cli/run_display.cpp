#include "cli/run_display.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "runfolder/trial_files.h"

namespace erl2d::cli {
namespace {

// What a trial did, and where it stopped when it stopped early (the command that resumes is
// the caller's: it resumes the whole run, not one trial).
void print_trial_summary(int trial, const std::string& dir, const exp::TrialSummary& s, double seconds) {
  if (s.ran > 0)
    fmt::print("trial {:2}: {} generation(s) in {:.1f} s; generation {} best fitness {:.3f} m, its last-episode "
               "return {:.1f}, {} segments -> {}\n",
               trial, s.ran, seconds, s.generations - 1, s.best_fitness, s.best_return, s.best_segments, dir);
  if (s.failed > 0)
    fmt::print("trial {:2}: {} evaluation(s) failed with a NaN or infinity; they rank last (see {}/{})\n",
               trial, s.failed, dir, runfolder::kFailuresFile);
  if (s.complete)
    fmt::print("trial {:2}: complete (generations 0-{})\n", trial, s.generations - 1);
  else if (s.stopped && s.episodes_in_generation > 0)
    fmt::print("trial {:2}: stopped inside generation {} ({} of its episodes done) with its snapshot written\n",
               trial, s.generations, s.episodes_in_generation);
  else if (s.stopped)
    fmt::print("trial {:2}: stopped after generation {} with its snapshot written\n", trial, s.generations - 1);
  std::fflush(stdout);
}

// Whether a launcher started this process: mpirun (OpenMPI gives its ranks' stdout a pseudo-terminal
// even when its own goes to a file, such as a Slurm job's log), another MPI's (PMI), or srun. Their
// output lands in a log, where a line redrawn in place is hundreds of updates on one line.
bool under_a_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_STEP_ID"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

RunDisplay::RunDisplay(bool in_place, bool with_run)
    : tty_(in_place && isatty(STDOUT_FILENO) == 1 && !under_a_launcher()), with_run_(with_run) {}

void RunDisplay::trial_started(const exp::TrialStarted& e) {
  if (e.planned_only) fmt::print("trial {:2}: planned, not started yet: starting it from generation 0\n", e.trial);
  std::fflush(stdout);
}

void RunDisplay::progress(const exp::RunProgress& r) {
  const exp::TrialProgress& p = r.trial;
  const std::size_t per_gen = p.episodes_total / static_cast<std::size_t>(std::max(p.generations, 1));
  const std::string whole =
      with_run_ ? fmt::format("; run: {} of {} trials done, ETA {:.0f} s", r.trials_complete, r.trials_total, r.run_eta_s)
                : "";
  if (tty_) {
    const std::size_t in_gen = (p.episodes_done - 1) % per_gen + 1;
    fmt::print("\r  trial {:2}  generation {:3} ({} of {})  individuals {:3}/{}  episodes {:4}/{}  ETA {:6.0f} s{}   ",
               p.trial, p.generation, p.generation + 1, p.generations, p.individuals_done, p.population, in_gen,
               per_gen, r.trial_eta_s, whole);
    std::fflush(stdout);
  } else if (p.episodes_done % per_gen == 0) {
    fmt::print("  trial {} generation {} done ({} of {}, {:.1f} s elapsed, ETA {:.0f} s{})\n", p.trial, p.generation,
               p.generation + 1, p.generations, r.trial_elapsed_s, r.trial_eta_s, whole);
    std::fflush(stdout);
  }
}

void RunDisplay::trial_finished(const exp::TrialFinished& e) {
  if (tty_) fmt::print("\n");
  print_trial_summary(e.trial, e.dir, e.summary, e.seconds);
}

void RunDisplay::warning(const std::string& w) {
  std::fflush(stdout);
  fmt::print(stderr, "erl2d: warning: {}\n", w);
}

void RunDisplay::note(const std::string& n) {
  fmt::print("note: {}\n", n);
  std::fflush(stdout);
}

}  // namespace erl2d::cli
