// erl2d grade [TRIAL_DIR --golden FILE] [--rules FILE] [--generations N]: the course's grading of
// the tournament selection (docs/course/assignment.md). --rules runs this binary's "tournament"
// on the synthetic populations of FILE (points per rule); TRIAL_DIR with --golden compares a
// trial with its golden (PASS, or the first difference in words; points for the generations
// that match). Prints the score; exit 0 at full marks only, 1 otherwise.
// erl2d grade TRIAL_DIR --write-golden FILE --note TEXT: writes a golden from a trial;
// erl2d grade --write-rules FILE --note TEXT: writes the rules file from this binary's
// "tournament" (both for whoever prepares the course, with the reference build).
// tools/grade runs the assignment and calls this.
#include <fmt/format.h>

#include <string>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "core/file_io.h"
#include "evo/registry.h"
#include "course/golden.h"
#include "course/grade.h"
#include "course/rules.h"

namespace erl2d::cli {
namespace {

struct GradeArgs {
  std::string dir;
  std::string golden;
  std::string handout;  // --handout: the rules in words (default: beside the rules file)
  std::string rules;
  std::string write_golden;
  std::string write_rules;
  std::string note = "erl2d course golden";
  int generations = 0;
};

int run_grade(const GradeArgs& a) {
  if (!a.write_rules.empty()) {
    const auto selection = evo::make_selection("tournament");
    write_file_atomically(a.write_rules, course::course_rules_text(*selection, a.note));
    fmt::print("wrote {} from this build's tournament selection\n", a.write_rules);
    return 0;
  }
  if (!a.write_golden.empty()) {
    if (a.dir.empty()) throw InputError("erl2d grade --write-golden: give the trial folder");
    write_file_atomically(a.write_golden, course::course_golden_text(a.dir, a.note));
    fmt::print("wrote {} from {}\n", a.write_golden, a.dir);
    return 0;
  }
  if (a.dir.empty() && a.rules.empty())
    throw InputError("erl2d grade: give TRIAL --golden FILE, --rules FILE, or both (or --write-golden / --write-rules)");
  if (!a.dir.empty() && a.golden.empty()) throw InputError("erl2d grade: give --golden FILE with the trial folder");
  const auto selection = evo::make_selection("tournament");
  const course::CourseScore s = course::grade_course(*selection, a.rules, a.dir, a.golden, a.generations, a.handout);
  fmt::print("{}", s.report);
  return s.full_marks() ? 0 : 1;
}

}  // namespace

Run setup_grade(CLI::App& sub) {
  auto a = std::make_shared<GradeArgs>();
  sub.add_option("trial", a->dir, "Trial folder (trial_KK, holding generations.csv and manifest.json)");
  sub.add_option("--golden", a->golden, "Course golden to compare with (golden/course/tournament.csv)");
  sub.add_option("--rules", a->rules, "Rules file: run this build's tournament on its populations (docs/course/rules/tournament.csv)");
  sub.add_option("--handout", a->handout,
                 "The rules in words and their points (default: handout.csv beside the rules file, as "
                 "docs/course/rules/handout.csv is)");
  add_decimal_option(sub, "--generations", a->generations, "Compare only generations 0..N-1 (default: all)", 0, 100000);
  sub.add_option("--write-golden", a->write_golden, "Write the trial as a golden file instead of comparing");
  sub.add_option("--write-rules", a->write_rules, "Write the rules file from this build's tournament selection");
  sub.add_option("--note", a->note, "First comment line of a written golden or rules file");
  return [a] { return run_grade(*a); };
}

}  // namespace erl2d::cli
