#pragma once
// What erl2d serve knows of its run folders: every run and trial, its state and its complete rows,
// re-read from the files when they change. It only reads: nothing is written, locked or renamed
// in a folder, and every file it reads a run writes whole (an atomic rename), so a row is never
// seen half written.
//
// A trial's state, from its files (runfolder/trial_files.h):
//   complete    manifest.json says so
//   failed      liveness.json says the trial ended on an error (its text is shown)
//   running     liveness.json's heartbeat is fresh (and, on this host, its process exists)
//   killed      liveness.json is left with an old heartbeat or a process that is gone: the process
//               ended without a clean stop; resumable from its last snapshot
//   stopped     not complete, no liveness.json: stopped cleanly (a signal, --stop-after, a deadline)
//   not started planned by run.json, no folder yet
//   unreadable  a file of the trial does not read (the message names it), or the trial folder is a
//               link that leads out of the run folder (not read at all); other trials go on
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "report/trial_table.h"
#include "runfolder/liveness.h"

namespace erl2d::serve {

enum class TrialState { kRunning, kKilled, kStopped, kComplete, kFailed, kNotStarted, kUnreadable };
const char* state_name(TrialState s);  // "running", "killed", ...

struct TrialView {
  int run = 0, trial = 0;
  std::string dir;                        // the trial folder
  TrialState state = TrialState::kNotStarted;
  std::string detail;                     // what the state rests on, in words (host and pid, the error, ...)
  std::string resume;                     // the command that continues it ("" when there is nothing to continue)
  std::optional<report::TrialTable> table;  // its manifest and complete generations (absent: not started, unreadable)
  std::optional<runfolder::Liveness> liveness;
  double seconds_per_generation = -1;     // from timing.csv: the mean of its last 5 rows (-1: none)
  double eta_s = -1;                      // running: the generations left at that pace (-1: unknown)
  bool snapshot = false;                  // holds snapshot.bin (a resume continues from it)
  bool outside = false;                   // a link that leads out of its run folder: nothing of it is served
  int generations_done() const { return table ? table->generations : 0; }
  int planned() const { return table ? table->manifest.planned_generations : 0; }
};

struct RunView {
  int index = 0;
  std::string dir;            // as given to serve
  std::string label;          // --label NAME ("" without)
  std::string config;         // the config file its run.json plans, or its trial's config.toml
  std::string method;         // from run.json or the first trial's manifest
  std::string resume;         // the command that continues every unfinished trial ("" when none is left)
  std::string error;          // the folder cannot be read as a run or trial folder
  std::vector<TrialView> trials;
};

struct CatalogState {
  std::uint64_t version = 0;  // grows whenever something a page shows changed
  std::vector<RunView> runs;
  const TrialView* find(int run, int trial) const;
};

// Whether `path` (links followed) lies inside the folder `root` (links followed).
bool inside(const std::string& root, const std::string& path);

struct ServedFolder {
  std::string dir;
  std::string label;  // "" unless --label NAME=DIR
};

class Catalog {
 public:
  explicit Catalog(std::vector<ServedFolder> folders);

  // Re-reads what changed since the last refresh (file sizes and times; a heartbeat growing old).
  void refresh();
  std::shared_ptr<const CatalogState> state() const;
  // Blocks until the version passes `seen` or `timeout` ends; returns the version then.
  std::uint64_t wait_for_change(std::uint64_t seen, std::chrono::milliseconds timeout) const;
  // Wakes every waiter (the server is stopping).
  void wake_all();

 private:
  struct Cached {
    std::string fingerprint;  // sizes and times of the files a trial page shows
    TrialView view;
  };
  TrialView read_trial_view(int run, int trial, const std::string& dir) const;
  std::vector<ServedFolder> folders_;
  std::map<std::string, Cached> cache_;  // trial folder -> what was read
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::shared_ptr<const CatalogState> state_;
  bool stopping_ = false;
};

}  // namespace erl2d::serve
