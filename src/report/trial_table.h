#pragma once
// One trial as its folder holds it: the manifest and every row of generations.csv, checked.
#include <string>
#include <vector>

#include "runfolder/generation_row.h"
#include "runfolder/manifest.h"

namespace erl2d::report {

using Manifest = runfolder::Manifest;
using TrialRow = runfolder::GenerationRow;  // one individual in one generation

struct TrialTable {
  std::string folder;              // the trial folder as given (messages name files under it)
  Manifest manifest;               // method, trial index, seed, planned size, completeness
  std::vector<TrialRow> rows;      // in file order: generation 0, 1, ..., each exactly `population` rows
  std::vector<int> lines;          // lines[i]: the 1-based line of rows[i] in generations.csv, for messages
  int generations = 0;             // generations present in `rows` (last index + 1; 0 when none)
  std::vector<std::string> notes;  // what was set aside while reading (a cut-off last generation)
  std::string label;               // the group it reports under (erl2d report --label); empty = its method
};

// Reads FOLDER/manifest.json and FOLDER/generations.csv (each size-capped). InputError
// "FILE:LINE: ..." on a wrong header, a wrong column count, a bad number or hash, generations
// out of order, a repeated individual or a generation of the wrong size. A running trial
// (complete false) may end in a partly written generation: it is dropped with a note.
TrialTable read_trial(const std::string& folder);

// Parses the text of a generations.csv (`file` names it in messages); checks as read_trial.
TrialTable parse_generations_csv(const std::string& text, const std::string& file, const Manifest& manifest);

// The rows already read (`lines` their lines in `file`, or empty), checked as read_trial.
TrialTable trial_table(std::vector<TrialRow> rows, std::vector<int> lines, const std::string& file,
                       const Manifest& manifest);

}  // namespace erl2d::report
