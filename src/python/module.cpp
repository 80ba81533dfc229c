// The erl2d Python module's native part, `erl2d._erl2d` (the package erl2d, src/python/erl2d/,
// wraps it): bodies, the walker environment stepped from Python, simulate and train as the CLI
// computes them, run and resume through the library (python/run.h), the command line in-process
// (python3 -m erl2d) and the run folder's tables read exactly. Every computation is erl2d's own library code, built with the
// project's flags; errors arrive as erl2d.InputError (a ValueError) and erl2d.RuntimeError with
// the message the CLI prints after "erl2d: error: ".
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cli/body_loading.h"
#include "cli/entry.h"
#include "core/build_info.h"
#include "core/build_stamp.h"
#include "core/error.h"
#include "core/fp_env.h"
#include "core/hash.h"
#include "core/json.h"
#include "core/libm_interpose.h"
#include "core/rng.h"
#include "env/walker_env.h"
#include "exp/scripted_run.h"
#include "exp/stop_signal.h"
#include "python/course.h"
#include "python/libm_route.h"
#include "python/policy.h"
#include "python/run.h"
#include "python/serve.h"
#include "python/train.h"
#include "python/walker.h"
#include "runfolder/table_file.h"
#include "runfolder/trial_files.h"
#include "runfolder/episode_row.h"
#include "runfolder/generation_row.h"

namespace py = pybind11;

namespace erl2d::python {
namespace {


// The actions `erl2d simulate --actions random --seed S` applies, steps x act_dim.
py::array_t<float> random_actions(std::uint64_t seed, int steps, int act_dim) {
  if (steps < 0 || act_dim < 0) throw InputError("random_actions: steps and act_dim must be >= 0");
  py::array_t<float> out({steps, act_dim});
  float* p = out.mutable_data();
  Stream rng(seed, Purpose::kSimActions);
  for (int t = 0; t < steps; ++t)
    for (int m = 0; m < act_dim; ++m) *p++ = static_cast<float>(rng.uniform(-1.0, 1.0));
  return out;
}

// The C++ side of the bit-equality test: the same actions stepped by a plain C++ loop on a fresh
// environment, no Python in between. Returns (observations incl. the first, rewards, hash).
py::tuple reference_rollout(const std::shared_ptr<Body>& body, std::uint64_t seed,
                            const py::array_t<float, py::array::c_style | py::array::forcecast>& actions) {
  if (actions.ndim() != 2 || actions.shape(1) != body->act_dim)
    throw InputError(fmt::format("reference_rollout: actions must be steps x {}", body->act_dim));
  const int steps = static_cast<int>(actions.shape(0));
  env::WalkerEnv env(body->loaded->model, body->loaded->config.env);
  py::array_t<float> obs({steps + 1, env.obs_dim()});
  py::array_t<float> rewards(steps);
  Hasher h;
  {
    py::gil_scoped_release release;
    Stream rng(seed, Purpose::kEnvReset, {0});
    float* o = obs.mutable_data();
    const auto first = env.Reset(rng);
    o = std::copy(first.begin(), first.end(), o);
    const int nl = static_cast<int>(env.model().links.size());
    for (int t = 0; t < steps; ++t) {
      const env::StepResult s =
          env.Step(std::span<const float>(actions.data() + std::size_t(t) * env.act_dim(), env.act_dim()));
      rewards.mutable_data()[t] = s.reward;
      h.f32(s.reward);
      for (int l = 0; l < nl; ++l) {
        const sim::LinkState ls = env.world().link_state(l);
        for (float v : {ls.x, ls.y, ls.angle, ls.vx, ls.vy, ls.omega}) h.f32(v);
      }
      o = std::copy(env.observation().begin(), env.observation().end(), o);
    }
  }
  return py::make_tuple(obs, rewards, hex64(h.value()));
}

// `erl2d simulate MORPH --steps N --actions A --seed S --json [--config FILE]`'s JSON text.
std::string simulate_json(const std::string& morph, int steps, const std::string& actions, std::uint64_t seed,
                          const std::string& config) {
  const exp::ScriptedActions kind = exp::parse_scripted_actions(actions);
  if (steps < 0 || steps > 10000000) throw InputError("--steps: must be in 1..10000000 (0: env.episode_steps)");
  py::gil_scoped_release release;
  auto body = cli::load_body(morph, config, seed);  // the seed keys a rough terrain, as the CLI's
  env::WalkerEnv env(body->model, body->config.env);
  const int n = steps > 0 ? steps : body->config.env.episode_steps;
  const exp::ScriptedResult r = exp::run_scripted(env, kind, seed, n);
  const Json out = {{"final_x", json_float(r.final_x)}, {"return", r.total_return}, {"steps", r.steps},
                    {"hash", hex64(r.hash)}, {"actions", actions}, {"seed", seed}};
  return json_text(out);
}

std::vector<const char*> argv_of(const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  argv.push_back("erl2d");
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  return argv;
}

// `python3 -m erl2d ARGS...`: main()'s behaviour, exit code returned.
int main_command(const std::vector<std::string>& args) {
  const std::vector<const char*> argv = argv_of(args);
  int code = 0;
  {
    py::gil_scoped_release release;
    code = cli::main_entry(static_cast<int>(args.size() + 1), argv.data());
    std::fflush(stdout);
    std::fflush(stderr);
  }
  exp::uninstall_stop_signal_handlers();
  return code;
}

// The trial folders DIR stands for, as (trial, folder): itself when it is one (runfolder's
// is_trial_folder), else its trial_KK folders that are; InputError when there is none.
std::vector<std::pair<int, std::string>> trial_folders(const std::string& dir) {
  std::vector<std::pair<int, std::string>> out;
  if (runfolder::is_trial_folder(dir)) {
    out.emplace_back(runfolder::trial_index_of_folder(dir).value_or(0), dir);
    return out;
  }
  for (const std::string& t : runfolder::trial_folders_in(dir))
    if (runfolder::is_trial_folder(t))
      out.emplace_back(runfolder::trial_index_of_folder(t).value_or(0), t);
  if (out.empty())
    throw InputError(fmt::format("{}: not a trial folder (no {}), nor a run folder with trial_KK/ folders", dir,
                                 runfolder::kManifestFile));
  return out;
}

// One results table, column by column, exactly as erl2d reads it: floats with their own bits
// (float32 columns as float32), hashes as their 16 hex digits, ids as integers.
template <class Row>
py::list read_table(const std::string& file) {
  using Cells = std::variant<std::vector<float>, std::vector<double>, std::vector<std::int64_t>,
                             std::vector<std::uint64_t>, std::vector<std::string>>;
  std::vector<std::pair<std::string, Cells>> columns;
  std::vector<runfolder::ParsedTable<Row>> holder;
  {
    py::gil_scoped_release release;
    holder.push_back(runfolder::read_table<Row>(file));
  }
  const auto& rows = holder.front().rows;
  Row proto{};
  runfolder::visit_columns(proto, [&](const runfolder::Column& c, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, float>) columns.emplace_back(c.name, std::vector<float>{});
    else if constexpr (std::is_same_v<T, double>) columns.emplace_back(c.name, std::vector<double>{});
    else if constexpr (std::is_same_v<T, std::string>) columns.emplace_back(c.name, std::vector<std::string>{});
    else if constexpr (std::is_same_v<T, std::uint64_t>) {
      // Ids as int64, as `parent` (-1: none) is: one integer type for every id column.
      if (c.format == runfolder::CellFormat::kHex64) columns.emplace_back(c.name, std::vector<std::string>{});
      else columns.emplace_back(c.name, std::vector<std::int64_t>{});
    } else columns.emplace_back(c.name, std::vector<std::int64_t>{});
  });
  for (Row r : rows) {
    std::size_t i = 0;
    runfolder::visit_columns(r, [&](const runfolder::Column& c, const auto& v) {
      using T = std::decay_t<decltype(v)>;
      Cells& cells = columns[i++].second;
      if constexpr (std::is_same_v<T, float>) std::get<std::vector<float>>(cells).push_back(v);
      else if constexpr (std::is_same_v<T, double>) std::get<std::vector<double>>(cells).push_back(v);
      else if constexpr (std::is_same_v<T, std::string>) std::get<std::vector<std::string>>(cells).push_back(v);
      else if constexpr (std::is_same_v<T, std::uint64_t>) {
        if (c.format == runfolder::CellFormat::kHex64) std::get<std::vector<std::string>>(cells).push_back(hex64(v));
        else std::get<std::vector<std::int64_t>>(cells).push_back(static_cast<std::int64_t>(v));
      } else std::get<std::vector<std::int64_t>>(cells).push_back(static_cast<std::int64_t>(v));
    });
  }
  py::list out;
  for (auto& [name, cells] : columns) {
    py::object values = std::visit(
        [](auto& vec) -> py::object {
          using V = typename std::decay_t<decltype(vec)>::value_type;
          if constexpr (std::is_same_v<V, std::string>) return py::cast(vec);
          else return py::array_t<V>(static_cast<py::ssize_t>(vec.size()), vec.data());
        },
        cells);
    out.append(py::make_tuple(name, values));
  }
  return out;
}

}  // namespace
}  // namespace erl2d::python

PYBIND11_MODULE(_erl2d, m) {
  using namespace erl2d;
  using namespace erl2d::python;
  m.doc() = "erl2d's native part; use the package erl2d (docs/python.md).";

  // Box2D's libm imports to SLEEF before anything simulates (python/libm_route.h).
  route_box2d_libm_imports();

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<RuntimeError> runtime_error(m, "RuntimeError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const RuntimeError& e) {
      PyErr_SetString(runtime_error.ptr(), e.what());
    }
  });

  m.attr("__version__") = build::kVersion;
  m.attr("build") = py::dict(py::arg("version") = build::kVersion, py::arg("commit") = build::source_stamp(),
                             py::arg("compiler") = build::kCompiler, py::arg("flags") = build::kFlags,
                             py::arg("build_type") = build::kBuildType);

  add_walker(m);  // Body, load_body, _Env, _VectorEnv (python/walker.h)

  m.def("random_actions", &random_actions, py::arg("seed"), py::arg("steps"), py::arg("act_dim"));
  m.def("_reference_rollout", &reference_rollout, py::arg("body"), py::arg("seed"), py::arg("actions"));
  m.def("_simulate_json", &simulate_json, py::arg("morphology"), py::arg("steps"), py::arg("actions"),
        py::arg("seed"), py::arg("config"));
  m.def("_train_json", &train_json, py::arg("morphology"), py::arg("episodes"), py::arg("seed"), py::arg("config"),
        py::arg("out"));
  add_run(m);  // erl2d.run and erl2d.resume, through the library's run (python/run.h)
  m.def("_main", &main_command, py::arg("args"));
  m.def("_trial_folders", &trial_folders, py::arg("dir"));
  m.def("_read_generations", &read_table<runfolder::GenerationRow>, py::arg("file"));
  m.def("_read_episodes", &read_table<runfolder::EpisodeRow>, py::arg("file"));
  add_course(m);  // the course's Python track (python/course.h)
  add_serve(m);   // erl2d.serve (python/serve.h)
  add_policy(m);  // erl2d.Policy (python/policy.h)
  // The checkout this build was made from: erl2d.data_dir()'s last resort, for a build tree.
  m.attr("_source_dir") = ERL2D_SOURCE_DIR;
  m.def("_libm_routed_calls", &det::routed_libm_calls,
        "Box2D's libm calls routed to SLEEF on this thread (python/libm_route.h).");
}
