#pragma once
// Paths of the report fixtures (tests/data/report) and a few helpers for the report tests.
#include <string>
#include <vector>

#include "report/aggregate.h"
#include "report/trial_folders.h"
#include "report/trial_table.h"

namespace erl2d::test {

inline std::string report_data(const std::string& rel) { return ERL2D_SOURCE_DIR "/tests/data/report/" + rel; }

// Reads every trial under `dirs` (trial or run folders), in their order, as `erl2d report` does.
inline std::vector<report::TrialTable> fixture_trials(const std::vector<std::string>& dirs) {
  std::vector<report::TrialTable> trials;
  for (const std::string& f : report::find_trial_folders(dirs)) trials.push_back(report::read_trial(f));
  return trials;
}

// ... and aggregates them.
inline report::Summary summarize(const std::vector<std::string>& dirs) { return report::aggregate(fixture_trials(dirs)); }

}  // namespace erl2d::test
