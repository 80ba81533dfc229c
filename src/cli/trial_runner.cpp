#include "cli/trial_runner.h"

#include "cli/decimal_option.h"
#include "cli/stop_signal.h"
#include "cli/stopped.h"
#include "runfolder/trial_files.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <string_view>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace erl2d::cli {

RunProgress::RunProgress(int trials) : trials_(trials) {}

std::string RunProgress::update(const exp::TrialProgress& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, fresh] = seen_.try_emplace(p.trial);
  if (fresh) it->second.first = p.episodes_done - 1;  // the episode just finished is this invocation's
  it->second.done = p.episodes_done;
  it->second.total = p.episodes_total;
  std::size_t done = 0, total = 0, this_run = 0;
  int complete = 0;
  for (const auto& [trial, s] : seen_) {
    done += s.done;
    total += s.total;
    this_run += s.done - s.first;
    complete += s.done == s.total ? 1 : 0;
  }
  // Trials not heard of yet: as long as the average one heard of (one config for the whole run).
  total += (total / seen_.size()) * static_cast<std::size_t>(std::max(0, trials_ - static_cast<int>(seen_.size())));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = static_cast<double>(total - std::min(done, total)) * elapsed /
                     std::max(static_cast<double>(this_run), 1.0);
  return fmt::format("; run: {} of {} trials done, ETA {:.0f} s", complete, trials_, eta);
}

ProgressDisplay::ProgressDisplay(bool in_place, RunProgress* run)
    : tty_(in_place && isatty(STDOUT_FILENO) == 1), run_(run) {}

void ProgressDisplay::start_trial() {
  std::lock_guard<std::mutex> lock(mutex_);
  start_ = std::chrono::steady_clock::now();
  first_ = true;
}

void ProgressDisplay::update(const exp::TrialProgress& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_) {  // a resumed trial starts with earlier generations done: the ETA uses this run's rate
    first_done_ = p.episodes_done - 1;
    first_ = false;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = static_cast<double>(p.episodes_done - first_done_) / std::max(elapsed, 1e-9);
  const double eta = static_cast<double>(p.episodes_total - p.episodes_done) / rate;
  const std::size_t per_gen = p.episodes_total / static_cast<std::size_t>(std::max(p.generations, 1));
  const std::string whole = run_ ? run_->update(p) : "";
  if (tty_) {
    const std::size_t in_gen = (p.episodes_done - 1) % per_gen + 1;
    fmt::print("\r  trial {:2}  generation {:3} ({} of {})  individuals {:3}/{}  episodes {:4}/{}  ETA {:6.0f} s{}   ",
               p.trial, p.generation, p.generation + 1, p.generations, p.individuals_done, p.population, in_gen,
               per_gen, eta, whole);
    std::fflush(stdout);
  } else if (p.episodes_done % per_gen == 0) {
    fmt::print("  trial {} generation {} done ({} of {}, {:.1f} s elapsed, ETA {:.0f} s{})\n", p.trial, p.generation,
               p.generation + 1, p.generations, elapsed, eta, whole);
    std::fflush(stdout);
  }
}

void ProgressDisplay::end_line() {
  if (tty_) fmt::print("\n");
}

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

exp::TrialSummary run_displayed(int trial, const std::string& dir,
                                const std::function<exp::TrialSummary(const exp::TrialProgressFn&)>& body,
                                bool in_place, RunProgress* run) {
  ProgressDisplay display(in_place, run);
  display.start_trial();
  const auto t0 = std::chrono::steady_clock::now();
  const exp::TrialSummary s = body([&](const exp::TrialProgress& p) { display.update(p); });
  display.end_line();
  print_trial_summary(trial, dir, s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return s;
}

exp::TrialSummary resume_displayed(int trial, const std::string& dir, exp::EvaluationDispatcher& dispatcher,
                                   const exp::StopRule& stop, bool in_place, RunProgress* run) {
  return run_displayed(
      trial, dir,
      [&](const exp::TrialProgressFn& show) {
        std::string warning;
        const exp::TrialSummary s = exp::resume_trial(dir, dispatcher, show, stop, warning);
        if (!warning.empty()) fmt::print(stderr, "erl2d: warning: {}\n", warning);
        return s;
      },
      in_place, run);
}

std::string resume_command(const std::string& dir, int threads, bool threads_given, int mpi_ranks) {
  const bool plain = !dir.empty() && std::all_of(dir.begin(), dir.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("/._-+,:=@%").find(c) != std::string_view::npos;
  });
  std::string quoted = "'";  // for the shell: a quote inside becomes '\''
  for (char c : dir) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  return fmt::format("{}erl2d resume {}{}{}", mpi_ranks > 0 ? fmt::format("mpirun -n {} ", mpi_ranks) : "",
                     plain ? dir : quoted, mpi_ranks > 0 ? " --mpi" : "",
                     threads_given ? fmt::format(" --threads {}", threads) : "");
}

void throw_stopped(int complete, int total, const std::string& command) {
  throw Stopped(fmt::format("{} of {} trial(s) complete, the others resumable from their snapshots (or not started "
                            "yet); continue the whole run with:\n  {}",
                            complete, total, command));
}

int default_parallel_trials(int threads, int population, int trials) {
  const int n = population % threads == 0 ? 1 : 1 + (threads + population - 1) / population;
  return std::clamp(n, 1, std::max(trials, 1));
}

void run_concurrently(int count, int parallel, const std::function<void(int)>& job) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(std::max(count, 0)));
  std::atomic<int> next{0};
  auto drive = [&] {
    for (int k = next++; k < count; k = next++) {
      try {
        job(k);
      } catch (...) {
        errors[static_cast<std::size_t>(k)] = std::current_exception();
      }
    }
  };
  const int n = std::clamp(parallel, 1, std::max(count, 1));
  if (n == 1) {
    drive();
  } else {
    std::vector<std::thread> drivers;
    for (int t = 0; t < n; ++t) drivers.emplace_back(drive);
    for (std::thread& t : drivers) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

void add_stop_options(CLI::App& sub, StopOptions& stop) {
  add_decimal_option(sub, "--stop-after", stop.generations,
                     "Stop each trial after this many generations of this invocation, snapshot written; exit 75 "
                     "unless every trial is then complete (0 = run on)",
                     0, 1000000);
  add_decimal_option(sub, "--stop-after-episodes", stop.episodes,
                     "Stop each trial once this many of its episodes of this invocation are done, inside a generation "
                     "if need be, snapshot written; exit 75 unless every trial is then complete (0 = run on)",
                     0, 1000000000);
  add_decimal_option(sub, "--stop-after-seconds", stop.seconds,
                     "Stop every trial at the first episode boundary after this many seconds of this invocation, "
                     "snapshots written, exit 75 (time-limited jobs: leave time for the longest episode; 0 = run on)",
                     0, 100000000);
}

exp::StopRule stop_rule(const StopOptions& stop) {
  exp::StopRule rule{&install_stop_signal_handlers(), stop.generations, static_cast<std::size_t>(stop.episodes)};
  if (stop.seconds > 0) rule.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(stop.seconds);
  return rule;
}

}  // namespace erl2d::cli
