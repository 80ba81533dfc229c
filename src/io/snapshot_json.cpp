#include "io/snapshot_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/hash.h"
#include "core/json_text.h"
#include "morph/mjcf_writer.h"

namespace erl2d::io {
namespace {

std::string quoted(std::string_view s) { return json_string(s); }

// A double exactly (shortest form that reads back to the same bits); null where JSON has no
// number (NaN, infinities), the bits being written beside it.
std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

std::string bits(double v) { return quoted(hex64(std::bit_cast<std::uint64_t>(v))); }

std::size_t parameter_count(const nn::PolicyParams& p) {
  std::size_t n = 0;
  nn::for_each_tensor([&n](auto t) { n += t.size(); }, p);
  return n;
}

std::string learner_json(const rl::LearnerState& l) {
  return fmt::format(
      "{{\"hash\": {}, \"episodes\": {}, \"obs_dim\": {}, \"act_dim\": {}, \"parameters\": {}, \"actor_layers\": {}, "
      "\"critic_layers\": {}, \"adam_step\": {}, \"obs_stats_count\": {}, \"action_stream_counter\": {}, "
      "\"minibatch_stream_counter\": {}}}",
      quoted(hex64(rl::hash_learner_state(l))), l.episodes, l.obs_dim, l.act_dim, parameter_count(l.policy),
      l.policy.actor.layers.size(), l.policy.critic.layers.size(), l.adam.step, number(l.obs_stats.count),
      l.action_stream.counter, l.minibatch_stream.counter);
}

}  // namespace

std::string snapshot_to_json(const TrialSnapshot& s, const SnapshotInfo* info) {
  std::string out = "{\n";
  if (info)
    out += fmt::format(
        "  \"header\": {{\"format_version\": {}, \"erl2d_version\": {}, \"fingerprint\": {}, "
        "\"same_build_as_this_erl2d\": {}, \"config_hash\": {}, \"payload_bytes\": {}, \"payload_checksum\": {}}},\n",
        info->format_version, quoted(info->erl2d_version), quoted(info->fingerprint),
        info->fingerprint == build_fingerprint(), quoted(hex64(info->config_hash)), info->payload_bytes,
        quoted(hex64(info->payload_checksum)));
  auto rows = [](const std::string& csv) {  // data rows: lines after the header
    const auto lines = std::count(csv.begin(), csv.end(), '\n');
    return lines > 0 ? lines - 1 : 0;
  };
  std::string in_progress = "null";  // between generations
  if (!s.generation_episodes.empty()) {
    std::size_t recorded = 0;
    for (const auto& done : s.generation_episodes) recorded += done.size();
    in_progress = fmt::format("{{\"generation\": {}, \"episodes_done\": {}, \"per_individual\": [", s.next_generation,
                              recorded);
    for (std::size_t i = 0; i < s.generation_episodes.size(); ++i)
      in_progress += fmt::format("{}{}", i ? ", " : "", s.generation_episodes[i].size());
    in_progress += "]}";
  }
  out += fmt::format(
      "  \"trial\": {},\n  \"seed\": {},\n  \"config_hash\": {},\n  \"next_generation\": {},\n  \"next_id\": {},\n"
      "  \"population\": {},\n  \"learners\": {},\n  \"generation_in_progress\": {},\n"
      "  \"generations_csv\": {{\"bytes\": {}, \"rows\": {}}},\n  \"episodes_csv\": {{\"bytes\": {}, \"rows\": {}}},\n"
      "  \"failures_csv\": {{\"bytes\": {}, \"rows\": {}}},\n"
      "  \"config_toml\": {},\n  \"individuals\": [",
      s.trial, quoted(fmt::format("{:016x}", s.seed)), quoted(hex64(s.config_hash)), s.next_generation, s.next_id,
      s.population.size(), s.learners.size(), in_progress, s.generations_csv.size(), rows(s.generations_csv),
      s.episodes_csv.size(), rows(s.episodes_csv), s.failures_csv.size(), rows(s.failures_csv), quoted(s.config_toml));
  auto learner_of = [&s](std::uint64_t id) -> const rl::LearnerState* {
    const auto it = std::lower_bound(s.learners.begin(), s.learners.end(), id,
                                     [](const auto& entry, std::uint64_t key) { return entry.first < key; });
    return it != s.learners.end() && it->first == id ? &it->second : nullptr;
  };
  for (std::size_t i = 0; i < s.population.size(); ++i) {
    const evo::Individual& ind = s.population[i];
    const rl::LearnerState* learner = learner_of(ind.id);
    out += fmt::format(
        "{}\n    {{\"id\": {}, \"parent\": {}, \"age\": {}, \"fitness\": {}, \"fitness_bits\": {}, \"model\": {}, "
        "\"segments\": {}, \"motors\": {}, \"morphology_hash\": {}, \"learner\": {}}}",
        i ? "," : "", ind.id, ind.parent_id, ind.age, number(ind.fitness), bits(ind.fitness),
        quoted(ind.morphology.model), morph::count_segments(ind.morphology.root), ind.morphology.motors.size(),
        quoted(hex64(morph::morphology_hash(ind.morphology))), learner ? learner_json(*learner) : "null");
  }
  out += s.population.empty() ? "],\n" : "\n  ],\n";
  // Learners whose individual is not in the population (none in a snapshot erl2d wrote).
  std::string orphans;
  for (const auto& [id, learner] : s.learners) {
    const bool found = std::any_of(s.population.begin(), s.population.end(),
                                   [id = id](const evo::Individual& ind) { return ind.id == id; });
    if (!found) orphans += fmt::format("{}{}", orphans.empty() ? "" : ", ", id);
  }
  out += fmt::format("  \"learners_without_individual\": [{}]\n}}\n", orphans);
  return out;
}

}  // namespace erl2d::io
