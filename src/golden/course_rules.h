#pragma once
// Rule-level grading of the course's tournament selection (docs/course/assignment.md): the
// student's operator runs on synthetic populations, each made to exercise one rule of the
// handout (survivor count, tournament size, draws with replacement, removal keeping order,
// higher fitness wins, ties to the lower age, then to the lower index, NaN below every number,
// sorted output), and its survivors are compared with the expected ones bit for bit.
//
// Rules file (docs/course/rules/tournament.csv): comment lines ("# ..."), then the header
//   rule,case,seed,ids,ages,fitness,survivors,next_u64
// and one row per population: ids, ages, fitness and survivors are lists separated by spaces
// (fitness as shortest decimals or "nan"); seed keys the selection stream
// (Stream(seed, Purpose::kSelection)); next_u64 is the stream's next_u64() after survivors() (it
// tells whether the operator drew exactly what the rule says). Written by `erl2d grade
// --write-rules FILE` from the operator the binary holds (for the course's instructor: the
// reference build), so the expected survivors are data, not code.
#include <cstdint>
#include <string>
#include <vector>

#include "evo/selection.h"

namespace erl2d::golden {

// One synthetic population and what the rule says survives it.
struct RuleCase {
  std::string rule;  // a key of course_rules()
  std::string name;  // "tie-age-2"
  std::uint64_t seed = 0;
  std::vector<std::uint64_t> ids;
  std::vector<int> ages;
  std::vector<double> fitness;
  std::vector<std::size_t> survivors;  // expected (empty in course_rule_cases())
  std::uint64_t next_u64 = 0;          // expected
  int line = 0;                        // in the rules file; 0 when built
};

// A rule of the handout and its points.
struct Rule {
  std::string key;     // "tie-age"
  int points = 0;
  std::string words;   // the rule in the handout's words
  std::string advice;  // what to check when it fails
};

const std::vector<Rule>& course_rules();
// The built-in populations (expected survivors not filled in).
std::vector<RuleCase> course_rule_cases();
// The rules file of `selection` on the built-in populations; `note` is the first comment line.
std::string course_rules_text(const evo::Selection& selection, const std::string& note);
// Reads a rules file; InputError naming the file and line when malformed.
std::vector<RuleCase> read_course_rules(const std::string& path);

struct RuleScore {
  const Rule* rule = nullptr;
  int earned = 0;
  std::string failure;  // the first differing population, in words ("" when earned == points)
};

struct RulesResult {
  std::vector<RuleScore> rules;  // in course_rules() order
  int earned = 0, points = 0;
  std::string message;  // one line per rule, failures explained
};

RulesResult grade_course_rules(const evo::Selection& selection, const std::string& rules_path);

}  // namespace erl2d::golden
