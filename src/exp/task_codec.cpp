#include "exp/task_codec.h"

#include <fmt/format.h>

#include <limits>

#include "core/error.h"
#include "io/value_codec.h"

namespace erl2d::exp {
namespace {

constexpr std::uint32_t kTaskVersion = 3;    // layout of a task's bytes; bump on any change. 2 appended the
                                             // controller (written only when not 0: such tasks keep version 1's bytes);
                                             // 3 the learner's parts after it (written only when it has any, with
                                             // the controller always: PPO tasks keep version 1's or 2's bytes)
constexpr std::uint32_t kResultVersion = 3;  // layout of a result's bytes; 2 appended each episode's gait measures;
                                             // 3 the learner's parts after it (only when it has any)

bool has_parts(const std::optional<rl::LearnerState>& l) { return l && !l->parts.empty(); }
constexpr std::uint64_t kMinEpisodeRecordBytes = 80;  // smaller than any encoded EpisodeRecord

std::uint64_t check_version(io::ValueReader& r, std::uint32_t newest, const char* what, const std::string& source) {
  const auto v = r.u64();
  if (v == 0 || v > newest)
    throw InputError(fmt::format("{}: {} of layout version {}, this build reads versions 1 to {}", source, what, v,
                                 newest));
  return v;
}

}  // namespace

std::string encode_task(const EvaluationTask& task) {
  io::ValueWriter w;
  const std::uint64_t version = has_parts(task.learner) ? 3 : task.controller == 0 ? 1 : 2;
  w.u64(version);
  w.u64(task.trial_seed);
  w.u64(task.individual);
  w.morphology(task.morphology);
  w.boolean(task.learner.has_value());
  if (task.learner) {
    w.learner(*task.learner);
    if (version >= 3) w.learner_parts(*task.learner);
  }
  w.i32(task.episodes);
  if (version >= 2) w.i32(task.controller);
  return w.bytes();
}

EvaluationTask decode_task(std::string_view bytes, const std::string& source, bool* migrated) {
  io::ValueReader r(bytes, source);
  const std::uint64_t version = check_version(r, kTaskVersion, "an evaluation task", source);
  EvaluationTask t;
  t.trial_seed = r.u64();
  t.individual = r.u64();
  t.morphology = r.morphology();
  if (r.boolean("a task's has-learner flag")) {
    t.learner = r.learner();
    if (version >= 3) r.learner_parts(*t.learner);
  }
  if (version >= 3 && !has_parts(t.learner))  // one task, one encoding: without parts it is version 1 or 2
    throw InputError(fmt::format("{}: corrupt value: a version 3 task whose learner has no parts", source));
  t.episodes = r.i32();
  if (version >= 2) {
    t.controller = r.i32();
    if (t.controller < (version >= 3 ? 0 : 1) || t.controller > 255)
      throw InputError(fmt::format("{}: corrupt value: a task's controller is {}, not in [1, 255]", source, t.controller));
  }
  r.finish();
  if (migrated) *migrated = r.migrated();  // versions 1 and 2 are both written today
  return t;
}

std::string encode_result(const EvaluationResult& result) {
  io::ValueWriter w;
  const bool has_learner = result.learner.obs_dim > 0;  // unset when no episode ran or the last failed
  const std::uint64_t version = has_learner && !result.learner.parts.empty() ? 3 : 2;
  w.u64(version);
  w.boolean(has_learner);
  if (has_learner) {
    w.learner(result.learner);
    if (version >= 3) w.learner_parts(result.learner);
  }
  w.u64(result.episodes.size());
  for (const EpisodeRecord& e : result.episodes) {
    w.u64(e.episode);
    w.f64(e.episode_return);
    w.f32(e.final_x);
    w.u64(e.learner_hash);
    const rl::UpdateStats& u = e.update;
    for (double v : {u.policy_loss, u.value_loss, u.entropy, u.approx_kl, u.clip_fraction, u.grad_norm}) w.f64(v);
    w.i32(u.minibatches);
    w.text(u.fault);
    w.text(e.failure);
    const env::GaitMeasures& g = e.gait;
    for (double v : {g.torso_height, g.torso_contact, g.upright}) w.f64(v);
    w.i32(g.falls);
    w.i32(g.terminations);
  }
  w.boolean(result.failed);
  return w.bytes();
}

EvaluationResult decode_result(std::string_view bytes, const std::string& source, bool* migrated) {
  io::ValueReader r(bytes, source);
  const std::uint64_t version = check_version(r, kResultVersion, "an evaluation result", source);
  EvaluationResult res;
  if (r.boolean("a result's has-learner flag")) {
    res.learner = r.learner();
    if (version >= 3) r.learner_parts(res.learner);
  }
  if (version >= 3 && res.learner.parts.empty())  // one result, one encoding: without parts it is version 2
    throw InputError(fmt::format("{}: corrupt value: a version 3 result without a learner that has parts", source));
  const std::uint64_t n = r.count("a result's episode list", kMinEpisodeRecordBytes);
  res.episodes.resize(static_cast<std::size_t>(n));
  for (EpisodeRecord& e : res.episodes) {
    e.episode = r.u64();
    e.episode_return = r.f64();
    e.final_x = r.f32();
    e.learner_hash = r.u64();
    rl::UpdateStats& u = e.update;
    for (double* v : {&u.policy_loss, &u.value_loss, &u.entropy, &u.approx_kl, &u.clip_fraction, &u.grad_norm})
      *v = r.f64();
    u.minibatches = r.i32();
    u.fault = r.text("an update's fault text");
    e.failure = r.text("an episode's failure text");
    if (version >= 2) {
      env::GaitMeasures& g = e.gait;
      for (double* v : {&g.torso_height, &g.torso_contact, &g.upright}) *v = r.f64();
      g.falls = r.i32();
      g.terminations = r.i32();
    } else {  // a result from a build before the gait measures: "not measured", as a version 1 file reads
      env::GaitMeasures& g = e.gait;
      g.torso_height = g.torso_contact = g.upright = std::numeric_limits<double>::quiet_NaN();
      g.falls = g.terminations = -1;
    }
  }
  res.failed = r.boolean("a result's failed flag");
  r.finish();
  if (migrated) *migrated = version < 2 || r.migrated();  // 2 and 3 are both written today
  return res;
}

}  // namespace erl2d::exp
