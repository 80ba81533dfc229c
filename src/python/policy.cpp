#include "python/policy.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "core/error.h"
#include "core/hash.h"
#include "core/rng.h"
#include "exp/config.h"
#include "exp/learner_registry.h"
#include "io/policy_file.h"
#include "picture/trained_controller.h"

namespace py = pybind11;

namespace erl2d::python {
namespace {

// A stream of action draws (Purpose::kPolicySample, keyed by the caller's seed).
struct ActionStream {
  explicit ActionStream(std::uint64_t seed) : stream(seed, Purpose::kPolicySample) {}
  Stream stream;
};

py::array_t<float> floats(std::span<const float> v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> doubles(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A weight matrix (out x in, column-major in erl2d) as a C-ordered out x in array.
template <class M>
py::array_t<float> matrix(const M& w) {
  py::array_t<float> a({static_cast<py::ssize_t>(w.rows()), static_cast<py::ssize_t>(w.cols())});
  float* p = a.mutable_data();
  for (Eigen::Index r = 0; r < w.rows(); ++r)
    for (Eigen::Index c = 0; c < w.cols(); ++c) *p++ = w(r, c);
  return a;
}

template <class P>
py::list layers(const P& mlp) {
  py::list out;
  for (const auto& l : mlp.layers)
    out.append(py::make_tuple(matrix(l.weight), floats(std::span<const float>(l.bias.data(), l.bias.size()))));
  return out;
}

class Policy {
 public:
  explicit Policy(io::PolicyFile file) : file_(std::move(file)) {
    config_ = exp::parse_config(file_.config_toml, file_.source + " (its config)");
    learner_ = exp::make_learner(config_, file_.learner.obs_dim, file_.learner.act_dim, file_.trial_seed,
                                 file_.individual, file_.learner, file_.controller);
  }

  static std::unique_ptr<Policy> from_run(const std::string& dir, int generation, std::int64_t individual,
                                          int controller) {
    io::PolicyFile f;
    {
      py::gil_scoped_release release;
      f = picture::trained_controller({dir, generation, individual, controller, 1});
    }
    return std::make_unique<Policy>(std::move(f));
  }

  static std::unique_ptr<Policy> from_file(const std::string& path) {
    return std::make_unique<Policy>(io::read_policy_file(path));
  }

  void save(const std::string& path) const { io::write_policy_file(path, file_); }

  py::array_t<float> act(const py::array_t<float, py::array::c_style | py::array::forcecast>& obs, bool deterministic,
                         ActionStream* rng) {
    if (obs.ndim() != 1 || obs.size() != file_.learner.obs_dim)
      throw InputError(fmt::format("Policy.act: the observation has {} values, the policy reads {} (one flat "
                                   "float32 array of obs_dim values)",
                                   obs.size(), file_.learner.obs_dim));
    const std::span<const float> o(obs.data(), static_cast<std::size_t>(obs.size()));
    if (deterministic) return floats(learner_->act_deterministic(o));
    if (!rng) throw InputError("Policy.act(deterministic=False): pass rng=erl2d.ActionStream(seed), the draws' stream");
    return floats(learner_->act_sampled(o, rng->stream));
  }

  py::dict weights() const {
    const rl::LearnerState& s = file_.learner;
    py::dict d;
    d["actor"] = layers(s.policy.actor);
    d["log_std"] = floats(std::span<const float>(s.policy.log_std.data(), s.policy.log_std.size()));
    d["critic"] = layers(s.policy.critic);
    d["obs_mean"] = doubles(s.obs_stats.mean);
    d["obs_var"] = doubles(s.obs_stats.var);
    d["obs_count"] = s.obs_stats.count;
    return d;
  }

  const io::PolicyFile& file() const { return file_; }
  std::string learner_hash() const { return hex64(rl::hash_learner_state(file_.learner)); }

 private:
  io::PolicyFile file_;
  exp::Config config_;
  std::unique_ptr<rl::Learner> learner_;
};

}  // namespace

void add_policy(py::module_& m) {
  py::class_<ActionStream>(m, "_ActionStream").def(py::init<std::uint64_t>(), py::arg("seed"));
  py::class_<Policy>(m, "_Policy")
      .def_static("from_run", &Policy::from_run, py::arg("dir"), py::arg("generation"), py::arg("individual"),
                  py::arg("controller"))
      .def_static("from_file", &Policy::from_file, py::arg("path"))
      .def("save", &Policy::save, py::arg("path"))
      .def("act", &Policy::act, py::arg("obs"), py::arg("deterministic"), py::arg("rng"))
      .def_property_readonly("weights", &Policy::weights)
      .def_property_readonly("learner_hash", &Policy::learner_hash)
      .def_property_readonly("source", [](const Policy& p) { return p.file().source; })
      .def_property_readonly("individual", [](const Policy& p) { return p.file().individual; })
      .def_property_readonly("controller", [](const Policy& p) { return p.file().controller; })
      .def_property_readonly("obs_dim", [](const Policy& p) { return p.file().learner.obs_dim; })
      .def_property_readonly("act_dim", [](const Policy& p) { return p.file().learner.act_dim; })
      .def_property_readonly("episodes", [](const Policy& p) { return p.file().learner.episodes; })
      .def_property_readonly("config_toml", [](const Policy& p) { return p.file().config_toml; });
}

}  // namespace erl2d::python
