#include "io/snapshot_payload.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <streambuf>

#include <cereal/archives/portable_binary.hpp>
#include <cereal/cereal.hpp>

#include "core/error.h"
#include "io/snapshot_limits.h"
#include "io/value_codec.h"
#include "runfolder/csv_table.h"

// Every serialised type is versioned from the first format on, so a later erl2d can read old
// snapshots (by branching on the version) and an old erl2d refuses new ones clearly.
CEREAL_CLASS_VERSION(erl2d::morph::Vec2, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Geom, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Joint, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Motor, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Body, 1)
CEREAL_CLASS_VERSION(erl2d::morph::RootJoints, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Morphology, 1)
CEREAL_CLASS_VERSION(erl2d::evo::Individual, 1)
CEREAL_CLASS_VERSION(erl2d::StreamState, 1)
CEREAL_CLASS_VERSION(erl2d::rl::RunningStats, 1)
CEREAL_CLASS_VERSION(erl2d::nn::Linear<float>, 1)
CEREAL_CLASS_VERSION(erl2d::nn::MlpParams<float>, 1)
CEREAL_CLASS_VERSION(erl2d::nn::PolicyParams, 1)
CEREAL_CLASS_VERSION(erl2d::nn::AdamState<erl2d::nn::PolicyParams>, 1)
CEREAL_CLASS_VERSION(erl2d::rl::LearnerState, erl2d::io::kLearnerStateClassVersion)
CEREAL_CLASS_VERSION(erl2d::io::EpisodeDone, 2)  // 2 added the gait measures
CEREAL_CLASS_VERSION(erl2d::runfolder::GenerationRow, erl2d::runfolder::kGenerationRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::EpisodeRow, erl2d::runfolder::kEpisodeRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::FailureRow, erl2d::runfolder::kFailureRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::ControllerRow, erl2d::runfolder::kControllerRowVersion)
// TrialSnapshot's version is written by encode_payload itself (3 or 4: see kTrialSnapshotClassVersion).

namespace erl2d::io {
namespace {

using OutArchive = cereal::PortableBinaryOutputArchive;
using InArchive = cereal::PortableBinaryInputArchive;

// An input stream buffer over bytes already in memory, which knows how many bytes remain (the
// bound every length read is checked against).
class ByteView : public std::streambuf {
 public:
  explicit ByteView(std::string_view bytes) {
    char* p = const_cast<char*>(bytes.data());  // read only: no put area is set
    setg(p, p, p + bytes.size());
  }
  std::uint64_t remaining() const { return static_cast<std::uint64_t>(egptr() - gptr()); }
};

// What the loaders need beyond the archive: where messages point, and the running tree counts.
struct LoadContext {
  const std::string* source = nullptr;  // names the file in messages
  const ByteView* bytes = nullptr;      // the payload being read
  int depth = 0;                        // nesting of the body being read
  std::uint64_t bodies = 0;             // bodies of the current morphology so far
  const char* kind = "snapshot";        // what is being read, for messages ("snapshot", "value")
};

thread_local LoadContext* t_load = nullptr;  // set by decode_payload for the duration of one load

[[noreturn]] void corrupt(const std::string& what) {
  throw InputError(fmt::format("{}: corrupt {}: {}", *t_load->source, t_load->kind, what));
}

std::uint64_t remaining() { return t_load->bytes->remaining(); }

void check_version(std::uint32_t version, const char* type, std::uint32_t newest = kPayloadClassVersion) {
  if (version > newest)
    throw InputError(fmt::format(
        "{}: this snapshot was written by a newer erl2d ({} is at version {}, this build reads up to version {}); "
        "use that erl2d or a newer one to resume it",
        *t_load->source, type, version, newest));
  if (version == 0) corrupt(fmt::format("{} has class version 0, which no erl2d writes", type));
}

template <class T>
T get(InArchive& ar) {
  T v;
  ar(v);
  return v;
}

void put_int(OutArchive& ar, int v) { ar(static_cast<std::int32_t>(v)); }
int get_int(InArchive& ar) { return get<std::int32_t>(ar); }

void put_bool(OutArchive& ar, bool v) { ar(static_cast<std::uint8_t>(v ? 1 : 0)); }
bool get_bool(InArchive& ar, const char* what) {
  const auto v = get<std::uint8_t>(ar);
  if (v > 1) corrupt(fmt::format("{} is {}, not 0 or 1", what, v));
  return v == 1;
}

// A count of elements that each take at least min_bytes of payload: checked against the cap
// and against what remains, so the caller may allocate it.
std::uint64_t get_count(InArchive& ar, const char* what, std::uint64_t max_count, std::uint64_t min_bytes) {
  const auto n = get<std::uint64_t>(ar);
  if (n > max_count) corrupt(fmt::format("{} says {} elements, over the limit of {}", what, n, max_count));
  if (n > remaining() / min_bytes)
    corrupt(fmt::format("{} says {} elements of at least {} bytes each, but only {} payload bytes remain", what, n,
                        min_bytes, remaining()));
  return n;
}

// A string's length: the same checks, in bytes.
std::uint64_t get_length(InArchive& ar, const char* what) {
  const auto n = get<std::uint64_t>(ar);
  if (n > kMaxStringBytes) corrupt(fmt::format("{} says {} bytes, over the limit of {}", what, n, kMaxStringBytes));
  if (n > remaining()) corrupt(fmt::format("{} says {} bytes, but only {} payload bytes remain", what, n, remaining()));
  return n;
}

void put_string(OutArchive& ar, const std::string& s) {
  ar(static_cast<std::uint64_t>(s.size()));
  ar(cereal::binary_data(s.data(), s.size()));
}
std::string get_string(InArchive& ar, const char* what) {
  std::string s(get_length(ar, what), '\0');
  ar(cereal::binary_data(s.data(), s.size()));
  return s;
}

void put_doubles(OutArchive& ar, const std::vector<double>& v) {
  ar(static_cast<std::uint64_t>(v.size()));
  ar(cereal::binary_data(v.data(), v.size() * sizeof(double)));
}
std::vector<double> get_doubles(InArchive& ar, const char* what) {
  std::vector<double> v(get_count(ar, what, kMaxVectorCount, sizeof(double)));
  ar(cereal::binary_data(v.data(), v.size() * sizeof(double)));
  return v;
}

// Vectors of classes: a count, then each element through cereal (versioned).
template <class T>
void put_vector(OutArchive& ar, const std::vector<T>& v) {
  ar(static_cast<std::uint64_t>(v.size()));
  for (const T& e : v) ar(e);
}
// Grows element by element as they are read, so memory follows the bytes actually consumed.
template <class T>
void get_vector(InArchive& ar, std::vector<T>& v, const char* what, std::uint64_t max_count, std::uint64_t min_bytes) {
  const std::uint64_t n = get_count(ar, what, max_count, min_bytes);
  v.clear();
  v.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
  for (std::uint64_t i = 0; i < n; ++i) {
    v.emplace_back();
    ar(v.back());
  }
}

// Eigen matrices and vectors: rows, cols (u64 each), then the coefficients' raw bits in
// column-major order.
template <class M>
void put_matrix(OutArchive& ar, const M& m) {
  using Scalar = typename M::Scalar;
  ar(static_cast<std::uint64_t>(m.rows()), static_cast<std::uint64_t>(m.cols()));
  ar(cereal::binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
}
template <class M>
void get_matrix(InArchive& ar, M& m, const char* what) {
  using Scalar = typename M::Scalar;
  const auto rows = get<std::uint64_t>(ar), cols = get<std::uint64_t>(ar);
  if (rows > kMaxMatrixDim || cols > kMaxMatrixDim)
    corrupt(fmt::format("{} is {} x {}, over the limit of {} per dimension", what, rows, cols, kMaxMatrixDim));
  if (M::ColsAtCompileTime == 1 && cols != 1)
    corrupt(fmt::format("{} is {} x {}, not a column vector", what, rows, cols));
  if (rows * cols > remaining() / sizeof(Scalar))
    corrupt(fmt::format("{} is {} x {}, but only {} payload bytes remain", what, rows, cols, remaining()));
  m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  ar(cereal::binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
}

// Minimum payload bytes of one element, for the count checks (smaller than the true sizes).
constexpr std::uint64_t kMinGeomBytes = 64, kMinMotorBytes = 24, kMinBodyBytes = 32, kMinIndividualBytes = 64,
                        kMinLayerBytes = 32, kMinLearnerBytes = 64, kMinEpisodeBytes = 36, kMinEpisodeListBytes = 8,
                        kMinGenerationRowBytes = 60, kMinEpisodeRowBytes = 36, kMinFailureRowBytes = 24,
                        kMinControllerLearnerBytes = 68, kMinControllerRowBytes = 44;

// A results row, column by column in the order of its column list (runfolder/*_row.h). A
// column a later row version added is read only from files of that version on.
template <class Row>
void save_row(OutArchive& ar, const Row& r) {
  visit_columns(r, [&](const runfolder::Column&, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, int>) put_int(ar, v);
    else if constexpr (std::is_same_v<T, std::string>) put_string(ar, v);
    else ar(v);
  });
}
template <class Row>
void load_row(InArchive& ar, Row& r, std::uint32_t version, const char* type, std::uint32_t newest) {
  check_version(version, type, newest);
  visit_columns(r, [&](const runfolder::Column& c, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if (static_cast<std::uint32_t>(c.since) > version) return;
    if constexpr (std::is_same_v<T, int>) v = get_int(ar);
    else if constexpr (std::is_same_v<T, std::string>) v = get_string(ar, "a results cell");
    else ar(v);
  });
}

// The rows of a CSV file as snapshots before version 3 held it (the file's text; empty for a
// file the snapshot did not hold yet). Read as leniently as those builds wrote: infinities pass
// (they did not refuse them yet).
template <class Row>
std::vector<Row> rows_of_text(const std::string& text, const char* file) {
  if (text.empty()) return {};
  try {
    return runfolder::parse_table<Row>(text, file, /*infinities=*/true).rows;
  } catch (const InputError& e) {
    corrupt(fmt::format("the text of {} it holds: {}", file, e.what()));
  }
}

// A learner whose parts disagree in shape would fail deep inside nn later; refuse it here.
void check_mlp(const nn::MlpParams<float>& p, int in, int out, const char* what) {
  if (p.layers.empty()) corrupt(fmt::format("{} has no layers", what));
  Eigen::Index width = in;
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    const auto& layer = p.layers[l];
    if (layer.weight.cols() != width || layer.bias.size() != layer.weight.rows())
      corrupt(fmt::format("{} layer {} has shape {} x {} with {} biases after width {}", what, l, layer.weight.rows(),
                          layer.weight.cols(), layer.bias.size(), width));
    width = layer.weight.rows();
  }
  if (width != out) corrupt(fmt::format("{} ends in width {}, not {}", what, width, out));
}

void check_learner(const rl::LearnerState& s) {
  if (s.obs_dim < 1 || s.act_dim < 1)
    corrupt(fmt::format("a learner has observation width {} and action width {}", s.obs_dim, s.act_dim));
  check_mlp(s.policy.actor, s.obs_dim, s.act_dim, "a learner's actor");
  check_mlp(s.policy.critic, s.obs_dim, 1, "a learner's critic");
  if (s.policy.log_std.size() != s.act_dim) corrupt("a learner's log_std does not match its action width");
  try {
    nn::for_each_tensor([](auto...) {}, s.policy, s.adam.m, s.adam.v);
  } catch (const std::invalid_argument&) {
    corrupt("a learner's Adam moments differ in shape from its parameters");
  }
  if (s.obs_stats.mean.size() != static_cast<std::size_t>(s.obs_dim))
    corrupt("a learner's observation statistics do not match its observation width");
  if (s.return_stats.mean.size() != 1) corrupt("a learner's return statistics are not one-dimensional");
}

// Restores the enclosing body depth when a body's load ends (normally or by exception).
struct DepthGuard {
  DepthGuard() {
    if (++t_load->depth > kMaxTreeDepth)
      corrupt(fmt::format("a body tree nests deeper than the limit of {} levels", kMaxTreeDepth));
  }
  ~DepthGuard() { --t_load->depth; }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;
};

}  // namespace
}  // namespace erl2d::io

// cereal finds these by argument-dependent lookup on its archive types (namespace cereal).
// Fields are written in declaration order; never reorder them within a class version.
namespace cereal {

using erl2d::io::get;
using erl2d::io::InArchive;
using erl2d::io::OutArchive;
namespace em = erl2d::morph;
namespace io = erl2d::io;

void save(OutArchive& ar, const em::Vec2& v, std::uint32_t) { ar(v.x, v.z); }
void load(InArchive& ar, em::Vec2& v, std::uint32_t version) {
  io::check_version(version, "Vec2");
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
  io::check_version(version, "Geom");
  g.name = io::get_string(ar, "a geom name");
  const auto type = get<std::uint32_t>(ar);
  if (type > static_cast<std::uint32_t>(em::GeomType::kBox)) io::corrupt(fmt::format("geom type {} is unknown", type));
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
  io::check_version(version, "Joint");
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
  io::check_version(version, "Motor");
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
  io::check_version(version, "Body");
  const io::DepthGuard depth;
  b.name = io::get_string(ar, "a body name");
  ar(b.pos);
  io::get_vector(ar, b.geoms, "a body's geom list", io::kMaxVectorCount, io::kMinGeomBytes);
  b.joint.reset();
  if (io::get_bool(ar, "a body's has-joint flag")) ar(b.joint.emplace());
  // Count the children before reading them, so the body cap bounds what the tree allocates.
  const auto children = get<std::uint64_t>(ar);
  io::t_load->bodies += std::min<std::uint64_t>(children, io::kMaxBodies + 1);
  if (io::t_load->bodies > io::kMaxBodies)
    io::corrupt(fmt::format("a morphology has more than the limit of {} bodies", io::kMaxBodies));
  if (children > io::remaining() / io::kMinBodyBytes)
    io::corrupt(fmt::format("a body says {} children, but only {} payload bytes remain", children, io::remaining()));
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
  io::check_version(version, "RootJoints");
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
  io::check_version(version, "Morphology");
  m.model = io::get_string(ar, "a model name");
  m.description = io::get_string(ar, "a morphology description");
  m.degrees = io::get_bool(ar, "a morphology's degrees flag");
  ar(m.total_mass);
  ar(m.root_joints);
  io::t_load->bodies = 1;  // the root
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
  io::check_version(version, "Individual");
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
  io::check_version(version, "StreamState");
  ar(s.key[0], s.key[1], s.counter, s.used);
  if (s.used > 4) io::corrupt(fmt::format("a random stream has used {} of its 4 block words", s.used));
  for (std::uint32_t& w : s.block) ar(w);
}

void save(OutArchive& ar, const erl2d::rl::RunningStats& s, std::uint32_t) {
  io::put_doubles(ar, s.mean);
  io::put_doubles(ar, s.var);
  ar(s.count);
}
void load(InArchive& ar, erl2d::rl::RunningStats& s, std::uint32_t version) {
  io::check_version(version, "RunningStats");
  s.mean = io::get_doubles(ar, "running statistics' means");
  s.var = io::get_doubles(ar, "running statistics' variances");
  if (s.mean.size() != s.var.size())
    io::corrupt(fmt::format("running statistics have {} means but {} variances", s.mean.size(), s.var.size()));
  ar(s.count);
}

void save(OutArchive& ar, const erl2d::nn::Linear<float>& l, std::uint32_t) {
  io::put_matrix(ar, l.weight);
  io::put_matrix(ar, l.bias);
}
void load(InArchive& ar, erl2d::nn::Linear<float>& l, std::uint32_t version) {
  io::check_version(version, "Linear");
  io::get_matrix(ar, l.weight, "a weight matrix");
  io::get_matrix(ar, l.bias, "a bias vector");
}

void save(OutArchive& ar, const erl2d::nn::MlpParams<float>& p, std::uint32_t) { io::put_vector(ar, p.layers); }
void load(InArchive& ar, erl2d::nn::MlpParams<float>& p, std::uint32_t version) {
  io::check_version(version, "MlpParams");
  io::get_vector(ar, p.layers, "an MLP's layer list", io::kMaxVectorCount, io::kMinLayerBytes);
}

void save(OutArchive& ar, const erl2d::nn::PolicyParams& p, std::uint32_t) {
  ar(p.actor);
  io::put_matrix(ar, p.log_std);
  ar(p.critic);
}
void load(InArchive& ar, erl2d::nn::PolicyParams& p, std::uint32_t version) {
  io::check_version(version, "PolicyParams");
  ar(p.actor);
  io::get_matrix(ar, p.log_std, "a log_std vector");
  ar(p.critic);
}

void save(OutArchive& ar, const erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t) {
  ar(a.m, a.v, a.step, a.beta1_power, a.beta2_power);
}
void load(InArchive& ar, erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t version) {
  io::check_version(version, "AdamState");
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
  io::check_version(version, "LearnerState", io::kLearnerStateClassVersion);
  s.obs_dim = io::get_int(ar);
  s.act_dim = io::get_int(ar);
  ar(s.policy, s.adam, s.obs_stats, s.return_stats, s.discounted_return, s.action_stream, s.minibatch_stream,
     s.episodes);
  s.algorithm = version >= 2 ? io::get_string(ar, "a learner's algorithm") : "ppo";  // version 1: PPO was the only one
  if (s.algorithm.empty() || s.algorithm.size() > 64 ||
      s.algorithm.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_.") != std::string::npos)
    io::corrupt("a learner's algorithm name is not a registry name (lower-case letters, digits, '-', '_', '.')");
  io::check_learner(s);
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
  io::check_version(version, "EpisodeDone", 2);
  ar(e.episode, e.episode_return, e.final_x, e.learner_hash);
  e.failure = io::get_string(ar, "an episode's failure text");
  if (version < 2) return;  // before the gait measures: not measured
  erl2d::runfolder::visit_gait_columns(e.gait, 2, [&](const erl2d::runfolder::Column&, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, int>) v = io::get_int(ar);
    else ar(v);
  });
}

namespace rf = erl2d::runfolder;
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

// TrialSnapshot, called with its version (written before it, as cereal writes a class version).
void save_trial_snapshot(OutArchive& ar, const io::TrialSnapshot& s, std::uint32_t version) {
  io::put_string(ar, s.config_toml);
  ar(s.config_hash);
  io::put_int(ar, s.trial);
  ar(s.seed);
  io::put_int(ar, s.next_generation);
  ar(s.next_id);
  io::put_vector(ar, s.population);
  ar(static_cast<std::uint64_t>(s.learners.size()));
  for (const auto& [id, learner] : s.learners) ar(id, learner);
  // Version 3: the results as rows (versions 1 and 2 held the CSV files' text).
  io::put_vector(ar, s.generation_rows);
  io::put_vector(ar, s.episode_rows);
  io::put_vector(ar, s.failure_rows);
  ar(static_cast<std::uint64_t>(s.generation_episodes.size()));
  for (const auto& done : s.generation_episodes) io::put_vector(ar, done);
  if (version < 4) return;
  // Version 4: several controllers per body.
  io::put_int(ar, s.controllers);
  ar(static_cast<std::uint64_t>(s.controller_learners.size()));
  for (const io::ControllerLearner& c : s.controller_learners) {
    ar(c.individual);
    io::put_int(ar, c.controller);
    ar(c.learner);
  }
  io::put_vector(ar, s.controller_rows);
}
void load_trial_snapshot(InArchive& ar, io::TrialSnapshot& s, std::uint32_t version) {
  io::check_version(version, "TrialSnapshot", io::kTrialSnapshotClassVersion);
  s.config_toml = io::get_string(ar, "the config text");
  ar(s.config_hash);
  s.trial = io::get_int(ar);
  ar(s.seed);
  s.next_generation = io::get_int(ar);
  ar(s.next_id);
  io::get_vector(ar, s.population, "the population", io::kMaxVectorCount, io::kMinIndividualBytes);
  const std::uint64_t n = io::get_count(ar, "the learner list", io::kMaxVectorCount, io::kMinLearnerBytes);
  s.learners.clear();
  s.learners.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
  for (std::uint64_t i = 0; i < n; ++i) {
    auto& [id, learner] = s.learners.emplace_back();
    ar(id, learner);
    if (i > 0 && id <= s.learners[i - 1].first)
      io::corrupt(fmt::format("learner ids are not ascending ({} after {})", id, s.learners[i - 1].first));
  }
  s.generation_rows.clear();
  s.episode_rows.clear();
  s.failure_rows.clear();
  s.generation_episodes.clear();
  if (version >= 3) {
    io::get_vector(ar, s.generation_rows, "the generations rows", io::kMaxVectorCount, io::kMinGenerationRowBytes);
    io::get_vector(ar, s.episode_rows, "the episodes rows", io::kMaxVectorCount, io::kMinEpisodeRowBytes);
    io::get_vector(ar, s.failure_rows, "the failures rows", io::kMaxVectorCount, io::kMinFailureRowBytes);
  } else {
    s.generation_rows = io::rows_of_text<rf::GenerationRow>(io::get_string(ar, "the generations CSV"), "generations.csv");
    if (version < 2) return;  // written between generations, before episodes.csv existed
    s.episode_rows = io::rows_of_text<rf::EpisodeRow>(io::get_string(ar, "the episodes CSV"), "episodes.csv");
    s.failure_rows = io::rows_of_text<rf::FailureRow>(io::get_string(ar, "the failures CSV"), "failures.csv");
  }
  const std::uint64_t listed =
      io::get_count(ar, "the generation in progress", io::kMaxVectorCount, io::kMinEpisodeListBytes);
  s.generation_episodes.resize(static_cast<std::size_t>(listed));
  for (auto& done : s.generation_episodes)
    io::get_vector(ar, done, "an individual's finished episodes", io::kMaxVectorCount, io::kMinEpisodeBytes);
  s.controllers = 1;
  s.controller_learners.clear();
  s.controller_rows.clear();
  if (version >= 4) {
    s.controllers = io::get_int(ar);
    if (s.controllers < 2 || s.controllers > 16)
      io::corrupt(fmt::format("{} controllers per body, not in [2, 16] (a version 4 snapshot has several)",
                              s.controllers));
    const std::uint64_t n =
        io::get_count(ar, "the controller learner list", io::kMaxVectorCount, io::kMinControllerLearnerBytes);
    s.controller_learners.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
    for (std::uint64_t i = 0; i < n; ++i) {
      io::ControllerLearner& c = s.controller_learners.emplace_back();
      ar(c.individual);
      c.controller = io::get_int(ar);
      ar(c.learner);
      if (c.controller < 1 || c.controller >= s.controllers)
        io::corrupt(fmt::format("individual {}'s controller {} is not in [1, {}]", c.individual, c.controller,
                                s.controllers - 1));
      if (i > 0) {
        const io::ControllerLearner& p = s.controller_learners[i - 1];
        if (c.individual < p.individual || (c.individual == p.individual && c.controller <= p.controller))
          io::corrupt(fmt::format("controller learners are not ascending (individual {} controller {} after "
                                  "individual {} controller {})",
                                  c.individual, c.controller, p.individual, p.controller));
      }
    }
    io::get_vector(ar, s.controller_rows, "the controllers rows", io::kMaxVectorCount, io::kMinControllerRowBytes);
  }
  const std::uint64_t evaluations = s.population.size() * static_cast<std::uint64_t>(s.controllers);
  if (listed != 0 && listed != evaluations)
    io::corrupt(fmt::format("the generation in progress lists {} evaluations, but the population has {} x {} "
                            "controllers",
                            listed, s.population.size(), s.controllers));
}

}  // namespace cereal

namespace erl2d::io {

std::string encode_payload(const TrialSnapshot& s) {
  for (std::size_t i = 1; i < s.learners.size(); ++i)
    if (s.learners[i].first <= s.learners[i - 1].first)
      throw std::invalid_argument("io: snapshot learners must be in strictly ascending id order");
  if (s.controllers < 1 || (s.controllers == 1 && (!s.controller_learners.empty() || !s.controller_rows.empty())))
    throw std::invalid_argument("io: a snapshot with one controller per body holds no controller learners or rows");
  // One controller per body: version 3, the bytes every earlier build wrote; several: version 4.
  const std::uint32_t version = s.controllers > 1 ? kTrialSnapshotClassVersion : 3;
  std::ostringstream out(std::ios::binary);
  {
    OutArchive ar(out, OutArchive::Options::LittleEndian());
    ar(version);  // where cereal writes a class version, the first time the class occurs
    cereal::save_trial_snapshot(ar, s, version);
  }
  return std::move(out).str();
}

TrialSnapshot decode_payload(std::string_view payload, const std::string& source) {
  ByteView bytes(payload);
  LoadContext context{&source, &bytes};
  struct Scope {  // t_load points at this call's context only while it runs
    LoadContext* previous;
    ~Scope() { t_load = previous; }
  } scope{t_load};
  t_load = &context;
  // The first byte is cereal's endianness flag; erl2d writes little-endian (1) only.
  if (payload.empty() || payload[0] != 1)
    corrupt("the payload does not start with the little-endian portable-binary flag");
  std::istream in(&bytes);
  TrialSnapshot s;
  try {
    InArchive ar(in);
    cereal::load_trial_snapshot(ar, s, get<std::uint32_t>(ar));
  } catch (const cereal::Exception& e) {
    corrupt(fmt::format("the payload ends early ({})", e.what()));
  }
  if (bytes.remaining() != 0)
    corrupt(fmt::format("the payload goes on for {} bytes after the snapshot's end", bytes.remaining()));
  return s;
}

}  // namespace erl2d::io

// io/value_codec.h: the same archive and the same per-type functions, one value at a time.
namespace erl2d::io {

struct ValueWriter::Impl {
  std::ostringstream out{std::ios::binary};
  std::optional<OutArchive> ar;
  Impl() { ar.emplace(out, OutArchive::Options::LittleEndian()); }
};

namespace {

OutArchive& open_archive(std::optional<OutArchive>& ar) {
  if (!ar) throw std::logic_error("io::ValueWriter: written to after bytes()");
  return *ar;
}

}  // namespace

ValueWriter::ValueWriter() : impl_(std::make_unique<Impl>()) {}
ValueWriter::~ValueWriter() = default;
void ValueWriter::u64(std::uint64_t v) { open_archive(impl_->ar)(v); }
void ValueWriter::i64(std::int64_t v) { open_archive(impl_->ar)(v); }
void ValueWriter::i32(int v) { put_int(open_archive(impl_->ar), v); }
void ValueWriter::boolean(bool v) { put_bool(open_archive(impl_->ar), v); }
void ValueWriter::f32(float v) { open_archive(impl_->ar)(v); }
void ValueWriter::f64(double v) { open_archive(impl_->ar)(v); }
void ValueWriter::text(const std::string& v) { put_string(open_archive(impl_->ar), v); }
void ValueWriter::morphology(const morph::Morphology& v) { open_archive(impl_->ar)(v); }
void ValueWriter::learner(const rl::LearnerState& v) { open_archive(impl_->ar)(v); }
void ValueWriter::individual(const evo::Individual& v) { open_archive(impl_->ar)(v); }
void ValueWriter::episode(const EpisodeDone& v) { open_archive(impl_->ar)(v); }
std::string ValueWriter::bytes() {
  open_archive(impl_->ar);
  impl_->ar.reset();  // flushes
  return std::move(impl_->out).str();
}

struct ValueReader::Impl {
  std::string source;
  ByteView bytes;
  std::istream in;
  std::optional<InArchive> ar;
  LoadContext context;
  Impl(std::string_view b, std::string s) : source(std::move(s)), bytes(b), in(&bytes) {
    context.source = &source;
    context.bytes = &bytes;
    context.kind = "value";
  }
};

namespace {

// Runs f with t_load pointing at this reader's context, cereal's errors as corrupt data.
template <class F>
auto reading(ValueReader::Impl& impl, F f) {
  struct Scope {
    LoadContext* previous;
    ~Scope() { t_load = previous; }
  } scope{t_load};
  t_load = &impl.context;
  try {
    return f(*impl.ar);
  } catch (const cereal::Exception& e) {
    corrupt(fmt::format("the value ends early ({})", e.what()));
  }
}

}  // namespace

ValueReader::ValueReader(std::string_view bytes, std::string source)
    : impl_(std::make_unique<Impl>(bytes, std::move(source))) {
  if (bytes.empty() || bytes[0] != 1)
    throw InputError(fmt::format("{}: corrupt value: it does not start with the little-endian portable-binary flag",
                                 impl_->source));
  impl_->ar.emplace(impl_->in);
}
ValueReader::~ValueReader() = default;

std::uint64_t ValueReader::u64() { return reading(*impl_, [](InArchive& ar) { return get<std::uint64_t>(ar); }); }
std::int64_t ValueReader::i64() { return reading(*impl_, [](InArchive& ar) { return get<std::int64_t>(ar); }); }
int ValueReader::i32() { return reading(*impl_, [](InArchive& ar) { return get_int(ar); }); }
bool ValueReader::boolean(const char* what) {
  return reading(*impl_, [what](InArchive& ar) { return get_bool(ar, what); });
}
float ValueReader::f32() { return reading(*impl_, [](InArchive& ar) { return get<float>(ar); }); }
double ValueReader::f64() { return reading(*impl_, [](InArchive& ar) { return get<double>(ar); }); }
std::string ValueReader::text(const char* what) {
  return reading(*impl_, [what](InArchive& ar) { return get_string(ar, what); });
}
morph::Morphology ValueReader::morphology() {
  return reading(*impl_, [](InArchive& ar) { return get<morph::Morphology>(ar); });
}
rl::LearnerState ValueReader::learner() {
  return reading(*impl_, [](InArchive& ar) { return get<rl::LearnerState>(ar); });
}
evo::Individual ValueReader::individual() {
  return reading(*impl_, [](InArchive& ar) { return get<evo::Individual>(ar); });
}
EpisodeDone ValueReader::episode() { return reading(*impl_, [](InArchive& ar) { return get<EpisodeDone>(ar); }); }
std::uint64_t ValueReader::count(const char* what, std::uint64_t min_bytes) {
  return reading(*impl_, [&](InArchive& ar) { return get_count(ar, what, kMaxVectorCount, min_bytes); });
}
void ValueReader::finish() {
  if (impl_->bytes.remaining() != 0)
    throw InputError(fmt::format("{}: corrupt value: {} bytes left after the last value", impl_->source,
                                 impl_->bytes.remaining()));
}

}  // namespace erl2d::io
