#include "io/type_formats.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <type_traits>

#include "io/learner_shape.h"
#include "runfolder/gait_cells.h"

namespace cereal {

using erl2d::io::get;

void save(OutArchive& ar, const em::Vec2& v, std::uint32_t) { ar(v.x, v.z); }
void load(InArchive& ar, em::Vec2& v, std::uint32_t version) {
  io::check_version(ar, version, "Vec2");
  ar(v.x, v.z);
}

void save(OutArchive& ar, const em::Geom& g, std::uint32_t) {
  io::put_string(ar, g.name);
  ar(static_cast<std::uint32_t>(g.type));
  ar(g.from, g.to, g.pos);
  ar(g.angle, g.radius, g.half_x, g.half_z, g.half_y, g.density, g.friction);
  io::put_int(ar, g.line);
}
void load(InArchive& ar, em::Geom& g, std::uint32_t version) {
  io::check_version(ar, version, "Geom");
  g.name = io::get_string(ar, "a geom name");
  const auto type = get<std::uint32_t>(ar);
  if (type > static_cast<std::uint32_t>(em::GeomType::kBox)) io::corrupt(ar, fmt::format("geom type {} is unknown", type));
  g.type = static_cast<em::GeomType>(type);
  ar(g.from, g.to, g.pos);
  ar(g.angle, g.radius, g.half_x, g.half_z, g.half_y, g.density, g.friction);
  g.line = io::get_int(ar);
}

void save(OutArchive& ar, const em::Joint& j, std::uint32_t) {
  io::put_string(ar, j.name);
  io::put_int(ar, j.axis_sign);
  ar(j.pos);
  io::put_bool(ar, j.limited);
  ar(j.range_lo, j.range_hi);
  io::put_int(ar, j.line);
}
void load(InArchive& ar, em::Joint& j, std::uint32_t version) {
  io::check_version(ar, version, "Joint");
  j.name = io::get_string(ar, "a joint name");
  j.axis_sign = io::get_int(ar);
  ar(j.pos);
  j.limited = io::get_bool(ar, "a joint's limited flag");
  ar(j.range_lo, j.range_hi);
  j.line = io::get_int(ar);
}

void save(OutArchive& ar, const em::Motor& m, std::uint32_t) {
  io::put_string(ar, m.name);
  io::put_string(ar, m.joint);
  ar(m.gear, m.ctrl_max);
  io::put_int(ar, m.line);
}
void load(InArchive& ar, em::Motor& m, std::uint32_t version) {
  io::check_version(ar, version, "Motor");
  m.name = io::get_string(ar, "a motor name");
  m.joint = io::get_string(ar, "a motor's joint");
  ar(m.gear, m.ctrl_max);
  m.line = io::get_int(ar);
}

void save(OutArchive& ar, const em::Body& b, std::uint32_t) {
  io::put_string(ar, b.name);
  ar(b.pos);
  io::put_vector(ar, b.geoms);
  io::put_bool(ar, b.joint.has_value());
  if (b.joint) ar(*b.joint);
  io::put_vector(ar, b.children);
  io::put_int(ar, b.line);
}
void load(InArchive& ar, em::Body& b, std::uint32_t version) {
  io::check_version(ar, version, "Body");
  const io::DepthGuard depth(ar);
  b.name = io::get_string(ar, "a body name");
  ar(b.pos);
  io::get_vector(ar, b.geoms, "a body's geom list", io::kMaxVectorCount, io::kMinGeomBytes);
  b.joint.reset();
  if (io::get_bool(ar, "a body's has-joint flag")) ar(b.joint.emplace());
  // Count the children before reading them, so the body cap bounds what the tree allocates.
  const auto children = get<std::uint64_t>(ar);
  io::context(ar).bodies += std::min<std::uint64_t>(children, io::kMaxBodies + 1);
  if (io::context(ar).bodies > io::kMaxBodies)
    io::corrupt(ar, fmt::format("a morphology has more than the limit of {} bodies", io::kMaxBodies));
  if (children > io::remaining(ar) / io::kMinBodyBytes)
    io::corrupt(ar, fmt::format("a body says {} children, but only {} payload bytes remain", children, io::remaining(ar)));
  b.children.clear();
  b.children.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(children, 64)));
  for (std::uint64_t i = 0; i < children; ++i) {
    b.children.emplace_back();
    ar(b.children.back());
  }
  b.line = io::get_int(ar);
}

void save(OutArchive& ar, const em::RootJoints& r, std::uint32_t) {
  io::put_string(ar, r.slide_x);
  io::put_string(ar, r.slide_z);
  io::put_string(ar, r.hinge_y);
}
void load(InArchive& ar, em::RootJoints& r, std::uint32_t version) {
  io::check_version(ar, version, "RootJoints");
  r.slide_x = io::get_string(ar, "a root slide-x joint name");
  r.slide_z = io::get_string(ar, "a root slide-z joint name");
  r.hinge_y = io::get_string(ar, "a root hinge joint name");
}

void save(OutArchive& ar, const em::Morphology& m, std::uint32_t) {
  io::put_string(ar, m.model);
  io::put_string(ar, m.description);
  io::put_bool(ar, m.degrees);
  ar(m.total_mass);
  ar(m.root_joints);
  ar(m.root);
  io::put_vector(ar, m.motors);
  io::put_string(ar, m.source);
}
void load(InArchive& ar, em::Morphology& m, std::uint32_t version) {
  io::check_version(ar, version, "Morphology");
  m.model = io::get_string(ar, "a model name");
  m.description = io::get_string(ar, "a morphology description");
  m.degrees = io::get_bool(ar, "a morphology's degrees flag");
  ar(m.total_mass);
  ar(m.root_joints);
  io::context(ar).bodies = 1;  // the root
  ar(m.root);
  io::get_vector(ar, m.motors, "a motor list", io::kMaxVectorCount, io::kMinMotorBytes);
  m.source = io::get_string(ar, "a morphology source");
}

void save(OutArchive& ar, const erl2d::evo::Individual& i, std::uint32_t) {
  ar(i.id, i.parent_id);
  io::put_int(ar, i.age);
  ar(i.morphology);
  ar(i.fitness);
}
void load(InArchive& ar, erl2d::evo::Individual& i, std::uint32_t version) {
  io::check_version(ar, version, "Individual");
  ar(i.id, i.parent_id);
  i.age = io::get_int(ar);
  ar(i.morphology);
  ar(i.fitness);
}

void save(OutArchive& ar, const erl2d::StreamState& s, std::uint32_t) {
  ar(s.key[0], s.key[1], s.counter, s.used);
  for (std::uint32_t w : s.block) ar(w);
}
void load(InArchive& ar, erl2d::StreamState& s, std::uint32_t version) {
  io::check_version(ar, version, "StreamState");
  ar(s.key[0], s.key[1], s.counter, s.used);
  if (s.used > 4) io::corrupt(ar, fmt::format("a random stream has used {} of its 4 block words", s.used));
  for (std::uint32_t& w : s.block) ar(w);
}

void save(OutArchive& ar, const erl2d::rl::RunningStats& s, std::uint32_t) {
  io::put_doubles(ar, s.mean);
  io::put_doubles(ar, s.var);
  ar(s.count);
}
void load(InArchive& ar, erl2d::rl::RunningStats& s, std::uint32_t version) {
  io::check_version(ar, version, "RunningStats");
  s.mean = io::get_doubles(ar, "running statistics' means");
  s.var = io::get_doubles(ar, "running statistics' variances");
  if (s.mean.size() != s.var.size())
    io::corrupt(ar, fmt::format("running statistics have {} means but {} variances", s.mean.size(), s.var.size()));
  ar(s.count);
}

void save(OutArchive& ar, const erl2d::nn::Linear<float>& l, std::uint32_t) {
  io::put_matrix(ar, l.weight);
  io::put_matrix(ar, l.bias);
}
void load(InArchive& ar, erl2d::nn::Linear<float>& l, std::uint32_t version) {
  io::check_version(ar, version, "Linear");
  io::get_matrix(ar, l.weight, "a weight matrix");
  io::get_matrix(ar, l.bias, "a bias vector");
}

void save(OutArchive& ar, const erl2d::nn::MlpParams<float>& p, std::uint32_t) { io::put_vector(ar, p.layers); }
void load(InArchive& ar, erl2d::nn::MlpParams<float>& p, std::uint32_t version) {
  io::check_version(ar, version, "MlpParams");
  io::get_vector(ar, p.layers, "an MLP's layer list", io::kMaxVectorCount, io::kMinLayerBytes);
}

void save(OutArchive& ar, const erl2d::nn::PolicyParams& p, std::uint32_t) {
  ar(p.actor);
  io::put_matrix(ar, p.log_std);
  ar(p.critic);
}
void load(InArchive& ar, erl2d::nn::PolicyParams& p, std::uint32_t version) {
  io::check_version(ar, version, "PolicyParams");
  ar(p.actor);
  io::get_matrix(ar, p.log_std, "a log_std vector");
  ar(p.critic);
}

void save(OutArchive& ar, const erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t) {
  ar(a.m, a.v, a.step, a.beta1_power, a.beta2_power);
}
void load(InArchive& ar, erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t version) {
  io::check_version(ar, version, "AdamState");
  ar(a.m, a.v, a.step, a.beta1_power, a.beta2_power);
}

void save(OutArchive& ar, const erl2d::rl::LearnerState& s, std::uint32_t) {
  io::put_int(ar, s.obs_dim);
  io::put_int(ar, s.act_dim);
  ar(s.policy, s.adam, s.obs_stats, s.return_stats, s.discounted_return, s.action_stream, s.minibatch_stream,
     s.episodes);
  io::put_string(ar, s.algorithm);  // version 2 on
}
void load(InArchive& ar, erl2d::rl::LearnerState& s, std::uint32_t version) {
  io::check_version(ar, version, "LearnerState", io::kLearnerStateClassVersion);
  s.obs_dim = io::get_int(ar);
  s.act_dim = io::get_int(ar);
  ar(s.policy, s.adam, s.obs_stats, s.return_stats, s.discounted_return, s.action_stream, s.minibatch_stream,
     s.episodes);
  s.algorithm = version >= 2 ? io::get_string(ar, "a learner's algorithm") : "ppo";  // version 1: PPO was the only one
  if (s.algorithm.empty() || s.algorithm.size() > 64 ||
      s.algorithm.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_.") != std::string::npos)
    io::corrupt(ar, "a learner's algorithm name is not a registry name (lower-case letters, digits, '-', '_', '.')");
  if (const std::string problem = io::learner_shape_problem(s); !problem.empty()) io::corrupt(ar, problem);
}

void save(OutArchive& ar, const io::EpisodeDone& e, std::uint32_t) {
  ar(e.episode, e.episode_return, e.final_x, e.learner_hash);
  io::put_string(ar, e.failure);
  erl2d::runfolder::visit_gait_columns(e.gait, 2, [&](const erl2d::runfolder::Column&, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, int>) io::put_int(ar, v);
    else ar(v);
  });
}
void load(InArchive& ar, io::EpisodeDone& e, std::uint32_t version) {
  io::check_version(ar, version, "EpisodeDone", 2);
  ar(e.episode, e.episode_return, e.final_x, e.learner_hash);
  e.failure = io::get_string(ar, "an episode's failure text");
  if (version < 2) return;  // before the gait measures: not measured
  erl2d::runfolder::visit_gait_columns(e.gait, 2, [&](const erl2d::runfolder::Column&, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, int>) v = io::get_int(ar);
    else ar(v);
  });
}

void save(OutArchive& ar, const rf::GenerationRow& r, std::uint32_t) { io::save_row(ar, r); }
void load(InArchive& ar, rf::GenerationRow& r, std::uint32_t version) {
  io::load_row(ar, r, version, "GenerationRow", rf::kGenerationRowVersion);
}
void save(OutArchive& ar, const rf::EpisodeRow& r, std::uint32_t) { io::save_row(ar, r); }
void load(InArchive& ar, rf::EpisodeRow& r, std::uint32_t version) {
  io::load_row(ar, r, version, "EpisodeRow", rf::kEpisodeRowVersion);
}
void save(OutArchive& ar, const rf::FailureRow& r, std::uint32_t) { io::save_row(ar, r); }
void load(InArchive& ar, rf::FailureRow& r, std::uint32_t version) {
  io::load_row(ar, r, version, "FailureRow", rf::kFailureRowVersion);
}

void save(OutArchive& ar, const rf::ControllerRow& r, std::uint32_t) { io::save_row(ar, r); }
void load(InArchive& ar, rf::ControllerRow& r, std::uint32_t version) {
  io::load_row(ar, r, version, "ControllerRow", rf::kControllerRowVersion);
}

}  // namespace cereal

namespace erl2d::io {

void put_learner_parts(OutArchive& ar, const std::vector<rl::LearnerPart>& parts) {
  ar(static_cast<std::uint64_t>(parts.size()));
  for (const rl::LearnerPart& p : parts) {
    put_string(ar, p.name);
    put_doubles(ar, p.values);
  }
}

void get_learner_parts(InArchive& ar, rl::LearnerState& s) {
  const std::uint64_t n = get_count(ar, "a learner's part list", kMaxLearnerParts, 16);
  s.parts.clear();
  s.parts.reserve(static_cast<std::size_t>(n));
  for (std::uint64_t i = 0; i < n; ++i) {
    rl::LearnerPart& p = s.parts.emplace_back();
    p.name = get_string(ar, "a learner part's name");
    if (p.name.empty() || p.name.size() > kMaxPartNameBytes ||
        p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      corrupt(ar, "a learner part's name is not 1-64 lower-case letters, digits and '_'");
    for (std::uint64_t j = 0; j < i; ++j)
      if (s.parts[j].name == p.name) corrupt(ar, fmt::format("a learner has two parts called '{}'", p.name));
    p.values = get_doubles(ar, "a learner part's values");
  }
}

}  // namespace erl2d::io
