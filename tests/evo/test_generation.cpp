#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "evo/generation.h"
#include "evo/registry.h"
#include "evo_test_support.h"
#include "morph/mjcf_writer.h"

using namespace erl2d::evo;
using erl2d::Purpose;
using erl2d::Stream;

namespace {

// Ten baseline individuals, ids 0..9, with the given ages and fitnesses.
std::vector<Individual> aged_population(const std::vector<int>& ages, const std::vector<double>& fitness) {
  std::vector<Individual> pop;
  for (std::size_t i = 0; i < ages.size(); ++i) {
    Individual x = evo_test::individual(i, ages[i], fitness[i]);
    x.morphology = evo_test::antwalker();
    pop.push_back(x);
  }
  return pop;
}

struct Run {
  GenerationStep step;
  std::uint64_t next_id;
};

Run run(const std::vector<Individual>& pop, std::size_t size, std::uint64_t seed = 42) {
  const auto selection = make_selection("afpo");
  const auto mutation = make_mutation("add-remove-segment");
  Stream selection_rng(seed, Purpose::kSelection, {1});
  const Stream mutation_base(seed, Purpose::kMutation, {1});
  std::uint64_t next_id = pop.size();
  GenerationStep step = next_generation(pop, size, *selection, *mutation, selection_rng, mutation_base, next_id, {});
  return {std::move(step), next_id};
}

class KeepNone final : public Selection {
 public:
  std::string_view name() const override { return "keep-none"; }
  std::vector<std::size_t> survivors(std::span<const Individual>, Stream&) const override { return {}; }
};

class Unsorted final : public Selection {
 public:
  std::string_view name() const override { return "unsorted"; }
  std::vector<std::size_t> survivors(std::span<const Individual>, Stream&) const override { return {1, 0}; }
};

}  // namespace

TEST_CASE("a generation keeps the survivors and refills with their mutants", "[evo][generation]") {
  // Survivors under afpo: 0 and 6 (age 0, fitness 1, a tie), 3 (the fittest), 5 (age 1, fitness 4).
  const std::vector<Individual> pop =
      aged_population({0, 1, 1, 2, 2, 1, 0, 2, 1, 0}, {1, 0, 2, 9, 3, 4, 1, -1, 3, 0.5});
  const Run r = run(pop, 10);
  CHECK(r.step.survivors == std::vector<std::size_t>{0, 3, 5, 6});
  REQUIRE(r.step.offspring.size() == 10 - r.step.survivors.size());
  CHECK(r.next_id == 10 + r.step.offspring.size());

  // Parents are drawn one per slot from the selection stream; slot k mutates with split(k).
  Stream parents(42, Purpose::kSelection, {1});
  const Stream mutation_base(42, Purpose::kMutation, {1});
  const auto mutation = make_mutation("add-remove-segment");
  for (std::size_t k = 0; k < r.step.offspring.size(); ++k) {
    const Offspring& o = r.step.offspring[k];
    CHECK(o.parent_index == r.step.survivors[parents.below(r.step.survivors.size())]);
    CHECK(o.child.id == 10 + k);
    CHECK(o.child.parent_id == static_cast<std::int64_t>(pop[o.parent_index].id));
    CHECK(o.child.age == 0);
    Stream rng = mutation_base.split(k);
    const MutationResult expected = mutation->mutate(pop[o.parent_index].morphology, rng, {});
    CHECK(o.mutation == expected.description);
    CHECK(erl2d::morph::write_morphology(o.child.morphology) == erl2d::morph::write_morphology(expected.child));
  }

  const std::vector<Individual> next = erl2d::evo::apply(pop, r.step);  // qualified: ADL also finds std::apply
  REQUIRE(next.size() == 10);
  for (std::size_t i = 0; i < r.step.survivors.size(); ++i) {
    const Individual& was = pop[r.step.survivors[i]];
    CHECK(next[i].id == was.id);
    CHECK(next[i].age == was.age + 1);
    CHECK(next[i].fitness == was.fitness);
  }
  for (std::size_t k = 0; k < r.step.offspring.size(); ++k) CHECK(next[r.step.survivors.size() + k].id == 10 + k);
}

TEST_CASE("generation zero: the fittest survives and nine mutants of it fill the rest", "[evo][generation]") {
  const std::vector<Individual> pop = aged_population(std::vector<int>(10, 0), {3, 1, 4, 1, 5, 9, 2, 6, 5, 3});
  const Run r = run(pop, 10);
  CHECK(r.step.survivors == std::vector<std::size_t>{5});
  REQUIRE(r.step.offspring.size() == 9);
  for (const Offspring& o : r.step.offspring) {
    CHECK(o.parent_index == 5);
    CHECK(o.child.parent_id == 5);
    CHECK((o.mutation.rfind("remove ", 0) == 0 || o.mutation.rfind("add ", 0) == 0));
  }
}

TEST_CASE("a generation is deterministic in its streams", "[evo][generation]") {
  const std::vector<Individual> pop = aged_population(std::vector<int>(10, 0), {3, 1, 4, 1, 5, 9, 2, 6, 5, 3});
  const Run a = run(pop, 10), b = run(pop, 10);
  REQUIRE(a.step.offspring.size() == b.step.offspring.size());
  for (std::size_t k = 0; k < a.step.offspring.size(); ++k) {
    CHECK(a.step.offspring[k].mutation == b.step.offspring[k].mutation);
    CHECK(erl2d::morph::write_morphology(a.step.offspring[k].child.morphology) ==
          erl2d::morph::write_morphology(b.step.offspring[k].child.morphology));
  }
}

TEST_CASE("no offspring when the survivors fill the population", "[evo][generation]") {
  const std::vector<Individual> pop = aged_population({0, 1, 2}, {1, 2, 3});  // a front of three
  const Run r = run(pop, 3);
  CHECK(r.step.survivors.size() == 3);
  CHECK(r.step.offspring.empty());
  CHECK(r.next_id == 3);
  CHECK(run(pop, 2).step.offspring.empty());
}

TEST_CASE("a selection that breaks its contract stops the generation", "[evo][generation]") {
  const std::vector<Individual> pop = aged_population({0, 0}, {1, 2});
  const auto mutation = make_mutation("add-remove-segment");
  Stream rng(1, Purpose::kSelection);
  const Stream base(1, Purpose::kMutation);
  std::uint64_t next_id = 2;
  CHECK_THROWS_AS(next_generation(pop, 2, KeepNone(), *mutation, rng, base, next_id, {}), erl2d::RuntimeError);
  CHECK_THROWS_AS(next_generation(pop, 2, Unsorted(), *mutation, rng, base, next_id, {}), erl2d::RuntimeError);
  CHECK(next_id == 2);
}
