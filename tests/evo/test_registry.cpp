#include <catch2/catch.hpp>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "evo/registry.h"

using namespace erl2d::evo;
using Catch::Matchers::Contains;
using Names = std::vector<std::string>;

TEST_CASE("the registry lists and makes the built-in operators and the plug-ins", "[evo][registry]") {
  CHECK(selection_names() == Names{"afpo", "keep-best-half", "tournament"});
  CHECK(mutation_names() == Names{"add-remove-segment", "reshape", "grow-limb", "body-edit", "motor-strength"});
  for (const std::string& n : selection_names()) CHECK(make_selection(n)->name() == n);
  for (const std::string& n : mutation_names()) CHECK(make_mutation(n)->name() == n);
}

TEST_CASE("an unknown operator name is an input error naming the key and the known names", "[evo][registry]") {
  CHECK_THROWS_AS(make_selection("roulette"), erl2d::InputError);
  CHECK_THROWS_AS(make_mutation("crossover"), erl2d::InputError);
  CHECK_THROWS_WITH(make_selection("roulette"),
                    Contains("experiment.selection") && Contains("'roulette'") && Contains("afpo") &&
                        Contains("keep-best-half"));
  CHECK_THROWS_WITH(make_mutation("crossover"),
                    Contains("experiment.mutation") && Contains("'crossover'") && Contains("add-remove-segment"));
}

namespace {
class Named final : public Selection {
 public:
  std::string_view name() const override { return "stand-in"; }
  std::vector<std::size_t> survivors(std::span<const Individual>, erl2d::Stream&) const override { return {0}; }
};
}  // namespace

TEST_CASE("a SelectionOverride stands in for a registered selection while it lives", "[evo][registry]") {
  {
    const SelectionOverride o("keep-best-half", [] { return std::make_unique<Named>(); });
    CHECK(make_selection("keep-best-half")->name() == "stand-in");
    CHECK(make_selection("afpo")->name() == "afpo");
    CHECK_THROWS_AS(SelectionOverride("keep-best-half", [] { return std::make_unique<Named>(); }), erl2d::RuntimeError);
  }
  CHECK(make_selection("keep-best-half")->name() == "keep-best-half");
  CHECK_THROWS_WITH(SelectionOverride("roulette", [] { return std::make_unique<Named>(); }),
                    Contains("experiment.selection") && Contains("'roulette'"));
}
