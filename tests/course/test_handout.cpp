// The handout's rules are data (docs/course/rules/handout.csv), read through runfolder's table
// reader: the published one lists every rule the grader tests with 60 points in all, the report
// takes its words and advice from it, and a bad handout is refused naming the file and line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "course/rules.h"
#include "evo/registry.h"
#include "support/files.h"

namespace fs = std::filesystem;
using namespace erl2d;
using Catch::Matchers::Contains;

namespace {

const std::string kRules = ERL2D_SOURCE_DIR "/docs/course/rules/tournament.csv";

// The published handout with `from` replaced by `to` (once).
std::string edited_handout(const std::string& from, const std::string& to) {
  std::string text = test::slurp(course::handout_path(kRules));
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("the published handout lists every rule the grader tests, 60 points in all", "[course][handout]") {
  const std::vector<course::Rule> rules = course::read_handout(course::handout_path(kRules));
  REQUIRE(rules.size() == std::size(course::kRuleKeys));
  int points = 0;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    CHECK(rules[i].key == course::kRuleKeys[i]);
    CHECK_FALSE(rules[i].words.empty());
    CHECK_FALSE(rules[i].advice.empty());
    points += rules[i].points;
  }
  CHECK(points == 60);
}

TEST_CASE("the two tracks' handouts: the same rules and points, each in its own language", "[course][handout]") {
  const std::vector<course::Rule> cpp = course::read_handout(course::handout_path(kRules));
  const std::vector<course::Rule> py =
      course::read_handout((fs::path(kRules).parent_path() / "handout_python.csv").string());
  REQUIRE(py.size() == cpp.size());
  for (std::size_t i = 0; i < cpp.size(); ++i) {
    INFO(cpp[i].key);
    CHECK(py[i].key == cpp[i].key);
    CHECK(py[i].points == cpp[i].points);
    auto mentions = [](const course::Rule& r, const std::string& token) {
      return (r.words + " " + r.advice).find(token) != std::string::npos;
    };
    for (const char* cpp_only : {"std::", ".size()", "erase", "kTournamentSize"}) CHECK_FALSE(mentions(py[i], cpp_only));
    for (const char* py_only : {"len(", "math.", "//", "sorted(", "TOURNAMENT_SIZE", "False"})
      CHECK_FALSE(mentions(cpp[i], py_only));
  }
}

TEST_CASE("the rules report takes the handout's words and advice from the file beside the rules", "[course][handout]") {
  const fs::path dir = test::fresh_dir("course_handout");
  fs::copy_file(kRules, dir / "tournament.csv");
  test::spit(dir / "handout.csv", edited_handout("the survivors are returned in ascending order of index",
                                            "survivors come back sorted by index (edited)"));
  const auto selection = evo::make_selection("keep-best-half");  // not the course's: it loses points
  const course::RulesResult r = course::grade_course_rules(*selection, (dir / "tournament.csv").string());
  CHECK_THAT(r.message, Contains("sorted: survivors come back sorted by index (edited)"));
  CHECK(r.points == 60);
  CHECK(r.earned < 60);
  CHECK_THAT(r.message, Contains("advice: "));
  fs::remove(dir / "handout.csv");
  CHECK_THROWS_WITH(course::grade_course_rules(*selection, (dir / "tournament.csv").string()),
                    Contains((dir / "handout.csv").string() + ": no such handout file"));
  // A rules file apart from its handout: the handout named (erl2d grade --handout, erl2d.grade(handout=)).
  const course::RulesResult named =
      course::grade_course_rules(*selection, (dir / "tournament.csv").string(), course::handout_path(kRules));
  CHECK_THAT(named.message, Contains("sorted: the survivors are returned in ascending order of index"));
  fs::remove_all(dir);
}

TEST_CASE("a bad handout is refused naming the file, the line and the rule", "[course][handout]") {
  const fs::path dir = test::fresh_dir("course_bad_handout");
  const std::string file = (dir / "handout.csv").string();
  test::spit(file, edited_handout("\ntie-age,", "\ntie-old,"));
  CHECK_THROWS_WITH(course::read_handout(file), Contains(file + ":8:") && Contains("rule 'tie-old' is none the grader knows"));
  test::spit(file, edited_handout("\ntie-age,", "\ncount,"));
  CHECK_THROWS_WITH(course::read_handout(file), Contains(file + ":8:") && Contains("rule 'count' is listed twice"));
  std::string missing = test::slurp(course::handout_path(kRules));
  missing.erase(missing.find("\nnan,") + 1, missing.find('\n', missing.find("\nnan,") + 1) - missing.find("\nnan,"));
  test::spit(file, missing);
  CHECK_THROWS_WITH(course::read_handout(file), Contains("rule 'nan' is missing"));
  test::spit(file, edited_handout(",6,", ",six,"));
  CHECK_THROWS_AS(course::read_handout(file), InputError);
  fs::remove_all(dir);
}
