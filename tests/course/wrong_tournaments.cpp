// Deliberately wrong tournament selections, for the course's rule-level grading
// (tests/course/rules_test.sh): each breaks one rule of docs/course/assignment.md, chosen by the
// environment variable ERL2D_WRONG_TOURNAMENT (unset or "none": the rule as stated). Linked into a
// test-only erl2d (tests/course/CMakeLists.txt) whose make_tournament_selection replaces the
// project's. Instructor side: it contains a solution.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "evo/selection.h"

namespace erl2d::evo {
namespace {

double as_minus_inf(double f) { return std::isnan(f) ? -std::numeric_limits<double>::infinity() : f; }

class WrongTournament final : public Selection {
 public:
  explicit WrongTournament(std::string v) : v_(std::move(v)) {}
  std::string_view name() const override { return "tournament"; }

  bool beats(std::span<const Individual> pop, std::size_t a, std::size_t b) const {
    double fa = pop[a].fitness, fb = pop[b].fitness;
    if (v_ == "age-first" && pop[a].age != pop[b].age) return pop[a].age < pop[b].age;
    if (v_ == "nan-gt") {
      if (fa > fb) return true;
      if (fa < fb) return false;
      if (!(fa == fb)) return false;  // a NaN on either side: the incumbent stays
    } else {
      if (v_ == "nan-as-inf") fa = as_minus_inf(fa), fb = as_minus_inf(fb);  // NaN ties with -inf
      if (std::isnan(fa) != std::isnan(fb)) return std::isnan(fb);  // the rule: NaN below every number
      if (!std::isnan(fa) && fa != fb) return fa > fb;
    }
    if (pop[a].age != pop[b].age) return v_ == "older-wins" ? pop[a].age > pop[b].age : pop[a].age < pop[b].age;
    if (v_ == "ties-by-id") return pop[a].id < pop[b].id;
    return v_ == "first-drawn" ? false : a < b;
  }

  std::vector<std::size_t> survivors(std::span<const Individual> pop, Stream& rng) const override {
    if (v_ == "crash") std::raise(SIGSEGV);  // what an index past the end often ends in
    if (v_ == "throws") throw RuntimeError("not written yet");  // earns nothing, the order included
    if (v_ == "constant") {  // the right count, no selection at all: earns no behaviour rule's points
      std::vector<std::size_t> first((pop.size() + 1) / 2);
      for (std::size_t i = 0; i < first.size(); ++i) first[i] = i;
      return first;
    }
    std::vector<std::size_t> remaining(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i) remaining[i] = i;
    std::vector<std::size_t> chosen;
    const std::size_t wanted = v_ == "half-down" ? pop.size() / 2 : (pop.size() + 1) / 2;
    const std::size_t size = v_ == "size-2" ? 2 : 3;
    while (chosen.size() < wanted) {
      std::vector<std::size_t> pool = remaining;  // for without-replacement
      auto draw = [&]() -> std::size_t {
        if (v_ == "without-replacement") {
          const std::size_t p = static_cast<std::size_t>(rng.below(pool.size()));
          const std::size_t idx = pool[p];
          pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(p));
          return static_cast<std::size_t>(std::find(remaining.begin(), remaining.end(), idx) - remaining.begin());
        }
        return static_cast<std::size_t>(rng.below(remaining.size()));
      };
      std::size_t winner_pos = draw();
      for (std::size_t c = 1; c < size && (v_ != "without-replacement" || !pool.empty()); ++c) {
        const std::size_t pos = draw();
        if (beats(pop, remaining[pos], remaining[winner_pos])) winner_pos = pos;
      }
      chosen.push_back(remaining[winner_pos]);
      if (v_ == "swap-pop") {
        std::swap(remaining[winner_pos], remaining.back());
        remaining.pop_back();
      } else {
        remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(winner_pos));
      }
    }
    if (v_ == "extra-draw") (void)rng.below(2);
    if (v_ != "unsorted") std::sort(chosen.begin(), chosen.end());
    if (v_ == "ids")
      for (std::size_t& c : chosen) c = static_cast<std::size_t>(pop[c].id);
    return chosen;
  }

 private:
  std::string v_;
};

}  // namespace

std::unique_ptr<Selection> make_tournament_selection() {
  const char* v = std::getenv("ERL2D_WRONG_TOURNAMENT");
  return std::make_unique<WrongTournament>(v ? v : "none");
}

}  // namespace erl2d::evo
