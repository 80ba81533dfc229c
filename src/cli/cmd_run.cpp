// erl2d run CONFIG [--trials 0-19] [--threads N] [--out DIR] [--force]: ERL or RL-only trials.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <mutex>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "exp/config.h"
#include "exp/evaluation.h"
#include "exp/seed_list.h"
#include "exp/trial.h"

namespace erl2d::cli {
namespace {

struct RunArgs {
  std::string config;
  std::string trials = "0";
  std::string out;
  int threads = 1;
  bool force = false;
};

// One status line, redrawn in place on a terminal, or a plain line per generation otherwise.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(std::size_t per_generation) : tty_(isatty(STDOUT_FILENO) == 1), per_gen_(per_generation) {}
  void start_trial() { start_ = std::chrono::steady_clock::now(); }
  void update(const exp::TrialProgress& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = elapsed / static_cast<double>(p.episodes_done) * static_cast<double>(p.episodes_total - p.episodes_done);
    if (tty_) {
      const std::size_t in_gen = (p.episodes_done - 1) % per_gen_ + 1;
      fmt::print("\r  trial {:2}  generation {:3}/{}  individuals {:3}/{}  episodes {:4}/{}  ETA {:6.0f} s   ",
                 p.trial, p.generation + 1, p.generations, p.individuals_done, p.population, in_gen, per_gen_, eta);
      std::fflush(stdout);
    } else if (p.episodes_done % per_gen_ == 0) {
      fmt::print("  trial {} generation {}/{} done ({:.1f} s elapsed, ETA {:.0f} s)\n", p.trial, p.generation + 1,
                 p.generations, elapsed, eta);
      std::fflush(stdout);
    }
  }
  void end_line() {
    if (tty_) fmt::print("\n");
  }

 private:
  bool tty_;
  std::size_t per_gen_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

int run_run(const RunArgs& a) {
  namespace fs = std::filesystem;
  const exp::Config config = exp::load_config(a.config);
  const auto seeds = exp::read_seed_list(config.experiment.seeds_path());
  const std::vector<int> trials = exp::parse_trial_set(a.trials, static_cast<int>(seeds.size()), config.experiment.seeds_path());
  const std::string out = a.out.empty() ? (fs::path("runs") / fs::path(a.config).stem()).string() : a.out;
  for (int t : trials) {
    const fs::path dir = fs::path(out) / fmt::format("trial_{:02}", t);
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_empty(dir, ec) && !a.force)
      throw InputError(fmt::format("{}: already holds results; choose another --out, or pass --force to delete "
                                   "them and run again",
                                   dir.string()));
  }
  if (a.force)
    for (int t : trials) {
      std::error_code ec;
      fs::remove_all(fs::path(out) / fmt::format("trial_{:02}", t), ec);
      if (ec) throw RuntimeError(fmt::format("{}: cannot remove the old trial folder: {}", out, ec.message()));
    }
  const exp::ExperimentParams& ex = config.experiment;
  fmt::print("erl2d run {}: {} x {} generations x {} individuals x {} episodes of {} steps, {} thread(s), into {}\n",
             a.config, ex.method, ex.generations, ex.population, ex.episodes_per_generation,
             config.env.episode_steps, a.threads, out);
  exp::ThreadDispatcher dispatcher(a.threads);
  ProgressDisplay display(static_cast<std::size_t>(ex.population) * ex.episodes_per_generation);
  for (int t : trials) {
    const std::string dir = (fs::path(out) / fmt::format("trial_{:02}", t)).string();
    display.start_trial();
    const auto t0 = std::chrono::steady_clock::now();
    const exp::TrialSummary s =
        exp::run_trial(config, t, seeds[t], dir, dispatcher, [&](const exp::TrialProgress& p) { display.update(p); });
    display.end_line();
    fmt::print("trial {:2} (seed {:016x}): {} generations in {:.1f} s; best fitness {:.3f} m, its last-episode "
               "return {:.1f}, {} segments -> {}\n",
               t, seeds[t], s.generations,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), s.best_fitness,
               s.best_return, s.best_segments, dir);
  }
  return 0;
}

}  // namespace

Run setup_run(CLI::App& sub) {
  auto a = std::make_shared<RunArgs>();
  sub.add_option("config", a->config, "Experiment config (TOML), e.g. configs/smoke.toml")->required();
  sub.add_option("--trials", a->trials, "Trials to run: 3, 0-19, 0,2,5-7 (trial k uses the k-th seed of the seed list, from 0)");
  add_decimal_option(sub, "--threads", a->threads, "Worker threads evaluating individuals; never changes results", 1,
                     1024);
  sub.add_option("--out", a->out, "Run folder (default runs/<config name>); trial k goes to trial_KK/");
  sub.add_flag("--force", a->force, "Delete the chosen trials' folders if they hold results, then run");
  return [a] { return run_run(*a); };
}

}  // namespace erl2d::cli
