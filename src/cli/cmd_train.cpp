// erl2d train MORPH --episodes N --seed S [--json] [--out DIR] [--config FILE]:
// PPO on one body, one update per episode; per episode the return, final x and learner hash.
#include <fmt/format.h>

#include <filesystem>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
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

std::string csv_row(const exp::EpisodeRecord& r) {
  return fmt::format("{},{},{},{},{},{},{},{},{}\n", r.episode, r.episode_return, r.final_x, hex64(r.learner_hash),
                     r.update.policy_loss, r.update.value_loss, r.update.approx_kl, r.update.clip_fraction,
                     r.update.entropy);
}

int run_train(const TrainArgs& a) {
  auto body = load_body(a.morph, a.config, a.seed);
  // Individual 0 of "trial" a.seed: the streams a trial's individual 0 would use.
  exp::EpisodeRunner ev(body->model, body->config, a.seed, 0, std::nullopt);
  const env::WalkerEnv& env = ev.env();
  std::string csv = "episode,return,final_x,learner_hash,policy_loss,value_loss,approx_kl,clip_fraction,entropy\n";
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) throw RuntimeError(fmt::format("{}: cannot create output folder: {}", a.out, ec.message()));
  }
  const std::string csv_path = (std::filesystem::path(a.out) / "train.csv").string();
  if (!a.json)
    fmt::print("{}: PPO, {} episodes of {} steps, seed {} (obs {}, act {})\n{:>7} {:>12} {:>10}  {}\n", a.morph,
               a.episodes, body->config.env.episode_steps, a.seed, env.obs_dim(), env.act_dim(), "episode", "return",
               "final_x", "learner hash");
  Json json_rows = Json::array();
  for (int e = 0; e < a.episodes; ++e) {
    const exp::EpisodeRecord r = ev.run_episode();
    csv += csv_row(r);
    if (!a.out.empty()) write_file_atomically(csv_path, csv);  // after every episode: a crash loses at most one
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
  else if (!a.out.empty())
    fmt::print("wrote {}\n", csv_path);
  return 0;
}

}  // namespace

Run setup_train(CLI::App& sub) {
  auto a = std::make_shared<TrainArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF), e.g. morphologies/antwalker.xml")->required();
  add_decimal_option(sub, "--episodes", a->episodes, "PPO episodes (one update each)", 1, 1000000);
  add_decimal_option(sub, "--seed", a->seed, "Seed of the controller's initialisation, sampling, minibatches and resets (decimal)");
  sub.add_option("--out", a->out, "Folder for train.csv (rewritten after every episode)");
  sub.add_flag("--json", a->json, "Print one JSON object with every episode's return, final_x and learner_hash");
  add_config_option(sub, a->config);
  return [a] { return run_train(*a); };
}

}  // namespace erl2d::cli
