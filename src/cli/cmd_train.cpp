// erl2d train MORPH --episodes N --seed S [--json] [--out DIR] [--config FILE]:
// PPO on one body, one update per episode; per episode the return, final x and learner hash.
// --out keeps train.csv and the learner as a policy file (cli/train_output.h).
#include <fmt/format.h>

#include <filesystem>
#include <optional>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/train_output.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/json.h"
#include "env/walker_env.h"
#include "exp/episode_runner.h"

namespace erl2d::cli {
namespace {

struct TrainArgs {
  std::string morph;
  std::string config;
  std::string out;
  int episodes = 10;
  std::uint64_t seed = 1;
  bool json = false;
};

int run_train(const TrainArgs& a) {
  auto body = load_body(a.morph, a.config, a.seed);
  require_fixed_body(*body, a.config, a.morph);
  // Individual 0 of "trial" a.seed: the streams a trial's individual 0 would use.
  exp::EpisodeRunner ev(body->model, body->config, a.seed, 0, std::nullopt);
  const env::WalkerEnv& env = ev.env();
  std::optional<TrainOutput> out;
  if (!a.out.empty()) out.emplace(a.out, fmt::format("erl2d train {} --seed {}", a.morph, a.seed));
  if (!a.json)
    fmt::print("{}: {}, {} episodes of {} steps, seed {} (obs {}, act {})\n{:>7} {:>12} {:>10}  {}\n", a.morph,
               body->config.experiment.learner == "ppo" ? "PPO" : body->config.experiment.learner, a.episodes, body->config.env.episode_steps, a.seed, env.obs_dim(), env.act_dim(), "episode", "return",
               "final_x", "learner hash");
  Json json_rows = Json::array();
  for (int e = 0; e < a.episodes; ++e) {
    const exp::EpisodeRecord r = ev.run_episode();
    if (out) out->after_episode(r, *body, ev, a.seed);
    if (a.json) {
      json_rows.push_back({{"episode", r.episode}, {"return", r.episode_return}, {"final_x", json_float(r.final_x)},
                           {"learner_hash", hex64(r.learner_hash)}});
    } else {
      fmt::print("{:>7} {:>12.3f} {:>10.4f}  {}\n", r.episode, r.episode_return, r.final_x, hex64(r.learner_hash));
      std::fflush(stdout);
    }
  }
  if (a.json)
    fmt::print("{}\n", json_text(Json{{"morphology", a.morph}, {"seed", a.seed}, {"obs_dim", env.obs_dim()},
                                       {"act_dim", env.act_dim()}, {"episodes", std::move(json_rows)},
                                       {"final_learner_hash", hex64(ev.learner().hash())}}));
  else if (out)
    fmt::print("wrote {} and {}\n", out->csv_path(), out->policy_path());
  return 0;
}

}  // namespace

Run setup_train(CLI::App& sub) {
  auto a = std::make_shared<TrainArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF), e.g. morphologies/antwalker.xml")->required();
  add_decimal_option(sub, "--episodes", a->episodes, "PPO episodes (one update each)", 1, 1000000);
  add_decimal_option(sub, "--seed", a->seed, "Seed of the controller's initialisation, sampling, minibatches and resets (decimal)");
  sub.add_option("--out", a->out,
                 "Folder for train.csv and policy.bin, the learner so far (both rewritten after every episode)");
  sub.add_flag("--json", a->json, "Print one JSON object with every episode's return, final_x and learner_hash");
  add_config_option(sub, a->config);
  return [a] { return run_train(*a); };
}

}  // namespace erl2d::cli
