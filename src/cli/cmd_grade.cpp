// erl2d grade TRIAL_DIR --golden FILE [--generations N]: the course's comparison of a trial with
// its golden (PASS, or the first difference in words); exit 0 on PASS, 1 on a difference.
// erl2d grade TRIAL_DIR --write-golden FILE --note TEXT: writes a golden from a trial (for
// whoever prepares the course, from a run of the reference solution).
// tools/grade runs the assignment and calls this; docs/course/assignment.md.
#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "core/file_io.h"
#include "golden/course_golden.h"

namespace erl2d::cli {
namespace {

struct GradeArgs {
  std::string dir;
  std::string golden;
  std::string write_golden;
  std::string note = "erl2d course golden";
  int generations = 0;
};

int run_grade(const GradeArgs& a) {
  if (!a.write_golden.empty()) {
    write_file_atomically(a.write_golden, golden::course_golden_text(a.dir, a.note));
    fmt::print("wrote {} from {}\n", a.write_golden, a.dir);
    return 0;
  }
  if (a.golden.empty()) throw InputError("erl2d grade: give --golden FILE (or --write-golden FILE)");
  const golden::GradeResult r = golden::grade_against_course_golden(a.dir, a.golden, a.generations);
  fmt::print("{}\n", r.message);
  return r.pass ? 0 : 1;
}

}  // namespace

Run setup_grade(CLI::App& sub) {
  auto a = std::make_shared<GradeArgs>();
  sub.add_option("trial", a->dir, "Trial folder (trial_KK, holding generations.csv and manifest.json)")->required();
  sub.add_option("--golden", a->golden, "Course golden to compare with (golden/course/tournament.csv)");
  add_decimal_option(sub, "--generations", a->generations, "Compare only generations 0..N-1 (default: all)", 0, 100000);
  sub.add_option("--write-golden", a->write_golden, "Write the trial as a golden file instead of comparing");
  sub.add_option("--note", a->note, "First comment line of a written golden");
  return [a] { return run_grade(*a); };
}

}  // namespace erl2d::cli
