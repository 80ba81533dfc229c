#pragma once
// Rule-level grading of the course's tournament selection (docs/course/assignment.md): the
// student's operator runs on synthetic populations, each made to exercise one rule of the
// handout (survivor count, tournament size, draws with replacement, removal keeping order,
// higher fitness wins, ties to the lower age, then to the lower index, NaN below every number,
// sorted output), and its survivors are compared with the expected ones bit for bit.
//
// Rules file (docs/course/rules/tournament.csv): comment lines ("# ..."), then the header
//   rule,case,seed,ids,ages,fitness,survivors,next_u64
// and one row per population (RuleCaseRow): ids, ages, fitness and survivors are lists
// separated by spaces (fitness as shortest decimals or "nan"); seed keys the selection stream
// (Stream(seed, Purpose::kSelection)); next_u64 is the stream's next_u64() after survivors() (it
// tells whether the operator drew exactly what the rule says). Written by `erl2d grade
// --write-rules FILE` from the operator the binary holds (for the course's instructor: the
// reference build), so the expected survivors are data, not code.
//
// Handout file (handout.csv beside the rules file): comment lines, then the header
//   key,points,words,advice
// and one row per rule (Rule): its points, the rule in the handout's words, and the advice a
// student gets when it fails. The prose is data, shipped with the rules in the student kit and
// installed under share/erl2d/docs/course/rules/; which rules exist is the grader's (kRuleKeys).
// Both files are read through runfolder's table reader (runfolder/table_file.h).
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "evo/selection.h"
#include "runfolder/column.h"

namespace erl2d::course {

// The rules the grader knows how to test, in the order of its report when the handout lists
// them so too: a handout must have exactly these keys.
inline constexpr const char* kRuleKeys[] = {"count", "size", "fitness", "replacement", "removal",
                                            "tie-age", "tie-index", "nan", "sorted"};

// A rule of the handout: one row of handout.csv.
struct Rule {
  std::string key;     // "tie-age": one of kRuleKeys
  int points = 0;      // what it is worth (the handout's rules carry 60 of the course's 100)
  std::string words;   // the rule in the handout's words
  std::string advice;  // what to check when it fails
};

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, Rule>
void visit_columns(Row& r, Visit&& v) {
  v(runfolder::Column{.name = "key", .format = runfolder::CellFormat::kText}, r.key);
  v(runfolder::Column{.name = "points", .min = 0}, r.points);
  v(runfolder::Column{.name = "words", .format = runfolder::CellFormat::kQuoted}, r.words);
  v(runfolder::Column{.name = "advice", .format = runfolder::CellFormat::kQuoted}, r.advice);
}

// One row of the rules file as text.
struct RuleCaseRow {
  std::string rule, name;  // name: the "case" column
  std::uint64_t seed = 0;
  std::string ids, ages, fitness, survivors;  // space-separated lists ("(none)": no survivors)
  std::uint64_t next_u64 = 0;
};

template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, RuleCaseRow>
void visit_columns(Row& r, Visit&& v) {
  using runfolder::CellFormat;
  using runfolder::Column;
  v(Column{.name = "rule", .format = CellFormat::kText}, r.rule);
  v(Column{.name = "case", .format = CellFormat::kText}, r.name);
  v(Column{.name = "seed"}, r.seed);
  v(Column{.name = "ids", .format = CellFormat::kText}, r.ids);
  v(Column{.name = "ages", .format = CellFormat::kText}, r.ages);
  v(Column{.name = "fitness", .format = CellFormat::kText}, r.fitness);
  v(Column{.name = "survivors", .format = CellFormat::kText}, r.survivors);
  v(Column{.name = "next_u64"}, r.next_u64);
}

// One synthetic population and what the rule says survives it.
struct RuleCase {
  std::string rule;  // a key of the handout
  std::string name;  // "tie-age-2"
  std::uint64_t seed = 0;
  std::vector<std::uint64_t> ids;
  std::vector<int> ages;
  std::vector<double> fitness;
  std::vector<std::size_t> survivors;  // expected (empty in course_rule_cases())
  std::uint64_t next_u64 = 0;          // expected
  int line = 0;                        // in the rules file; 0 when built
};

// handout.csv in the rules file's folder.
std::string handout_path(const std::string& rules_path);
// Reads a handout; InputError naming the file (and line) when malformed or when its keys are not
// exactly kRuleKeys.
std::vector<Rule> read_handout(const std::string& path);
std::vector<Rule> parse_handout(std::string_view text, const std::string& path);  // the same on its text
// The built-in populations (expected survivors not filled in).
std::vector<RuleCase> course_rule_cases();
// The rules file of `selection` on the built-in populations; `note` is the first comment line.
std::string course_rules_text(const evo::Selection& selection, const std::string& note);
// Reads a rules file; InputError naming the file and line when malformed or when a row's rule
// is not one of kRuleKeys.
std::vector<RuleCase> read_course_rules(const std::string& path);
std::vector<RuleCase> parse_course_rules(std::string_view text, const std::string& path);  // the same on its text

struct RuleScore {
  Rule rule;
  int earned = 0;
  std::string failure;  // the first differing population, in words ("" when earned == points)
};

struct RulesResult {
  std::vector<RuleScore> rules;  // in the handout's order
  int earned = 0, points = 0;
  std::string message;  // one line per rule, failures explained
};

// Grades `selection` on the rules file's populations, with the rules' words from `handout`
// (empty: the handout beside the rules file, handout_path()).
RulesResult grade_course_rules(const evo::Selection& selection, const std::string& rules_path,
                               const std::string& handout = "");

}  // namespace erl2d::course
