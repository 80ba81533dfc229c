#include "golden/course_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <span>
#include <string_view>

#include "core/error.h"
#include "core/file_io.h"
#include "core/rng.h"
#include "evo/individual.h"
#include "golden/exact_text.h"

namespace erl2d::golden {
namespace {

constexpr std::size_t kMaxRulesBytes = 1u << 20;
constexpr const char* kHeader = "rule,case,seed,ids,ages,fitness,survivors,next_u64";
const double kNaN = std::numeric_limits<double>::quiet_NaN();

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

std::string join(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t x : v) {
    if (!s.empty()) s += ' ';
    s += std::to_string(x);
  }
  return s.empty() ? "(none)" : s;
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

std::string fitness_text(double f) { return std::isnan(f) ? "nan" : decimal_text(f); }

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

template <typename T>
std::vector<T> parse_list(std::string_view s, const std::string& path, int line, const char* what) {
  std::vector<T> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == ' ') { ++i; continue; }
    std::size_t j = s.find(' ', i);
    if (j == std::string_view::npos) j = s.size();
    const std::string_view w = s.substr(i, j - i);
    T v{};
    if constexpr (std::is_same_v<T, double>) {
      const auto f = parse_f64(w);
      if (!f) throw InputError(located(path, line, fmt::format("{}: '{}' is not a number", what, w)));
      v = *f;
    } else {
      const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
      if (r.ec != std::errc() || r.ptr != w.data() + w.size())
        throw InputError(located(path, line, fmt::format("{}: '{}' is not a whole number", what, w)));
    }
    out.push_back(v);
    i = j;
  }
  return out;
}

const Rule* find_rule(const std::string& key) {
  for (const Rule& r : course_rules())
    if (r.key == key) return &r;
  return nullptr;
}

}  // namespace

const std::vector<Rule>& course_rules() {
  static const std::vector<Rule> rules = {
      {"count", 8, "m = (n + 1) / 2 survivors (half, rounded up), for n = 1 to 11",
       "Return (pop.size() + 1) / 2 indices: one tournament per survivor, integer division rounding up."},
      {"size", 8, "3 contestants per tournament: exactly 3 calls of rng.below(remaining.size()) each, nothing else drawn",
       "Draw kTournamentSize = 3 contestants per tournament, each with rng.below(remaining.size()) (not pop.size()), "
       "and draw nothing else from rng (no extra call before, between or after the tournaments)."},
      {"fitness", 8, "the contestant with the higher fitness wins",
       "Compare fitness first (higher wins); age only breaks a tie of equal fitness."},
      {"replacement", 6, "contestants are drawn with replacement (the same one may be drawn twice)",
       "Draw each contestant as remaining[rng.below(remaining.size())] from the full list; do not remove a contestant "
       "before the tournament ends, and do not redraw one that was drawn already."},
      {"removal", 6, "the winner is removed from remaining and the others keep their order",
       "These populations (n = 10-14) hold many tournaments after removals. Remove the winner with "
       "remaining.erase(...): swapping it with the last element first (swap-and-pop) changes which individual the "
       "next draws pick. (A failing size, replacement or fitness rule shows here too: fix those first.)"},
      {"tie-age", 6, "on equal fitness the lower age (the younger) wins",
       "On equal fitness the contestant with the lower age wins, not the older one."},
      {"tie-index", 6, "on equal fitness and age the lower index wins",
       "On equal fitness and age the lower index in pop wins, whichever was drawn first."},
      {"nan", 6, "NaN fitness is lower than every number, and two NaNs are equal",
       "A comparison with NaN is always false: test std::isnan() before comparing (a NaN loses to any number; two "
       "NaNs tie, and the tie rules decide)."},
      {"sorted", 6, "the survivors are returned in ascending order of index",
       "Sort the survivors' indices (std::sort) before returning them; return indices into pop, not ids."},
  };
  return rules;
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
  // On equal fitness the lower age wins.
  pair("tie-age", 1, 600, {3, 1}, {1.5, 1.5});
  pair("tie-age", 2, 610, {1, 3}, {1.5, 1.5});
  pair("tie-age", 3, 620, {0, 4}, {-2.0, -2.0});
  // On equal fitness and age the lower index wins (index 1 is drawn first).
  pair("tie-index", 1, 700, {1, 1}, {4.0, 4.0});
  pair("tie-index", 2, 710, {0, 0}, {-1.0, -1.0});
  // NaN below every number (a NaN drawn first must lose), two NaNs equal (then the tie rules).
  pair("nan", 1, 800, {0, 0}, {1.0, kNaN});
  pair("nan", 2, 810, {2, 0}, {kNaN, -3.5});
  pair("nan", 3, 820, {0, 1}, {-1e300, kNaN});
  pair("nan", 4, 830, {1, 1}, {kNaN, kNaN});
  pair("nan", 5, 840, {3, 0}, {-0.25, kNaN});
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
  std::string out = fmt::format("# {}\n{}\n", note, kHeader);
  for (RuleCase c : course_rule_cases()) {
    const Outcome o = run_case(selection, c);
    if (!o.error.empty()) throw RuntimeError(fmt::format("selection {} failed on case {}: {}", selection.name(), c.name, o.error));
    std::string ids, ages, fitness;
    for (std::size_t i = 0; i < c.ids.size(); ++i) {
      if (i > 0) {
        ids += ' ';
        ages += ' ';
        fitness += ' ';
      }
      ids += std::to_string(c.ids[i]);
      ages += std::to_string(c.ages[i]);
      fitness += fitness_text(c.fitness[i]);
    }
    out += fmt::format("{},{},{},{},{},{},{},{}\n", c.rule, c.name, c.seed, ids, ages, fitness, join(o.raw), o.next_u64);
  }
  return out;
}

std::vector<RuleCase> read_course_rules(const std::string& path) {
  const std::string text = read_file(path, kMaxRulesBytes, "rules file");
  std::vector<RuleCase> cases;
  bool header = false;
  int line = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string_view l(text.data() + at, end - at);
    at = end + 1;
    ++line;
    if (l.empty() || l[0] == '#') continue;
    if (!header) {
      if (l != kHeader) throw InputError(located(path, line, fmt::format("expected the header '{}'", kHeader)));
      header = true;
      continue;
    }
    std::vector<std::string_view> f;
    std::size_t s = 0;
    for (std::size_t e; (e = l.find(',', s)) != std::string_view::npos; s = e + 1) f.push_back(l.substr(s, e - s));
    f.push_back(l.substr(s));
    if (f.size() != 8) throw InputError(located(path, line, fmt::format("{} fields; a row has 8 ({})", f.size(), kHeader)));
    RuleCase c;
    c.line = line;
    c.rule = std::string(f[0]);
    if (!find_rule(c.rule)) throw InputError(located(path, line, fmt::format("unknown rule '{}'", c.rule)));
    c.name = std::string(f[1]);
    const auto seed = parse_list<std::uint64_t>(f[2], path, line, "seed");
    const auto next = parse_list<std::uint64_t>(f[7], path, line, "next_u64");
    if (seed.size() != 1 || next.size() != 1) throw InputError(located(path, line, "seed and next_u64 are one number each"));
    c.seed = seed[0];
    c.next_u64 = next[0];
    c.ids = parse_list<std::uint64_t>(f[3], path, line, "ids");
    c.ages = parse_list<int>(f[4], path, line, "ages");
    c.fitness = parse_list<double>(f[5], path, line, "fitness");
    if (f[6] != "(none)") c.survivors = parse_list<std::size_t>(f[6], path, line, "survivors");
    if (c.ids.empty() || c.ages.size() != c.ids.size() || c.fitness.size() != c.ids.size())
      throw InputError(located(path, line, "ids, ages and fitness must be lists of one equal, nonzero length"));
    cases.push_back(std::move(c));
  }
  if (!header) throw InputError(located(path, 0, fmt::format("no header '{}': not a rules file", kHeader)));
  if (cases.empty()) throw InputError(located(path, 0, "no populations"));
  return cases;
}

RulesResult grade_course_rules(const evo::Selection& selection, const std::string& rules_path) {
  const std::vector<RuleCase> cases = read_course_rules(rules_path);
  RulesResult res;
  for (const Rule& r : course_rules()) res.rules.push_back({&r, r.points, ""});
  auto score_of = [&](const std::string& key) -> RuleScore& {
    for (RuleScore& s : res.rules)
      if (s.rule->key == key) return s;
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
  bool order_seen = false;  // some population returned the right count, so its order was checked
  for (const RuleCase& c : cases) {
    const Outcome o = run_case(selection, c);
    if (!o.error.empty()) {
      fail(c.rule, c, "your survivors() threw: " + o.error);
      continue;
    }
    // A wrong count is charged to the count only; the draws only to the size; the order only to
    // sorted; who survives to the rule the population was made for.
    if (o.raw.size() != c.survivors.size()) {
      fail("count", c, fmt::format("you returned {} survivors ({}); expected {} ({})", o.raw.size(), join(o.raw),
                                   c.survivors.size(), join(c.survivors)));
      continue;
    }
    order_seen = true;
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
  // Points are for evidence: a survivors() that threw or miscounted everywhere showed no order.
  if (!order_seen)
    fail("sorted", cases.front(),
         "no population got survivors of the right count from your survivors(), so their order could not be checked");
  std::string lines;
  for (const RuleScore& s : res.rules) {
    res.earned += s.earned;
    res.points += s.rule->points;
    lines += fmt::format("  {:>2}/{:<2} {}: {}\n", s.earned, s.rule->points, s.rule->key, s.rule->words);
    if (!s.failure.empty()) lines += fmt::format("      {}\n      advice: {}\n", s.failure, s.rule->advice);
  }
  res.message = fmt::format("rules ({} populations of {}): {}/{}\n{}", cases.size(), rules_path, res.earned, res.points,
                            lines);
  return res;
}

}  // namespace erl2d::golden
