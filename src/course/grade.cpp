#include "course/grade.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "course/golden.h"
#include "course/rules.h"

namespace erl2d::course {

CourseScore grade_course(const evo::Selection& selection, const std::string& rules_path, const std::string& trial_dir,
                         const std::string& golden_path, int generations, const std::string& handout_path) {
  if (rules_path.empty() && trial_dir.empty()) throw InputError("course grading: give a rules file, a trial folder, or both");
  if (!trial_dir.empty() && golden_path.empty()) throw InputError("course grading: give the golden with the trial folder");
  CourseScore s;
  if (!rules_path.empty()) {
    const RulesResult r = grade_course_rules(selection, rules_path, handout_path);
    s.report += r.message;
    s.earned += r.earned;
    s.points += r.points;
    for (const auto& rule : r.rules)
      if (rule.earned < rule.rule.points) s.lost.push_back(rule.rule.key);
  }
  if (!trial_dir.empty()) {
    const GradeResult g = grade_against_course_golden(trial_dir, golden_path, generations);
    const int trial = g.pass ? kCourseTrialPoints
                      : g.generations > 1 ? kCourseTrialPoints * std::max(0, g.matched - 1) / (g.generations - 1)
                                          : 0;
    const std::string matched = g.pass ? std::string("every generation equal bit for bit")
                                       : fmt::format("{} of generations 1-{} equal before the first difference",
                                                     std::max(0, g.matched - 1), g.generations - 1);
    s.report += fmt::format("trial ({}, generations 0-{}{}): {}/{}, {}\n{}\n", golden_path, g.generations - 1,
                            generations > 0 ? ", a prefix" : "", trial, kCourseTrialPoints, matched, g.message);
    s.earned += trial;
    s.points += kCourseTrialPoints;
    if (!g.pass) s.lost.push_back("trial");
  }
  std::string lost_words;
  for (const auto& k : s.lost) {
    if (!lost_words.empty()) lost_words += ", ";
    lost_words += k;
  }
  const char* partial = trial_dir.empty()    ? " (rules only: the trial is graded by tools/grade)"
                        : rules_path.empty() ? " (trial only)"
                        : generations > 0    ? " (the trial compared on a prefix only: tools/grade without --generations grades it all)"
                                             : "";
  if (s.full_marks())
    s.report += fmt::format("SCORE: {}/{}, full marks{}\n", s.earned, s.points, partial);
  else
    s.report += fmt::format("SCORE: {}/{}{}; points lost in: {}\n", s.earned, s.points, partial, lost_words);
  return s;
}

}  // namespace erl2d::course
