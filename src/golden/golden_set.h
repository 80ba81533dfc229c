#pragma once
// A golden set: a folder of trial goldens, such as golden/thesis/ (METHOD/trial_KK.csv, one
// trial each), or a single trial golden file. `erl2d verify RUN --golden SET` finds each run
// trial's golden by method and trial index; `erl2d report SET` reads the trials straight from
// the goldens, so the published tables can be regenerated without rerunning anything.
#include <string>
#include <vector>

#include "golden/verify_run.h"
#include "report/trial_table.h"

namespace erl2d::golden {

// True when PATH is a trial golden file (its first line is "# erl2d golden: trial").
bool is_trial_golden_file(const std::string& path);

// True when PATH is a trial golden file, or a folder that is neither a trial folder
// (manifest.json) nor a run folder (trial_KK subfolders) and holds trial goldens (*.csv, at any
// depth).
bool is_golden_set(const std::string& path);

// The trial golden files of a set, sorted by path (byte-wise). InputError when there are none.
std::vector<std::string> golden_set_files(const std::string& path);

// One trial of a golden set.
struct GoldenTrial {
  std::string method;  // the [trials] row's method
  int trial = 0;       // its trial index
  std::string file;    // the golden file that holds it
};

// Every trial of the set, in file order then row order. InputError when one (method, trial)
// is in two files (naming both).
std::vector<GoldenTrial> golden_set_trials(const std::string& path);

// The trials of a golden set as a report reads trial folders: the manifest's fields from the
// [trials] row and the file's build line, generations.csv's rows from [generations], with the
// numbers a run folder's CSV would give (a float fitness through its shortest decimal), and
// each row's gait from its individual's last episode in [gait] (goldens without [gait]: the
// "not measured" NaN and -1 of a file written before erl2d measured gaits).
std::vector<report::TrialTable> golden_trial_tables(const std::string& path);

// One run trial against the set.
struct SetVerifyLine {
  std::string folder;   // the run's trial folder
  std::string method;   // from its manifest
  int trial = 0;        // from its manifest
  std::string golden;   // the golden file compared with; "" when the set has none for the trial
  VerifyReport report;  // the comparison (empty when there was no golden)
};

struct SetVerifyReport {
  std::vector<SetVerifyLine> trials;      // the run's trials, in folder order
  std::vector<GoldenTrial> absent;        // trials of the set that the run does not hold
  bool identical() const;                 // every run trial has a golden and matches it
};

// Compares every trial folder of RUN_DIR (a trial or a run folder) with its golden in SET.
SetVerifyReport verify_run_against_set(const std::string& run_dir, const std::string& set);

// One line per run trial ("erl trial 3: identical", or its first divergence, notes indented
// below), then the set's trials absent from the run, then a closing line.
std::string describe(const SetVerifyReport& r, const std::string& run_dir, const std::string& set);

}  // namespace erl2d::golden
