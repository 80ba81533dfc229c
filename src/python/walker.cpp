#include "python/walker.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/fp_env.h"
#include "core/hash.h"
#include "core/rng.h"
#include "env/walker_env.h"
#include "raster/cairo_canvas.h"
#include "viz/episode_frame.h"

namespace py = pybind11;

namespace erl2d::python {
namespace {

py::array_t<float> copy_floats(std::span<const float> v) {
  py::array_t<float> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// One environment's state and its bookkeeping, without Python: reset(seed) uses the stream
// `erl2d simulate` resets with, (seed, env reset, {episode}), episode counting resets since the
// last seed; the trajectory hash and return are those of `erl2d simulate` (exp/scripted_run.cpp).
class WalkerCore {
 public:
  explicit WalkerCore(std::shared_ptr<Body> body)
      : body_(std::move(body)), env_(body_->loaded->model, body_->loaded->config.env) {}

  void reset(std::optional<std::uint64_t> seed) {
    if (seed) {
      seed_ = *seed;
      episode_ = 0;
    }
    Stream rng(seed_, Purpose::kEnvReset, {episode_});
    ++episode_;
    env_.Reset(rng);
    hash_ = Hasher();
    return_ = 0;
    started_ = true;
  }

  // A checked action (act_dim finite floats) into the env; the hash as `erl2d simulate` takes it.
  env::StepResult step(std::span<const float> action) {
    const env::StepResult s = env_.Step(action);
    return_ += s.reward;
    hash_.f32(s.reward);
    const int nl = static_cast<int>(env_.model().links.size());
    for (int l = 0; l < nl; ++l) {
      const sim::LinkState ls = env_.world().link_state(l);
      for (float v : {ls.x, ls.y, ls.angle, ls.vx, ls.vy, ls.omega}) hash_.f32(v);
    }
    return s;
  }

  // InputError unless `action` is a flat array of act_dim finite values; `what` names the caller.
  void check_action(const float* a, std::size_t n, int ndim, const char* what) const {
    if (ndim > 1 || static_cast<int>(n) != env_.act_dim())
      throw InputError(fmt::format("{}: the action has {} values, the body has {} motors "
                                   "(a flat array of act_dim floats in [-1, 1])",
                                   what, n, env_.act_dim()));
    for (int i = 0; i < env_.act_dim(); ++i)
      if (!std::isfinite(a[i])) throw InputError(fmt::format("{}: action[{}] is {} (finite values in [-1, 1])", what, i, a[i]));
  }

  const env::WalkerEnv& env() const { return env_; }
  const std::shared_ptr<Body>& body() const { return body_; }
  bool started() const { return started_; }
  std::string trajectory_hash() const { return hex64(hash_.value()); }
  double episode_return() const { return return_; }

 private:
  std::shared_ptr<Body> body_;
  env::WalkerEnv env_;
  std::uint64_t seed_ = 0;
  std::uint64_t episode_ = 0;
  bool started_ = false;
  Hasher hash_;
  double return_ = 0;
};

std::vector<sim::LinkState> pose_of(const env::WalkerEnv& e) {
  std::vector<sim::LinkState> p;
  for (int l = 0; l < static_cast<int>(e.model().links.size()); ++l) p.push_back(e.world().link_state(l));
  return p;
}

// The walker environment for Python (erl2d.WalkerEnv). With `rgb_array`, every pose since the
// last reset is kept and render() draws the newest as `erl2d replay`'s video frames are drawn
// (viz/episode_frame.h, Cairo), as an H x W x 3 uint8 array; the frame's size is fixed at the
// first reset.
class Env {
 public:
  Env(std::shared_ptr<Body> body, bool rgb_array) : core_(std::move(body)), rgb_array_(rgb_array) {}

  // Each call takes the env's mutex once the GIL is released: two Python threads calling one env
  // take turns (its state is never stepped twice at once).
  py::array_t<float> reset(std::optional<std::uint64_t> seed) {
    require_default_fp_env("erl2d.WalkerEnv.reset");
    std::vector<float> obs;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      core_.reset(seed);
      if (rgb_array_) {
        poses_.assign(1, pose_of(core_.env()));
        steps_.assign(1, 0);
      }
      obs.assign(core_.env().observation().begin(), core_.env().observation().end());
    }
    return copy_floats(obs);
  }

  py::tuple step(const py::array_t<float, py::array::c_style | py::array::forcecast>& action) {
    core_.check_action(action.data(), static_cast<std::size_t>(action.size()), static_cast<int>(action.ndim()),
                       "WalkerEnv.step");
    env::StepResult s;
    std::vector<float> obs;
    float x = 0;
    int steps = 0;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!core_.started()) throw InputError("WalkerEnv.step: call reset() first");
      s = core_.step(std::span<const float>(action.data(), static_cast<std::size_t>(action.size())));
      if (rgb_array_) {
        poses_.push_back(pose_of(core_.env()));
        steps_.push_back(core_.env().steps());
      }
      obs.assign(core_.env().observation().begin(), core_.env().observation().end());
      x = core_.env().fitness();
      steps = core_.env().steps();
    }
    py::dict info;
    info["x"] = x;
    info["steps"] = steps;
    info["healthy"] = s.healthy;
    return py::make_tuple(copy_floats(obs), py::float_(s.reward), s.terminated, s.truncated, info);
  }

  py::object render() {
    if (!rgb_array_) return py::none();
    std::lock_guard<std::mutex> lock(mutex_);  // with the GIL held: a step holds this lock without it
    if (poses_.empty()) throw InputError("WalkerEnv.render: call reset() first");
    const sim::Model& model = core_.env().model();
    viz::EpisodeSvgOptions opt;
    opt.seconds_per_step = core_.body()->loaded->config.sim.dt;
    opt.width = 640;
    opt.caption = {fmt::format("{}: step {}, x {:.3f} m", core_.body()->path, core_.env().steps(),
                               core_.env().fitness())};
    if (!canvas_) {
      const viz::FrameSize size = viz::episode_frame_size(model, poses_, opt);
      canvas_ = std::make_unique<raster::FrameCanvas>(size.width, size.height);
    }
    const std::vector<std::uint8_t>& bgra =
        canvas_->render([&](draw::Canvas& c) { viz::draw_episode_frame(c, model, poses_, steps_, poses_.size() - 1, opt); });
    const int w = canvas_->width(), h = canvas_->height();
    py::array_t<std::uint8_t> rgb({h, w, 3});
    std::uint8_t* out = rgb.mutable_data();
    for (std::size_t i = 0, n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h); i < n; ++i) {
      out[3 * i] = bgra[4 * i + 2];
      out[3 * i + 1] = bgra[4 * i + 1];
      out[3 * i + 2] = bgra[4 * i];
    }
    return rgb;
  }

  int obs_dim() const { return core_.env().obs_dim(); }
  int act_dim() const { return core_.env().act_dim(); }
  int episode_steps() const { return core_.body()->loaded->config.env.episode_steps; }
  int steps() const { return core_.env().steps(); }
  float x() const { return core_.env().fitness(); }
  std::string trajectory_hash() const { return core_.trajectory_hash(); }
  double episode_return() const { return core_.episode_return(); }
  const std::shared_ptr<Body>& body() const { return core_.body(); }
  double fps() const { return 1.0 / static_cast<double>(core_.body()->loaded->config.sim.dt); }

 private:
  WalkerCore core_;
  bool rgb_array_;
  std::mutex mutex_;
  std::vector<std::vector<sim::LinkState>> poses_;
  std::vector<int> steps_;
  std::unique_ptr<raster::FrameCanvas> canvas_;
};

// Runs job(i) for i in [0, n) on `threads` threads that live as long as the pool: a step of n
// environments is one call, without a thread started per step. The order of the jobs never
// matters: each touches its own environment only.
class StepPool {
 public:
  explicit StepPool(int threads) {
    for (int t = 0; t < threads; ++t) workers_.emplace_back([this] { work(); });
  }
  ~StepPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  void run(int n, const std::function<void(int)>& job) {
    std::unique_lock<std::mutex> lock(mutex_);
    job_ = &job;
    n_ = n;
    next_ = 0;
    done_ = 0;
    errors_.assign(static_cast<std::size_t>(n), nullptr);
    ++round_;
    wake_.notify_all();
    finished_.wait(lock, [this] { return done_ == n_; });
    job_ = nullptr;
    for (const std::exception_ptr& e : errors_)
      if (e) std::rethrow_exception(e);
  }

 private:
  void work() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || (round_ != seen && next_ < n_); });
      if (stop_) return;
      while (next_ < n_) {
        const int i = next_++;
        lock.unlock();
        try {
          (*job_)(i);
        } catch (...) {
          errors_[static_cast<std::size_t>(i)] = std::current_exception();
        }
        lock.lock();
        if (++done_ == n_) finished_.notify_all();
      }
      seen = round_;
    }
  }
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0, next_ = 0, done_ = 0;
  std::uint64_t round_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

// n environments stepped together (erl2d.VectorWalkerEnv): batched observations, rewards,
// terminated and truncated flags; Gymnasium 1.0's next-step autoreset (an env that ended on the
// last call is reset by this one, its action ignored, with reward 0 and both flags false).
class VectorEnv {
 public:
  VectorEnv(const std::vector<std::shared_ptr<Body>>& bodies, int threads) {
    if (bodies.empty()) throw InputError("VectorWalkerEnv: no environment (give n >= 1 or a list of bodies)");
    for (const auto& b : bodies) envs_.push_back(std::make_unique<WalkerCore>(b));
    act_dim_ = envs_.front()->env().act_dim();
    obs_dim_ = envs_.front()->env().obs_dim();
    for (std::size_t i = 0; i < envs_.size(); ++i)
      if (envs_[i]->env().act_dim() != act_dim_ || envs_[i]->env().obs_dim() != obs_dim_)
        throw InputError(fmt::format("VectorWalkerEnv: env {} ({}) has {} observations and {} actions, env 0 ({}) "
                                     "{} and {}: a vector env's bodies share their widths",
                                     i, bodies[i]->path, envs_[i]->env().obs_dim(), envs_[i]->env().act_dim(),
                                     bodies[0]->path, obs_dim_, act_dim_));
    ended_.assign(envs_.size(), 0);
    pool_ = std::make_unique<StepPool>(std::clamp(threads, 1, static_cast<int>(envs_.size())));
  }

  py::array_t<float> reset(const std::vector<std::optional<std::uint64_t>>& seeds) {
    require_default_fp_env("erl2d.VectorWalkerEnv.reset");
    if (seeds.size() != envs_.size())
      throw InputError(fmt::format("VectorWalkerEnv.reset: {} seeds for {} envs", seeds.size(), envs_.size()));
    std::vector<float> obs;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);  // one call at a time (the pool runs one round)
      pool_->run(n(), [&](int i) { envs_[static_cast<std::size_t>(i)]->reset(seeds[static_cast<std::size_t>(i)]); });
      std::fill(ended_.begin(), ended_.end(), 0);
      obs = observations();
    }
    return batch(obs);
  }

  py::tuple step(const py::array_t<float, py::array::c_style | py::array::forcecast>& actions) {
    if (actions.ndim() != 2 || actions.shape(0) != n() || actions.shape(1) != act_dim_)
      throw InputError(fmt::format("VectorWalkerEnv.step: actions must be {} x {} (one row per env)", n(), act_dim_));
    for (int i = 0; i < n(); ++i)
      envs_[static_cast<std::size_t>(i)]->check_action(actions.data() + static_cast<std::size_t>(i) * act_dim_,
                                                       static_cast<std::size_t>(act_dim_), 1, "VectorWalkerEnv.step");
    py::array_t<float> rewards(n());
    py::array_t<bool> terminated(n()), truncated(n()), healthy(n());
    py::array_t<std::int64_t> steps(n());
    float* r = rewards.mutable_data();
    bool *te = terminated.mutable_data(), *tr = truncated.mutable_data(), *he = healthy.mutable_data();
    std::int64_t* st = steps.mutable_data();
    std::vector<float> obs, xs(static_cast<std::size_t>(n()));
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& e : envs_)
        if (!e->started()) throw InputError("VectorWalkerEnv.step: call reset() first");
      pool_->run(n(), [&](int i) {
        const std::size_t k = static_cast<std::size_t>(i);
        WalkerCore& e = *envs_[k];
        if (ended_[k]) {  // next-step autoreset: the next episode of this env's seed
          e.reset(std::nullopt);
          r[k] = 0;
          te[k] = tr[k] = false;
          he[k] = true;
          ended_[k] = 0;
        } else {
          const env::StepResult s = e.step(std::span<const float>(actions.data() + k * act_dim_, act_dim_));
          r[k] = s.reward;
          te[k] = s.terminated;
          tr[k] = s.truncated;
          he[k] = s.healthy;
          ended_[k] = s.terminated || s.truncated;
        }
        st[k] = e.env().steps();
        xs[k] = e.env().fitness();
      });
      obs = observations();
    }
    py::dict info;
    info["steps"] = steps;
    info["healthy"] = healthy;
    py::array_t<float> x(n());
    std::copy(xs.begin(), xs.end(), x.mutable_data());
    info["x"] = x;
    return py::make_tuple(batch(obs), rewards, terminated, truncated, info);
  }

  std::vector<std::string> trajectory_hashes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& e : envs_) out.push_back(e->trajectory_hash());
    return out;
  }
  std::vector<double> episode_returns() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<double> out;
    for (const auto& e : envs_) out.push_back(e->episode_return());
    return out;
  }
  int n() const { return static_cast<int>(envs_.size()); }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

 private:
  std::vector<float> observations() const {  // every env's, row after row (mutex_ held)
    std::vector<float> obs;
    for (const auto& e : envs_) obs.insert(obs.end(), e->env().observation().begin(), e->env().observation().end());
    return obs;
  }
  py::array_t<float> batch(const std::vector<float>& obs) const {
    py::array_t<float> a({n(), obs_dim_});
    std::copy(obs.begin(), obs.end(), a.mutable_data());
    return a;
  }
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<WalkerCore>> envs_;  // each env stays where it was made (it holds its World)
  std::vector<char> ended_;  // the env's last step ended its episode: the next step resets it
  int obs_dim_ = 0, act_dim_ = 0;
  std::unique_ptr<StepPool> pool_;
};

}  // namespace

std::shared_ptr<Body> load_body(const std::string& path, const std::string& config_path) {
  auto b = std::make_shared<Body>();
  b->path = path;
  b->config_path = config_path;
  b->loaded = cli::load_body(path, config_path);
  const env::WalkerEnv probe(b->loaded->model, b->loaded->config.env);
  b->obs_dim = probe.obs_dim();
  b->act_dim = probe.act_dim();
  return b;
}

void add_walker(py::module_& m) {
  py::class_<Body, std::shared_ptr<Body>>(m, "Body", "A morphology compiled with a config (erl2d.load_body).")
      .def_readonly("path", &Body::path)
      .def_property_readonly("config", [](const Body& b) -> py::object {
        return b.config_path.empty() ? py::object(py::none()) : py::object(py::str(b.config_path));
      })
      .def_readonly("obs_dim", &Body::obs_dim)
      .def_readonly("act_dim", &Body::act_dim)
      .def_property_readonly("episode_steps", [](const Body& b) { return b.loaded->config.env.episode_steps; })
      .def_property_readonly("links", [](const Body& b) { return b.loaded->model.links.size(); })
      .def_property_readonly("warnings", [](const Body& b) { return b.loaded->warnings; })
      .def("__repr__", [](const Body& b) {
        return fmt::format("erl2d.Body('{}', obs_dim={}, act_dim={})", b.path, b.obs_dim, b.act_dim);
      });
  m.def("load_body", &load_body, py::arg("path"), py::arg("config") = "",
        "Reads and compiles a morphology (planar MJCF); config: a TOML file's path or '' for the defaults.");

  py::class_<Env>(m, "_Env")
      .def(py::init<std::shared_ptr<Body>, bool>(), py::arg("body"), py::arg("rgb_array") = false)
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action"))
      .def("render", &Env::render)
      .def_property_readonly("obs_dim", &Env::obs_dim)
      .def_property_readonly("act_dim", &Env::act_dim)
      .def_property_readonly("episode_steps", &Env::episode_steps)
      .def_property_readonly("steps", &Env::steps)
      .def_property_readonly("x", &Env::x)
      .def_property_readonly("trajectory_hash", &Env::trajectory_hash)
      .def_property_readonly("episode_return", &Env::episode_return)
      .def_property_readonly("fps", &Env::fps)
      .def_property_readonly("body", &Env::body);

  py::class_<VectorEnv>(m, "_VectorEnv")
      .def(py::init<const std::vector<std::shared_ptr<Body>>&, int>(), py::arg("bodies"), py::arg("threads"))
      .def("reset", &VectorEnv::reset, py::arg("seeds"))
      .def("step", &VectorEnv::step, py::arg("actions"))
      .def_property_readonly("trajectory_hashes", &VectorEnv::trajectory_hashes)
      .def_property_readonly("episode_returns", &VectorEnv::episode_returns)
      .def_property_readonly("num_envs", &VectorEnv::n)
      .def_property_readonly("obs_dim", &VectorEnv::obs_dim)
      .def_property_readonly("act_dim", &VectorEnv::act_dim);
}

}  // namespace erl2d::python
