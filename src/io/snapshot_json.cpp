#include "io/snapshot_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>

#include "core/hash.h"
#include "core/json.h"
#include "morph/mjcf_writer.h"
#include "runfolder/csv_table.h"

namespace erl2d::io {
namespace {

// A double as JSON: nlohmann writes the shortest text that reads back to the same bits, and null
// for NaN and infinities (the bits are written beside it).
std::string bits(double v) { return hex64(std::bit_cast<std::uint64_t>(v)); }

std::size_t parameter_count(const nn::PolicyParams& p) {
  std::size_t n = 0;
  nn::for_each_tensor([&n](auto t) { n += t.size(); }, p);
  return n;
}

Json learner_fields(const rl::LearnerState& l) {
  return {{"algorithm", l.algorithm},
          {"hash", hex64(rl::hash_learner_state(l))},
          {"episodes", l.episodes},
          {"obs_dim", l.obs_dim},
          {"act_dim", l.act_dim},
          {"parameters", parameter_count(l.policy)},
          {"actor_layers", l.policy.actor.layers.size()},
          {"critic_layers", l.policy.critic.layers.size()},
          {"adam_step", l.adam.step},
          {"obs_stats_count", l.obs_stats.count},
          {"action_stream_counter", l.action_stream.counter},
          {"minibatch_stream_counter", l.minibatch_stream.counter}};
}

Json learner_json(const rl::LearnerState& l) {
  Json j = learner_fields(l);
  if (!l.parts.empty()) {  // an algorithm's own parts (PPO has none: its JSON is as before they existed)
    Json parts = Json::object();
    for (const rl::LearnerPart& p : l.parts) parts[p.name] = p.values.size();
    j["parts"] = parts;
  }
  return j;
}

// How much of a results file the snapshot holds: its rows, and the bytes they write to.
template <class Row>
Json table_size(const std::vector<Row>& rows) {
  return {{"bytes", runfolder::table_text(rows).size()}, {"rows", rows.size()}};
}

}  // namespace

std::string snapshot_to_json(const TrialSnapshot& s, const SnapshotInfo* info) {
  Json out = Json::object();
  if (info)
    out["header"] = {{"format_version", info->format_version},
                     {"erl2d_version", info->erl2d_version},
                     {"fingerprint", info->fingerprint},
                     {"same_build_as_this_erl2d", info->fingerprint == build_fingerprint()},
                     {"config_hash", hex64(info->config_hash)},
                     {"payload_bytes", info->payload_bytes},
                     {"payload_checksum", hex64(info->payload_checksum)}};
  Json in_progress = nullptr;  // between generations
  if (!s.generation_episodes.empty()) {
    std::size_t recorded = 0;
    Json per_individual = Json::array();
    for (const auto& done : s.generation_episodes) {
      recorded += done.size();
      per_individual.push_back(done.size());
    }
    in_progress = {{"generation", s.next_generation}, {"episodes_done", recorded}, {"per_individual", per_individual}};
  }
  out["trial"] = s.trial;
  out["seed"] = fmt::format("{:016x}", s.seed);
  out["config_hash"] = hex64(s.config_hash);
  out["next_generation"] = s.next_generation;
  out["next_id"] = s.next_id;
  out["population"] = s.population.size();
  out["learners"] = static_cast<std::size_t>(std::count_if(s.learners.begin(), s.learners.end(),
                                                           [](const ControllerLearner& c) { return c.controller == 0; }));
  out["generation_in_progress"] = in_progress;
  out["generations_csv"] = table_size(s.generation_rows);
  out["episodes_csv"] = table_size(s.episode_rows);
  out["failures_csv"] = table_size(s.failure_rows);
  out["config_toml"] = s.config_toml;
  Json individuals = Json::array();
  for (const evo::Individual& ind : s.population) {
    const rl::LearnerState* learner = find_learner(s, ind.id, 0);
    individuals.push_back({{"id", ind.id},
                           {"parent", ind.parent_id},
                           {"age", ind.age},
                           {"fitness", ind.fitness},
                           {"fitness_bits", bits(ind.fitness)},
                           {"model", ind.morphology.model},
                           {"segments", morph::count_segments(ind.morphology.root)},
                           {"motors", ind.morphology.motors.size()},
                           {"morphology_hash", hex64(morph::morphology_hash(ind.morphology))},
                           {"learner", learner ? learner_json(*learner) : Json(nullptr)}});
  }
  out["individuals"] = std::move(individuals);
  if (s.controllers > 1) {  // several controllers per body (only then, so other snapshots print as before)
    out["controllers_per_body"] = s.controllers;
    Json controllers = Json::array();
    for (const ControllerLearner& c : s.learners)
      if (c.controller > 0) controllers.push_back({{"id", c.individual}, {"controller", c.controller}, {"learner", learner_json(c.learner)}});
    out["controller_learners"] = std::move(controllers);
    out["controllers_csv"] = table_size(s.controller_rows);
  }
  // Learners whose individual is not in the population (none in a snapshot erl2d wrote).
  Json orphans = Json::array();
  for (const ControllerLearner& c : s.learners) {
    const bool found = std::any_of(s.population.begin(), s.population.end(),
                                   [&](const evo::Individual& ind) { return ind.id == c.individual; });
    if (!found && c.controller == 0) orphans.push_back(c.individual);
  }
  out["learners_without_individual"] = std::move(orphans);
  // One key per line; each individual on a line of its own.
  return json_text(out, {.expanded_levels = 1, .object_lists_by_line = true}) + "\n";
}

}  // namespace erl2d::io
