#pragma once
// The course's score (docs/course/assignment.md): the rules part (rules.h, 60 points)
// and the trial part (golden.h, 40 points) added up, and the report `erl2d grade` prints.
// One function for every grader of the course: the CLI (cli/cmd_grade.cpp, with the binary's
// "tournament") and the Python module (erl2d.grade, with a Python function as the selection).
#include <string>
#include <vector>

#include "evo/selection.h"

namespace erl2d::course {

constexpr int kCourseTrialPoints = 40;  // the rules carry the other 60 (course_rules.cpp)

struct CourseScore {
  int earned = 0, points = 0;
  std::vector<std::string> lost;  // the rules' keys that lost points, then "trial"
  std::string report;             // the rules' lines, the trial's line and message, the SCORE line
  bool full_marks() const { return earned == points; }
};

// Grades `selection` on the rules file (when rules_path is not empty) and trial folder
// `trial_dir` against the course golden (when trial_dir is not empty; `generations` as in
// grade_against_course_golden: 0 = all the golden has). At least one of the two must be given
// (InputError otherwise); a missing or malformed file is an InputError naming it. The rules'
// words come from `handout_path`, or when it is empty from the handout beside the rules file.
CourseScore grade_course(const evo::Selection& selection, const std::string& rules_path, const std::string& trial_dir,
                         const std::string& golden_path, int generations, const std::string& handout_path = "");

}  // namespace erl2d::course
