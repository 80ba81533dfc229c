#include "exp/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/hash.h"
#include "exp/liveness_beat.h"
#include "exp/seed_list.h"
#include "io/snapshot_file.h"
#include "morph/mjcf_reader.h"
#include "runfolder/manifest.h"
#include "runfolder/run_plan.h"
#include "runfolder/trial_files.h"

namespace erl2d::exp {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool holds_files(const std::string& dir) {
  std::error_code ec;
  return fs::exists(dir, ec) && !fs::is_empty(dir, ec);
}

std::string trial_dir_in(const std::string& out, int trial) {
  return (fs::path(out) / runfolder::trial_folder_name(trial)).string();
}

// Runs job(k) for k in [0, count) on `parallel` threads (each takes the next k); the first
// exception (by k) is rethrown after all end.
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

// The remaining time of a trial and of the whole run, from the episodes left and this
// invocation's rate (a resumed trial starts with episodes done by an earlier one).
class RunClock {
 public:
  explicit RunClock(int trials) : trials_(trials) {}

  void start_trial(int trial) { trials_seen_[trial].start = Clock::now(); }
  // A trial that ended: one that ended without a finished episode of this invocation (complete
  // already, or stopped at once) still counts as done or as not to wait for.
  void finish_trial(int trial, bool complete) {
    Seen& s = trials_seen_[trial];
    s.finished = true;
    s.complete = complete;
  }

  RunProgress update(const TrialProgress& p) {
    Seen& s = trials_seen_[p.trial];
    if (!s.heard) {  // the episode just finished is this invocation's first of the trial
      s.first = p.episodes_done - 1;
      s.heard = true;
    }
    s.done = p.episodes_done;
    s.total = p.episodes_total;
    RunProgress r;
    r.trial = p;
    r.trial_elapsed_s = seconds_since(s.start);
    const double rate = static_cast<double>(s.done - s.first) / std::max(r.trial_elapsed_s, 1e-9);
    r.trial_eta_s = static_cast<double>(s.total - std::min(s.done, s.total)) / rate;
    std::size_t done = 0, total = 0, this_run = 0;
    int heard = 0, ended_unheard = 0;
    for (const auto& [trial, t] : trials_seen_) {
      if (!t.heard) {
        if (t.finished) {
          ++ended_unheard;
          r.trials_complete += t.complete ? 1 : 0;
        }
        continue;
      }
      ++heard;
      done += t.done;
      total += t.total;
      this_run += t.done - t.first;
      r.trials_complete += t.done == t.total ? 1 : 0;
    }
    // Trials not heard of yet and not ended: as long as the average one heard of (one config for
    // the whole run).
    total += (total / static_cast<std::size_t>(heard)) *
             static_cast<std::size_t>(std::max(0, trials_ - heard - ended_unheard));
    r.trials_total = trials_;
    r.run_eta_s = static_cast<double>(total - std::min(done, total)) * seconds_since(start_) /
                  std::max(static_cast<double>(this_run), 1.0);
    return r;
  }

 private:
  struct Seen {
    Clock::time_point start = Clock::now();
    bool heard = false;
    bool finished = false, complete = false;  // finish_trial
    std::size_t first = 0;  // episodes done when this invocation first heard of the trial
    std::size_t done = 0;
    std::size_t total = 0;
  };
  int trials_;
  std::map<int, Seen> trials_seen_;
  Clock::time_point start_ = Clock::now();
};

// Serialises every observer call of a run.
class SerialObserver {
 public:
  SerialObserver(RunObserver& to, int trials) : to_(to), clock_(trials) {}
  void started(const TrialStarted& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    clock_.start_trial(e.trial);
    to_.trial_started(e);
  }
  void progress(const TrialProgress& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    to_.progress(clock_.update(p));
  }
  void finished(const TrialFinished& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    clock_.finish_trial(e.trial, e.summary.complete);
    to_.trial_finished(e);
  }
  void warning(const std::string& w) {
    std::lock_guard<std::mutex> lock(mutex_);
    to_.warning(w);
  }
  void note(const std::string& n) {
    std::lock_guard<std::mutex> lock(mutex_);
    to_.note(n);
  }

 private:
  std::mutex mutex_;
  RunObserver& to_;
  RunClock clock_;
};

int tasks_per_generation(const ExperimentParams& ex) { return ex.population * ex.controllers_per_body; }

// resume of a run folder: the config its never-started trials begin from, the planned file unchanged since.
Config planned_config(const std::string& dir, const runfolder::RunPlan& plan, const std::vector<ScheduledTrial>& work) {
  std::string never;  // the trials it is needed for, for messages
  for (const ScheduledTrial& w : work)
    if (w.planned_only) never += fmt::format("{}{}", never.empty() ? "" : ", ", w.trial);
  const std::string file = runfolder::run_plan_path(dir);
  Config config;
  try {
    config = load_config(plan.config, plan.overrides);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: trial(s) {} never started and start from the planned config, which cannot be "
                                 "read: {}",
                                 file, never, e.what()));
  }
  if (config_hash(config) != plan.config_hash)
    throw InputError(fmt::format("{}: trial(s) {} never started and start from {}, whose config hash is now {}, not "
                                 "the planned {} (edited since `erl2d run`?); restore the file to continue the run "
                                 "exactly",
                                 file, never, plan.config, hex64(config_hash(config)), hex64(plan.config_hash)));
  return config;
}

// The trial folders of `dir` that hold a snapshot, in trial order.
std::vector<std::string> snapshot_folders(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("{}: cannot read the folder: no such folder", dir));
  std::vector<std::string> dirs = runfolder::trial_folders_in(dir);
  std::erase_if(dirs, [](const std::string& d) { return !io::has_snapshot(d); });
  return dirs;
}

// A trial folder's index: its manifest's, else its name's (trial_KK), else 0.
int trial_index(const std::string& dir) {
  try {
    return runfolder::read_manifest((fs::path(dir) / runfolder::kManifestFile).string()).trial;
  } catch (const InputError&) {
    return runfolder::trial_index_of_folder(dir).value_or(0);
  }
}

}  // namespace

std::string default_run_folder(const std::string& config) {
  return (fs::path("runs") / fs::path(config).stem()).string();
}

int default_parallel_trials(int threads, int tasks_per_generation, int trials) {
  const int n = tasks_per_generation % threads == 0 ? 1 : 1 + (threads + tasks_per_generation - 1) / tasks_per_generation;
  return std::clamp(n, 1, std::max(trials, 1));
}

namespace {

// A file the config names must exist: otherwise the message names the config, its key and value,
// and the folder a relative path was resolved against (a config copied elsewhere keeps its
// "../seeds/..." and finds nothing there).
void require_named_file(const std::string& config, const char* key, const std::string& value,
                        const std::string& resolved, const std::string& base_dir, const char* what) {
  std::error_code ec;
  if (fs::is_regular_file(resolved, ec)) return;
  const bool relative = !fs::path(value).is_absolute();
  throw InputError(fmt::format("{}: experiment.{} = \"{}\": no such {} {}{}", config, key, value, what, resolved,
                               relative ? fmt::format(" (a relative path is resolved against the config file's "
                                                      "folder, {})", base_dir.empty() ? "." : base_dir)
                                        : ""));
}

}  // namespace

RunSchedule prepare_run(const RunRequest& r, int threads, const OptionNames& names) {
  if (r.force && r.resume)
    throw InputError(fmt::format("{} and {} exclude each other: choose one", names.force, names.resume));
  RunSchedule s;
  s.config = load_config(r.config, r.overrides);
  s.has_config = true;
  const ExperimentParams& ex = s.config.experiment;
  require_named_file(r.config, "seeds", ex.seeds, ex.seeds_path(), ex.base_dir, "seed list");
  require_named_file(r.config, "morphology", ex.morphology, ex.morphology_path(), ex.base_dir, "morphology file");
  const std::vector<std::uint64_t> seeds = read_seed_list(ex.seeds_path());
  const std::vector<int> trials = parse_trial_set(r.trials, static_cast<int>(seeds.size()), ex.seeds_path(), names.trials);
  s.out = r.out.empty() ? default_run_folder(r.config) : r.out;
  for (int t : trials) {
    const std::string dir = trial_dir_in(s.out, t);
    if (!holds_files(dir) || r.force) continue;
    if (r.resume && io::has_snapshot(dir)) continue;
    throw InputError(io::has_snapshot(dir)
                         ? fmt::format("{}: holds a trial snapshot; continue it with `{}` (or run with {}), or pass {} "
                                       "to delete it and start again",
                                       dir, names.resume_call(dir), names.resume, names.force)
                         : fmt::format("{}: already holds results; choose another {}, or pass {} to delete them and "
                                       "run again",
                                       dir, names.out, names.force));
  }
  // The starting body must read before the plan records trials that could then never start.
  morph::read_morphology(ex.morphology_path(), s.config.morph);
  // The plan before force deletes anything: it refuses a folder planned with another config.
  runfolder::record_run_plan(
      s.out,
      runfolder::make_run_plan(r.config, config_hash(s.config), config_name(ex.method), ex.generations, trials, seeds,
                               r.overrides),
      r.force, fmt::format("choose another {}, or pass {} to plan the run anew", names.out, names.force));
  for (int t : trials) {
    const std::string dir = trial_dir_in(s.out, t);
    if (r.force) {
      std::error_code ec;
      fs::remove_all(dir, ec);
      if (ec) throw RuntimeError(fmt::format("{}: cannot remove the old trial folder: {}", dir, ec.message()));
    }
    const bool resume = r.resume && io::has_snapshot(dir);
    s.trials.push_back({t, dir, resume ? TrialStartKind::kResume : TrialStartKind::kFresh, seeds[t], false});
  }
  s.parallel = r.parallel_trials > 0 ? r.parallel_trials
                                     : default_parallel_trials(threads, tasks_per_generation(ex),
                                                               static_cast<int>(s.trials.size()));
  return s;
}

RunSchedule prepare_resume(const ResumeRequest& r, int threads) {
  RunSchedule s;
  s.out = r.dir;
  if (io::has_snapshot(r.dir)) {  // one trial folder
    s.trials.push_back({trial_index(r.dir), r.dir, TrialStartKind::kResume, 0, false});
  } else if (runfolder::has_run_plan(r.dir)) {
    const runfolder::RunPlan plan = runfolder::read_run_plan(r.dir);
    for (const runfolder::PlannedTrial& t : plan.trials) {
      const std::string dir = trial_dir_in(r.dir, t.trial);
      const bool fresh = !io::has_snapshot(dir);
      s.trials.push_back({t.trial, dir, fresh ? TrialStartKind::kFresh : TrialStartKind::kResume, t.seed, fresh});
    }
    for (const std::string& d : snapshot_folders(r.dir))
      if (std::none_of(s.trials.begin(), s.trials.end(),
                       [&](const ScheduledTrial& w) { return fs::path(w.dir) == fs::path(d); }))
        s.notes.push_back(fmt::format("{} holds a snapshot but is not a trial {} plans: left alone (resume it by its "
                                      "folder)",
                                      d, runfolder::run_plan_path(r.dir)));
    if (std::any_of(s.trials.begin(), s.trials.end(), [](const ScheduledTrial& w) { return w.planned_only; })) {
      s.config = planned_config(r.dir, plan, s.trials);
      s.has_config = true;
    }
  } else {
    for (const std::string& d : snapshot_folders(r.dir))
      s.trials.push_back({trial_index(d), d, TrialStartKind::kResume, 0, false});
    if (s.trials.empty())
      throw InputError(fmt::format("{}: no snapshot here (expected {} in a trial folder, or {} or trial_KK folders "
                                   "with a snapshot in a run folder)",
                                   r.dir, io::kSnapshotFile, runfolder::kRunPlanFile));
    s.notes.push_back(fmt::format("{} has no {} (a run folder of an erl2d before run plans): resuming its trial "
                                  "folders that hold a snapshot; trials that never started are not known here",
                                  r.dir, runfolder::kRunPlanFile));
  }
  // The default parallel count from the first trial's tasks per generation (its folder's config,
  // else the planned config); 1 when neither reads (the trial's own resume reports what is wrong).
  int tasks = 0;
  if (!s.trials.empty()) {
    const ScheduledTrial& first = s.trials.front();
    if (first.kind == TrialStartKind::kFresh) {
      tasks = tasks_per_generation(s.config.experiment);
    } else {
      try {
        tasks = tasks_per_generation(load_config((fs::path(first.dir) / runfolder::kConfigFile).string()).experiment);
      } catch (const InputError&) {
        tasks = 0;
      }
    }
  }
  const int count = static_cast<int>(s.trials.size());
  s.parallel = r.parallel_trials > 0 ? r.parallel_trials
               : tasks > 0           ? default_parallel_trials(threads, tasks, count)
                                     : 1;
  return s;
}

RunOutcome execute_run(const RunSchedule& s, EvaluationDispatcher& dispatcher, const StopRule& stop,
                       RunObserver& observer) {
  for (const std::string& n : s.notes) observer.note(n);
  const int count = static_cast<int>(s.trials.size());
  SerialObserver serial(observer, count);
  std::vector<char> complete(s.trials.size(), 0);
  std::vector<int> failed(s.trials.size(), 0);
  LivenessBeat liveness;  // trial_KK/liveness.json while a trial runs: a page tells running from killed
  run_concurrently(count, s.parallel, [&](int k) {
    const ScheduledTrial& w = s.trials[static_cast<std::size_t>(k)];
    if (stop.interrupted()) return;  // a signal or the deadline: the trials not started stay so
    serial.started({w.trial, w.dir, w.kind, w.planned_only});
    const auto t0 = Clock::now();
    const TrialProgressFn progress = [&](const TrialProgress& p) { serial.progress(p); };
    TrialSummary summary;
    liveness.begin(w.dir);
    try {
      if (w.kind == TrialStartKind::kFresh) {
        summary = run_trial(s.config, w.trial, w.seed, w.dir, dispatcher, progress, stop);
      } else {
        std::string warning;
        summary = resume_trial(w.dir, dispatcher, progress, stop, warning);
        if (!warning.empty()) serial.warning(warning);
      }
    } catch (const std::exception& e) {
      liveness.fail(w.dir, e.what());
      throw;
    } catch (...) {
      liveness.fail(w.dir, "");
      throw;
    }
    liveness.end(w.dir);  // complete, or stopped cleanly with its snapshot written
    serial.finished({w.trial, w.dir, summary, seconds_since(t0)});
    complete[static_cast<std::size_t>(k)] = summary.complete;
    failed[static_cast<std::size_t>(k)] = summary.failed;
  });
  RunOutcome o;
  o.total = count;
  o.complete = static_cast<int>(std::count(complete.begin(), complete.end(), 1));
  for (int f : failed) o.failed_evaluations += f;
  return o;
}

}  // namespace erl2d::exp
