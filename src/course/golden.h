#pragma once
// The course's golden trajectory (docs/course/assignment.md): a trial's generations.csv with its
// floats also written in hex, and the comparison that `tools/grade` prints for a student.
//
// It is the [generations] section of the trial golden (trial_golden.h) for one trial, without
// the trial column, in a layout of its own (below) because the course golden was published in
// it: the same rows, cells and comparison as every trial golden.
//
// Golden file: two comment lines ("# ..."; the second is "# config_hash <16 hex digits>"), then
//   generation,individual,parent,age,segments,motors,fitness,fitness_hex,last_return,
//   last_return_hex,morphology_hash,learner_hash
// fitness is the float of generations.csv (shortest decimal, and %a hex of that float),
// last_return the double (shortest decimal and hex).
#include <string>

namespace erl2d::course {

// The golden text of trial folder `dir` (its generations.csv and manifest.json); `note` becomes
// the first comment line. InputError naming the file when either is missing or malformed.
std::string course_golden_text(const std::string& dir, const std::string& note);

struct GradeResult {
  bool pass = false;      // every compared row equals the golden bit for bit
  std::string message;    // "PASS: ..." or the first difference, in words
  int generations = 0;    // generations compared
  int matched = 0;        // leading generations equal to the golden (== generations on PASS)
};

// Compares trial folder `dir` with the golden file: the first `generations` generations (0 =
// all the golden has). InputError when a file is missing or malformed.
GradeResult grade_against_course_golden(const std::string& dir, const std::string& golden_path, int generations);

}  // namespace erl2d::course
