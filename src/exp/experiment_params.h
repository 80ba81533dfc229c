#pragma once
// What experiment a run performs: config section [experiment]. Defaults are the thesis' ERL.
#include <concepts>
#include <string>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::exp {

enum class Method {
  kErl,     // "erl": evolution of the body, PPO in every evaluation (the thesis' main experiment)
  kRlOnly,  // "rl-only": PPO on the fixed starting body (the thesis' control)
};

// Where a mutant's controller starts (docs/evolution.md, "Inheritance").
enum class Inheritance {
  kDarwinian,   // "darwinian": a fresh controller (the thesis' rule)
  kLamarckian,  // "lamarckian": its parent's trained controller, moved onto the child's body (exp/inheritance.h)
};

// Whether an individual also learns its segments' sizes (docs/design-learning.md).
enum class DesignLearning {
  kNone,       // "none": the body is the genome's (the thesis)
  kReinforce,  // "reinforce": a distribution over size factors learned by REINFORCE (exp/design_learning.h, after Ha 2018)
};

}  // namespace erl2d::exp

template <>
struct erl2d::ConfigNames<erl2d::exp::DesignLearning> {
  static constexpr std::array<std::pair<exp::DesignLearning, const char*>, 2> values{
      {{exp::DesignLearning::kNone, "none"}, {exp::DesignLearning::kReinforce, "reinforce"}}};
};

template <>
struct erl2d::ConfigNames<erl2d::exp::Method> {
  static constexpr std::array<std::pair<exp::Method, const char*>, 2> values{
      {{exp::Method::kErl, "erl"}, {exp::Method::kRlOnly, "rl-only"}}};
};

template <>
struct erl2d::ConfigNames<erl2d::exp::Inheritance> {
  static constexpr std::array<std::pair<exp::Inheritance, const char*>, 2> values{
      {{exp::Inheritance::kDarwinian, "darwinian"}, {exp::Inheritance::kLamarckian, "lamarckian"}}};
};

namespace erl2d::exp {

struct ExperimentParams {
  Method method = Method::kErl;           // experiment.method: "erl" or "rl-only"
  int generations = 50;                   // ERL generations; RL-only: blocks of episodes_per_generation episodes
  int population = 10;                    // individuals evaluated per generation
  int episodes_per_generation = 10;       // PPO episodes per evaluation (thesis: 10 of 3000 steps)
  std::string morphology = "../morphologies/antwalker.xml";  // initial body, relative to the config file
  std::string seeds = "../seeds/thesis.txt";                 // trial seeds, one per line, relative to the config file
  std::string selection = "afpo";         // selection operator by name (evo registry)
  std::string mutation = "add-remove-segment";  // mutation operator by name (evo registry)
  std::string learner = "ppo";            // controller algorithm by name (exp/learner_registry.h)
  Inheritance inheritance = Inheritance::kDarwinian;  // experiment.inheritance: where a mutant's controller starts
  DesignLearning design_learning = DesignLearning::kNone;  // experiment.design_learning: whether segment sizes are learned
  int controllers_per_body = 1;           // K learners trained side by side per individual, fitness from the best; 1..16, typical 1-4
  std::string base_dir;                   // folder of the config file: where relative paths start (not a key)

  std::string morphology_path() const;    // morphology resolved against base_dir
  std::string seeds_path() const;         // seeds resolved against base_dir
};

// The keys of [experiment], in file order (core/config_field.h); base_dir is not a key.
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, ExperimentParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"method"}, p.method);
  v(FieldInfo{"generations"}, p.generations);
  v(FieldInfo{"population", "individuals"}, p.population);
  v(FieldInfo{"episodes_per_generation", "episodes"}, p.episodes_per_generation);
  v(FieldInfo{"morphology", "path"}, p.morphology);
  v(FieldInfo{"seeds", "path"}, p.seeds);
  v(FieldInfo{"selection"}, p.selection);
  v(FieldInfo{"mutation"}, p.mutation);
  v(FieldInfo{"learner", "", true}, p.learner);  // came after published configs: written when not "ppo"
  v(FieldInfo{"controllers_per_body", "controllers", true}, p.controllers_per_body);  // written when not 1
  v(FieldInfo{"inheritance", "", true}, p.inheritance);  // written when not "darwinian"
  v(FieldInfo{"design_learning", "", true}, p.design_learning);  // written when not "none"
}

// Throws InputError naming the config key of the first value out of range.
void validate(const ExperimentParams& p);

}  // namespace erl2d::exp
