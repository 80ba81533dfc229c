#include "serve/catalog.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>

#include "core/error.h"
#include "core/utc_time.h"
#include "io/snapshot_file.h"
#include "runfolder/run_plan.h"
#include "runfolder/table_file.h"
#include "runfolder/timing_row.h"
#include "runfolder/trial_files.h"

namespace erl2d::serve {
namespace {

namespace fs = std::filesystem;

// "size:mtime" of each file a trial view is made of; a file being replaced shows a new one.
std::string fingerprint(const std::string& dir) {
  std::string out;
  // Not liveness.json: its heartbeat is rewritten every 2 s; it is read on its own every refresh.
  for (const char* f : {runfolder::kManifestFile, runfolder::kGenerationsFile, runfolder::kTimingFile,
                        "snapshot.bin"}) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / f;
    const auto size = fs::file_size(p, ec);
    if (ec) {
      out += "-;";
      continue;
    }
    const auto time = fs::last_write_time(p, ec);
    out += fmt::format("{}:{};", size, ec ? 0 : time.time_since_epoch().count());
  }
  return out;
}

}  // namespace

bool inside(const std::string& root, const std::string& path) {
  std::error_code ec;
  const fs::path r = fs::canonical(root, ec);
  if (ec) return false;
  const fs::path p = fs::canonical(path, ec);
  if (ec) return false;
  const auto [end, _] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
  return end == r.end();
}

namespace {

// A process on this host that no longer exists (kill(pid, 0) says ESRCH).
bool process_gone(std::int64_t pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// The state of a trial from what was read of it.
void decide_state(TrialView& v, const std::string& host, std::int64_t now_ms) {
  if (!v.table) return;  // not started or unreadable: decided where read
  const std::string resume = fmt::format("erl2d resume {}", v.dir);
  v.resume.clear();
  if (v.liveness && !v.liveness->failed.empty()) {
    v.state = TrialState::kFailed;
    v.detail = fmt::format("ended on an error on {} (pid {}): {}", v.liveness->host, v.liveness->pid, v.liveness->failed);
    if (v.snapshot) v.resume = resume;
    return;
  }
  if (v.table->manifest.complete) {
    v.state = TrialState::kComplete;
    v.detail = fmt::format("{} of {} generations", v.generations_done(), v.planned());
    return;
  }
  if (v.liveness) {
    const bool stale = runfolder::heartbeat_stale(*v.liveness, now_ms);
    const bool gone = v.liveness->host == host && process_gone(v.liveness->pid);
    if (!stale && !gone) {
      v.state = TrialState::kRunning;
      v.detail = fmt::format("on {} (pid {}) since {}", v.liveness->host, v.liveness->pid, v.liveness->started_utc);
      return;
    }
    v.state = TrialState::kKilled;
    v.detail = gone ? fmt::format("its process (pid {} on {}) ended without a clean stop; last heartbeat {}",
                                  v.liveness->pid, v.liveness->host, v.liveness->heartbeat_utc)
                    : fmt::format("no heartbeat from {} (pid {}) since {}", v.liveness->host, v.liveness->pid,
                                  v.liveness->heartbeat_utc);
  } else {
    v.state = TrialState::kStopped;
    v.detail = v.snapshot ? "stopped cleanly after a snapshot" : "stopped before its first snapshot";
  }
  v.resume = v.snapshot ? resume : "";
  if (!v.snapshot) v.detail += fmt::format(" (no snapshot: erl2d run again with --force starts it anew)");
}

}  // namespace

const char* state_name(TrialState s) {
  switch (s) {
    case TrialState::kRunning: return "running";
    case TrialState::kKilled: return "killed";
    case TrialState::kStopped: return "stopped";
    case TrialState::kComplete: return "complete";
    case TrialState::kFailed: return "failed";
    case TrialState::kNotStarted: return "not started";
    case TrialState::kUnreadable: return "unreadable";
  }
  return "";
}

const TrialView* CatalogState::find(int run, int trial) const {
  if (run < 0 || run >= static_cast<int>(runs.size())) return nullptr;
  for (const TrialView& t : runs[static_cast<std::size_t>(run)].trials)
    if (t.trial == trial) return &t;
  return nullptr;
}

Catalog::Catalog(std::vector<ServedFolder> folders)
    : folders_(std::move(folders)), state_(std::make_shared<CatalogState>()) {}

TrialView Catalog::read_trial_view(int run, int trial, const std::string& dir) const {
  TrialView v;
  v.run = run;
  v.trial = trial;
  v.dir = dir;
  try {
    v.table = report::read_trial(dir);
    if (v.trial < 0) v.trial = v.table->manifest.trial;  // a trial folder not named trial_KK
    try {
      v.liveness = runfolder::read_liveness(dir);
    } catch (const InputError& e) {  // a damaged record says nothing of the process: shown, not trusted
      v.liveness.reset();
      v.detail = e.what();
    }
    std::error_code ec;
    v.snapshot = fs::exists(io::snapshot_path(dir), ec);
    const std::string timing = (fs::path(dir) / runfolder::kTimingFile).string();
    if (fs::exists(timing, ec)) {
      const auto rows = runfolder::read_table<runfolder::TimingRow>(timing).rows;
      const std::size_t n = std::min<std::size_t>(rows.size(), 5);
      double sum = 0;
      for (std::size_t i = rows.size() - n; i < rows.size(); ++i) sum += rows[i].seconds;
      if (n > 0) v.seconds_per_generation = sum / static_cast<double>(n);
    }
  } catch (const std::exception& e) {
    v.table.reset();
    if (v.trial < 0) v.trial = 0;
    v.state = TrialState::kUnreadable;
    v.detail = e.what();
  }
  return v;
}

void Catalog::refresh() {
  auto next = std::make_shared<CatalogState>();
  const std::string host = runfolder::this_host();
  const std::int64_t now = unix_ms_now();
  bool changed = false;
  std::map<std::string, Cached> cache;
  for (std::size_t r = 0; r < folders_.size(); ++r) {
    RunView run;
    run.index = static_cast<int>(r);
    run.dir = folders_[r].dir;
    run.label = folders_[r].label;
    std::vector<std::pair<int, std::string>> trials;  // index, folder
    try {
      if (runfolder::is_trial_folder(run.dir)) {
        trials.push_back({runfolder::trial_index_of_folder(run.dir).value_or(-1), run.dir});
        run.config = (fs::path(run.dir) / runfolder::kConfigFile).string();
      } else {
        std::error_code ec;
        if (!fs::is_directory(run.dir, ec))
          throw InputError(fmt::format("{}: no such folder (a run folder holds trial_KK folders)", run.dir));
        for (const std::string& t : runfolder::trial_folders_in(run.dir))
          trials.push_back({runfolder::trial_index_of_folder(t).value_or(0), t});
        if (runfolder::has_run_plan(run.dir)) {
          const runfolder::RunPlan plan = runfolder::read_run_plan(run.dir);
          run.config = plan.config;
          run.method = plan.method;
          for (const runfolder::PlannedTrial& p : plan.trials)
            if (std::none_of(trials.begin(), trials.end(), [&](const auto& t) { return t.first == p.trial; }))
              trials.push_back({p.trial, ""});
          std::sort(trials.begin(), trials.end());
        }
        if (trials.empty() && !runfolder::has_run_plan(run.dir))
          throw InputError(fmt::format("{}: neither a trial folder (no {}) nor a run folder (no trial_KK folder, no {})",
                                       run.dir, runfolder::kManifestFile, runfolder::kRunPlanFile));
      }
    } catch (const std::exception& e) {
      run.error = e.what();
    }
    for (const auto& [index, dir] : trials) {
      TrialView v;
      if (dir.empty()) {
        v.run = run.index;
        v.trial = index;
        v.dir = (fs::path(run.dir) / runfolder::trial_folder_name(index)).string();
        v.state = TrialState::kNotStarted;
        v.detail = "planned in run.json, not started yet";
        v.resume = fmt::format("erl2d resume {}", run.dir);
      } else if (!inside(run.dir, dir)) {
        v.run = run.index;
        v.trial = index;
        v.dir = dir;
        v.state = TrialState::kUnreadable;
        v.outside = true;
        v.detail = "a link that leads out of the run folder: not shown (serve shows only what is inside the folders "
                   "it was given)";
      } else {
        const std::string print = fingerprint(dir);
        const auto old = cache_.find(dir);
        if (old != cache_.end() && old->second.fingerprint == print) {
          v = old->second.view;
          if (v.table) {  // the heartbeat (or a failure) since: the state may have changed
            try {
              v.liveness = runfolder::read_liveness(dir);
            } catch (const std::exception&) {
              v.liveness.reset();  // being replaced this instant, or damaged: as if absent until the next look
            }
          }
        } else {
          v = read_trial_view(run.index, index, dir);
          changed = true;
        }
        const TrialState before = v.state;
        const std::string detail = v.detail;
        decide_state(v, host, now);
        if (v.state != before || v.detail != detail) changed = true;
        v.eta_s = -1;
        if (v.state == TrialState::kRunning && v.seconds_per_generation >= 0)
          v.eta_s = v.seconds_per_generation * std::max(0, v.planned() - v.generations_done());
        cache[dir] = {print, v};
      }
      run.trials.push_back(std::move(v));
    }
    if (run.method.empty())
      for (const TrialView& t : run.trials)
        if (t.table) {
          run.method = t.table->manifest.method;
          break;
        }
    const bool unfinished = std::any_of(run.trials.begin(), run.trials.end(), [](const TrialView& t) {
      return t.state == TrialState::kStopped || t.state == TrialState::kKilled || t.state == TrialState::kNotStarted;
    });
    const bool running = std::any_of(run.trials.begin(), run.trials.end(),
                                     [](const TrialView& t) { return t.state == TrialState::kRunning; });
    if (unfinished && !running) run.resume = fmt::format("erl2d resume {}", run.dir);
    next->runs.push_back(std::move(run));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // A trial or run that came or went changes the page too.
  if (!changed && next->runs.size() == state_->runs.size())
    for (std::size_t r = 0; r < next->runs.size() && !changed; ++r)
      changed = next->runs[r].trials.size() != state_->runs[r].trials.size() ||
                next->runs[r].error != state_->runs[r].error ||
                next->runs[r].trials.empty() != state_->runs[r].trials.empty();
  else if (!changed)
    changed = true;
  next->version = state_->version + (changed || state_->version == 0 ? 1 : 0);
  cache_ = std::move(cache);
  state_ = std::move(next);
  changed_.notify_all();
}

std::shared_ptr<const CatalogState> Catalog::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

std::uint64_t Catalog::wait_for_change(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return stopping_ || state_->version != seen; });
  return state_->version;
}

void Catalog::wake_all() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopping_ = true;
  changed_.notify_all();
}

}  // namespace erl2d::serve
