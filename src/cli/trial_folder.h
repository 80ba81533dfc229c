#pragma once
// What replay and render read from a trial folder: the folder itself (a run folder with
// trial_KK/ inside is accepted with a trial index), its config, and one generation's rows of
// generations.csv as the text the trial wrote (text compares bit for bit: floats are written
// as shortest round-trip decimals).
#include <string>
#include <vector>

#include "exp/config.h"

namespace erl2d::cli {

// DIR when it holds generations.csv, else DIR/trial_KK for `trial`; InputError when neither does.
std::string resolve_trial_folder(const std::string& dir, int trial);

// The trial's resolved config (TRIAL/config.toml).
exp::Config trial_config(const std::string& trial_dir);

struct CsvRow {
  std::uint64_t individual = 0;  // id
  std::string parent, age, segments, motors;  // as written
  std::string fitness;           // final x, shortest decimal of the float
  std::string last_return;       // shortest decimal of the double
  std::string morphology_file;   // relative to the trial folder
  std::string learner_hash;      // 16 hex digits
  float fitness_value = 0;       // fitness read back (exact: the text is a float's)
};

// The rows of generation g, in population order; InputError naming the file when it has none.
std::vector<CsvRow> generation_rows(const std::string& trial_dir, int g);

// Index of the best row: highest fitness, NaN lowest, ties to the lower id (as the trial's best/).
std::size_t best_row(const std::vector<CsvRow>& rows);

}  // namespace erl2d::cli
