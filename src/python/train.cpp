#include "python/train.h"

#include <fmt/format.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>

#include "cli/body_loading.h"
#include "cli/train_output.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json.h"
#include "env/walker_env.h"
#include "exp/episode_runner.h"

namespace py = pybind11;

namespace erl2d::python {

// `erl2d train MORPH --episodes N --seed S --json [--config FILE]`'s JSON text. Ctrl-C between
// episodes raises KeyboardInterrupt.
std::string train_json(const std::string& morph, int episodes, std::uint64_t seed, const std::string& config,
                       const std::string& out_dir) {
  if (episodes < 1 || episodes > 1000000) throw InputError("--episodes: must be in 1..1000000");
  std::unique_ptr<cli::LoadedBody> body;
  std::unique_ptr<exp::EpisodeRunner> ev;
  {
    py::gil_scoped_release release;
    body = cli::load_body(morph, config, seed);  // the seed keys a rough terrain, as erl2d train's
    cli::require_fixed_body(*body, config, morph);
    ev = std::make_unique<exp::EpisodeRunner>(body->model, body->config, seed, 0, std::nullopt);
  }
  std::optional<cli::TrainOutput> out;
  if (!out_dir.empty()) out.emplace(out_dir, fmt::format("erl2d.train('{}', seed={})", morph, seed));
  Json rows = Json::array();
  for (int e = 0; e < episodes; ++e) {
    exp::EpisodeRecord r;
    {
      py::gil_scoped_release release;
      r = ev->run_episode();
      if (out) out->after_episode(r, *body, *ev, seed);
    }
    rows.push_back({{"episode", r.episode}, {"return", r.episode_return}, {"final_x", json_float(r.final_x)},
                    {"learner_hash", hex64(r.learner_hash)}});
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return json_text(Json{{"morphology", morph}, {"seed", seed}, {"obs_dim", ev->env().obs_dim()},
                        {"act_dim", ev->env().act_dim()}, {"episodes", std::move(rows)},
                        {"final_learner_hash", hex64(ev->learner().hash())}});
}

}  // namespace erl2d::python
