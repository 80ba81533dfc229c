#include "course/rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <span>
#include <string_view>

#include "core/error.h"
#include "core/rng.h"
#include "evo/individual.h"
#include "core/file_io.h"
#include "golden/exact_text.h"
#include "runfolder/table_file.h"

namespace erl2d::course {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kLowest = std::numeric_limits<double>::lowest();  // the most negative finite double

// A permutation of 0..n-1 from `rng` (Fisher-Yates with rng.below).
std::vector<int> permutation(std::size_t n, Stream& rng) {
  std::vector<int> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<int>(i);
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[rng.below(i)]);
  return p;
}

RuleCase make_case(const std::string& rule, int k, std::uint64_t seed, std::vector<int> ages, std::vector<double> fitness) {
  RuleCase c;
  c.rule = rule;
  c.name = fmt::format("{}-{}", rule, k);
  c.seed = seed;
  for (std::size_t i = 0; i < ages.size(); ++i) c.ids.push_back(40 + 3 * i + seed % 3);  // ids are not indices
  c.ages = std::move(ages);
  c.fitness = std::move(fitness);
  return c;
}

// n distinct fitness values (from -3 in steps of about 0.25), in random order, and random ages 0-4.
RuleCase distinct_case(const std::string& rule, int k, std::uint64_t seed, std::size_t n) {
  Stream rng(seed, Purpose::kTest);
  const std::vector<int> p = permutation(n, rng);
  std::vector<int> ages;
  std::vector<double> fitness;
  // p is a permutation and the offsets are below 0.25: distinct.
  for (std::size_t i = 0; i < n; ++i) {
    fitness.push_back(0.25 * p[i] - 3.0 + 0.0625 * static_cast<double>(rng.below(4)));
    ages.push_back(static_cast<int>(rng.below(5)));
  }
  return make_case(rule, k, seed, std::move(ages), std::move(fitness));
}

// The values as a rules file's cell: separated by spaces.
std::string list_text(const auto& values, auto&& text) {
  std::string s;
  for (const auto& v : values) {
    if (!s.empty()) s += ' ';
    s += text(v);
  }
  return s;
}

std::string join(const std::vector<std::size_t>& v) {
  return v.empty() ? "(none)" : list_text(v, [](std::size_t x) { return std::to_string(x); });
}

std::vector<evo::Individual> population(const RuleCase& c) {
  std::vector<evo::Individual> pop(c.ids.size());
  for (std::size_t i = 0; i < pop.size(); ++i) {
    pop[i].id = c.ids[i];
    pop[i].age = c.ages[i];
    pop[i].fitness = c.fitness[i];
  }
  return pop;
}

std::string fitness_text(double f) { return std::isnan(f) ? "nan" : golden::decimal_text(f); }

std::string population_words(const RuleCase& c) {
  std::string s;
  for (std::size_t i = 0; i < c.ids.size(); ++i)
    s += fmt::format("{}{}: age {}, fitness {}", i == 0 ? "" : "; ", i, c.ages[i], fitness_text(c.fitness[i]));
  return s;
}

// What survivors() returned and how the stream stood after it.
struct Outcome {
  std::vector<std::size_t> raw;
  std::uint64_t next_u64 = 0;
  std::string error;  // an exception's message
};

Outcome run_case(const evo::Selection& selection, const RuleCase& c) {
  const std::vector<evo::Individual> pop = population(c);
  Stream rng(c.seed, Purpose::kSelection);
  Outcome o;
  try {
    o.raw = selection.survivors(std::span<const evo::Individual>(pop), rng);
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  o.next_u64 = rng.next_u64();
  return o;
}

// A space-separated list of a rules file's cell: InputError "FILE:LINE: column WHAT: ..." for a
// bad element.
template <typename T>
std::vector<T> parse_list(std::string_view s, const std::string& path, int line, const char* what) {
  std::vector<T> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ') {
      ++i;
      continue;
    }
    std::size_t j = s.find(' ', i);
    if (j == std::string_view::npos) j = s.size();
    const std::string_view w = s.substr(i, j - i);
    T v{};
    if constexpr (std::is_same_v<T, double>) {
      const auto f = golden::parse_f64(w);
      if (!f) throw InputError(located(path, line, fmt::format("column {}: '{}' is not a number", what, w)));
      v = *f;
    } else {
      const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
      if (r.ec != std::errc() || r.ptr != w.data() + w.size())
        throw InputError(located(path, line, fmt::format("column {}: '{}' is not a whole number", what, w)));
    }
    out.push_back(v);
    i = j;
  }
  return out;
}

}  // namespace

std::string handout_path(const std::string& rules_path) {
  return (std::filesystem::path(rules_path).parent_path() / "handout.csv").string();
}

std::vector<Rule> read_handout(const std::string& path) {
  return parse_handout(
      read_file(path, runfolder::kMaxTableBytes, "handout file (the rules in words, kept beside the rules file)"), path);
}

std::vector<Rule> parse_handout(std::string_view text, const std::string& path) {
  const runfolder::ParsedTable<Rule> t = runfolder::parse_table<Rule>(text, path, false, /*comments=*/true);
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const Rule& r = t.rows[i];
    if (std::find(std::begin(kRuleKeys), std::end(kRuleKeys), r.key) == std::end(kRuleKeys))
      throw InputError(located(path, t.lines[i], fmt::format("rule '{}' is none the grader knows ({})", r.key,
                                                             list_text(kRuleKeys, [](const char* k) { return std::string(k); }))));
    if (std::find(keys.begin(), keys.end(), r.key) != keys.end())
      throw InputError(located(path, t.lines[i], fmt::format("rule '{}' is listed twice", r.key)));
    keys.push_back(r.key);
  }
  for (const char* k : kRuleKeys)
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw InputError(fmt::format("{}: rule '{}' is missing (a handout lists every rule the grader tests)", path, k));
  return t.rows;
}

std::vector<RuleCase> course_rule_cases() {
  std::vector<RuleCase> cases;
  // Survivor count (graded on the number of survivors of every population): n = 1 to 11 but 8.
  int k = 0;
  for (std::size_t n : {1, 2, 3, 4, 5, 6, 7, 9, 10, 11}) cases.push_back(distinct_case("count", ++k, 100 + n, n));
  // Tournament size (graded on the stream's next draw after every population): larger populations.
  k = 0;
  for (std::size_t n : {10, 12, 16, 20, 10, 30}) {
    ++k;
    cases.push_back(distinct_case("size", k, 200 + k, n));
  }
  // The comparison rules on pairs (n = 2: one tournament, so removal and sorting play no part),
  // under seeds whose first two draws are 1 then 0: whatever the number of draws, both are
  // contestants, index 1 first.
  auto pair = [&](const std::string& rule, int k2, std::uint64_t from, std::array<int, 2> ages, std::array<double, 2> fitness) {
    std::uint64_t seed = from;
    for (;; ++seed) {
      Stream rng(seed, Purpose::kSelection);
      if (rng.below(2) == 1 && rng.below(2) == 0) break;
    }
    cases.push_back(make_case(rule, k2, seed, {ages[0], ages[1]}, {fitness[0], fitness[1]}));
  };
  // Higher fitness wins, whatever the ages.
  pair("fitness", 1, 300, {5, 0}, {2.0, 1.0});
  pair("fitness", 2, 310, {0, 5}, {1.0, 3.0});
  pair("fitness", 3, 320, {1, 1}, {-0.5, -2.25});
  pair("fitness", 4, 330, {0, 2}, {-7.0, 0.125});
  pair("fitness", 5, 340, {0, 1}, {-kInf, kLowest});  // -inf is a number: below the most negative finite one
  // On equal fitness the lower age wins.
  pair("tie-age", 1, 600, {3, 1}, {1.5, 1.5});
  pair("tie-age", 2, 610, {1, 3}, {1.5, 1.5});
  pair("tie-age", 3, 620, {0, 4}, {-2.0, -2.0});
  // On equal fitness and age the lower index wins (index 1 is drawn first), whatever the ids: in
  // tie-index-3 index 0 has the larger id (an operator that breaks ties by id picks index 1).
  pair("tie-index", 1, 700, {1, 1}, {4.0, 4.0});
  pair("tie-index", 2, 710, {0, 0}, {-1.0, -1.0});
  pair("tie-index", 3, 720, {2, 2}, {0.5, 0.5});
  std::swap(cases.back().ids[0], cases.back().ids[1]);
  // Three, two of them tied above the third: the survivors are not the first indices, so an
  // operator that returns 0 .. m - 1 whatever the population earns nothing here.
  cases.push_back(make_case("tie-index", 4, 730, {1, 1, 1}, {-5.0, 2.0, 2.0}));
  // NaN below every number (a NaN drawn first must lose), two NaNs equal (then the tie rules).
  pair("nan", 1, 800, {0, 0}, {1.0, kNaN});
  pair("nan", 2, 810, {2, 0}, {kNaN, -3.5});
  pair("nan", 3, 820, {0, 1}, {-1e300, kNaN});
  pair("nan", 4, 830, {1, 1}, {kNaN, kNaN});
  pair("nan", 5, 840, {3, 0}, {-0.25, kNaN});
  // NaN below -inf and below the most negative number: with NaN ranked as -inf the younger NaN
  // would win nan-6 and nan-7 on age.
  pair("nan", 6, 850, {1, 0}, {-kInf, kNaN});
  pair("nan", 7, 860, {0, 1}, {kNaN, -kInf});
  pair("nan", 8, 870, {1, 0}, {kLowest, kNaN});
  // With replacement: pairs under seeds whose 3 draws all give the same index, the worse one; it
  // wins its tournament alone.
  k = 0;
  for (std::uint64_t from : {400, 420, 440}) {
    ++k;
    std::uint64_t seed = from;
    std::uint64_t same = 0;
    for (;; ++seed) {
      Stream rng(seed, Purpose::kSelection);
      same = rng.below(2);
      if (rng.below(2) == same && rng.below(2) == same) break;
    }
    std::vector<double> fitness = {1.0, 1.0};
    fitness[same] = -1.0 - k;  // the drawn one is the worse
    cases.push_back(make_case("replacement", k, seed, {1, 1}, std::move(fitness)));
  }
  // Removal keeps order: distinct fitness, n = 10-14 (many tournaments after removals).
  k = 0;
  for (std::size_t n : {10, 11, 12, 14}) {
    ++k;
    cases.push_back(distinct_case("removal", k, 500 + k, n));
  }
  return cases;
}

std::string course_rules_text(const evo::Selection& selection, const std::string& note) {
  std::vector<RuleCaseRow> rows;
  for (const RuleCase& c : course_rule_cases()) {
    const Outcome o = run_case(selection, c);
    if (!o.error.empty()) throw RuntimeError(fmt::format("selection {} failed on case {}: {}", selection.name(), c.name, o.error));
    rows.push_back({c.rule, c.name, c.seed, list_text(c.ids, [](std::uint64_t v) { return std::to_string(v); }),
                    list_text(c.ages, [](int v) { return std::to_string(v); }), list_text(c.fitness, fitness_text),
                    join(o.raw), o.next_u64});
  }
  return fmt::format("# {}\n", note) + runfolder::table_text(rows);
}

std::vector<RuleCase> read_course_rules(const std::string& path) {
  return parse_course_rules(read_file(path, runfolder::kMaxTableBytes, "rules file"), path);
}

std::vector<RuleCase> parse_course_rules(std::string_view text, const std::string& path) {
  const runfolder::ParsedTable<RuleCaseRow> t = runfolder::parse_table<RuleCaseRow>(text, path, false, /*comments=*/true);
  std::vector<RuleCase> cases;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const RuleCaseRow& r = t.rows[i];
    const int line = t.lines[i];
    RuleCase c;
    c.line = line;
    c.rule = r.rule;
    if (std::find(std::begin(kRuleKeys), std::end(kRuleKeys), c.rule) == std::end(kRuleKeys))
      throw InputError(located(path, line, fmt::format("unknown rule '{}'", c.rule)));
    c.name = r.name;
    c.seed = r.seed;
    c.next_u64 = r.next_u64;
    c.ids = parse_list<std::uint64_t>(r.ids, path, line, "ids");
    c.ages = parse_list<int>(r.ages, path, line, "ages");
    c.fitness = parse_list<double>(r.fitness, path, line, "fitness");
    if (r.survivors != "(none)") c.survivors = parse_list<std::size_t>(r.survivors, path, line, "survivors");
    if (c.ids.empty() || c.ages.size() != c.ids.size() || c.fitness.size() != c.ids.size())
      throw InputError(located(path, line, "ids, ages and fitness must be lists of one equal, nonzero length"));
    cases.push_back(std::move(c));
  }
  if (cases.empty()) throw InputError(located(path, 0, "no populations"));
  return cases;
}

RulesResult grade_course_rules(const evo::Selection& selection, const std::string& rules_path,
                               const std::string& handout_file) {
  const std::vector<RuleCase> cases = read_course_rules(rules_path);  // first: a bad row is named before anything else
  const std::vector<Rule> handout = read_handout(handout_file.empty() ? handout_path(rules_path) : handout_file);
  RulesResult res;
  for (const Rule& r : handout) res.rules.push_back({r, r.points, ""});
  auto score_of = [&](const std::string& key) -> RuleScore& {
    for (RuleScore& s : res.rules)
      if (s.rule.key == key) return s;
    throw std::logic_error("course rules: unknown rule " + key);
  };
  auto fail = [&](const std::string& key, const RuleCase& c, const std::string& what) {
    RuleScore& s = score_of(key);
    if (s.earned == 0) return;  // the first differing population is reported
    s.earned = 0;
    s.failure = fmt::format("first differing population: {} ({} line {}), n = {}, Stream({}, Purpose::kSelection)\n"
                            "      population (index: age, fitness): {}\n"
                            "      {}",
                            c.name, rules_path, c.line, c.ids.size(), c.seed, population_words(c), what);
  };
  // Points are for evidence: a rule earns its points only when every population made for it gave
  // an answer of the right shape that showed the rule (and at least one did). count, size and
  // sorted are seen on every population that gave an answer of the right count.
  std::vector<std::string> seen;  // rules with at least one population checked
  auto saw = [&](const std::string& key) {
    if (std::find(seen.begin(), seen.end(), key) == seen.end()) seen.push_back(key);
  };
  for (const RuleCase& c : cases) {
    const Outcome o = run_case(selection, c);
    if (!o.error.empty()) {
      fail(c.rule, c, "your survivors() threw: " + o.error);
      continue;
    }
    // A wrong count is charged to the count, and to the population's own rule, which it did not
    // show; the draws to the size; the order to sorted; who survives to the rule the population
    // was made for.
    if (o.raw.size() != c.survivors.size()) {
      const std::string what = fmt::format("you returned {} survivors ({}); expected {} ({})", o.raw.size(),
                                           join(o.raw), c.survivors.size(), join(c.survivors));
      fail("count", c, what);
      if (c.rule != "count") fail(c.rule, c, what + ", so this rule could not be checked on it");
      continue;
    }
    for (const char* key : {"count", "size", "sorted"}) saw(key);
    saw(c.rule);
    std::vector<std::size_t> sorted = o.raw;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != o.raw) fail("sorted", c, fmt::format("you returned {}; expected {}", join(o.raw), join(c.survivors)));
    if (o.next_u64 != c.next_u64)
      fail("size", c,
           fmt::format("after your survivors() the stream's next_u64() is {}; expected {}: your survivors() "
                       "drew another number of values from rng than 3 x rng.below(remaining.size()) per tournament",
                       o.next_u64, c.next_u64));
    if (c.rule != "count" && c.rule != "size" && sorted != c.survivors)
      fail(c.rule, c, fmt::format("survivors (sorted): yours {}; expected {}", join(sorted), join(c.survivors)));
  }
  // A rule no population showed (a survivors() that threw or miscounted on all of them) earns nothing.
  for (const RuleScore& r : std::vector<RuleScore>(res.rules))
    if (std::find(seen.begin(), seen.end(), r.rule.key) == seen.end()) {
      const auto own = std::find_if(cases.begin(), cases.end(), [&](const RuleCase& c) { return c.rule == r.rule.key; });
      fail(r.rule.key, own == cases.end() ? cases.front() : *own,
           "no population gave survivors of the right count from your survivors(), so this rule could not be checked");
    }
  std::string lines;
  for (const RuleScore& s : res.rules) {
    res.earned += s.earned;
    res.points += s.rule.points;
    lines += fmt::format("  {:>2}/{:<2} {}: {}\n", s.earned, s.rule.points, s.rule.key, s.rule.words);
    if (!s.failure.empty()) lines += fmt::format("      {}\n      advice: {}\n", s.failure, s.rule.advice);
  }
  res.message = fmt::format("rules ({} populations of {}): {}/{}\n{}", cases.size(), rules_path, res.earned, res.points,
                            lines);
  return res;
}

}  // namespace erl2d::course
