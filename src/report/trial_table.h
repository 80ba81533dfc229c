#pragma once
// One trial as its folder holds it: the manifest and every row of generations.csv, checked.
#include <string>
#include <vector>

#include "report/manifest.h"

namespace erl2d::report {

// One individual in one generation (one row of generations.csv).
struct TrialRow {
  int generation = 0;           // generation index from 0 (RL-only: block of 10 episodes)
  int individual = 0;           // individual id (>= 0), unique within its generation
  int parent = -1;              // id of the parent, -1 for none
  int age = 0;                  // AFPO age, generations (>= 0)
  int segments = 0;             // body segments (>= 0)
  int motors = 0;               // motorized hinges (>= 0)
  double fitness = 0;           // final torso x of the last episode, m; NaN for a failed individual
  double last_return = 0;       // cumulative reward of the last episode; NaN for a failed individual
  std::string morphology_file;  // the body's file, relative to the trial folder
  std::string morphology_hash;  // 16 hex digits
  std::string learner_hash;     // 16 hex digits
  int line = 0;                 // 1-based line in generations.csv, for messages
};

struct TrialTable {
  std::string folder;              // the trial folder as given (messages name files under it)
  Manifest manifest;               // method, trial index, seed, planned size, completeness
  std::vector<TrialRow> rows;      // in file order: generation 0, 1, ..., each exactly `population` rows
  int generations = 0;             // generations present in `rows` (last index + 1; 0 when none)
  std::vector<std::string> notes;  // what was set aside while reading (a cut-off last generation)
};

// The exact header line of generations.csv.
inline constexpr const char* kGenerationsHeader =
    "generation,individual,parent,age,segments,motors,fitness,last_return,morphology_file,morphology_hash,learner_hash";

// Reads FOLDER/manifest.json and FOLDER/generations.csv (each size-capped). InputError
// "FILE:LINE: ..." on a wrong header, a wrong column count, a bad number or hash, generations
// out of order, a repeated individual or a generation of the wrong size. A running trial
// (complete false) may end in a partly written generation: it is dropped with a note.
TrialTable read_trial(const std::string& folder);

// Parses the text of a generations.csv (`file` names it in messages); checks as read_trial.
TrialTable parse_generations_csv(const std::string& text, const std::string& file, const Manifest& manifest);

}  // namespace erl2d::report
