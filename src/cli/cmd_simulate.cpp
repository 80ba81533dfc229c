// erl2d simulate MORPH --steps N --actions zero|random|sine --seed S [--json] [--config FILE]
#include <fmt/format.h>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json.h"
#include "env/walker_env.h"
#include "exp/scripted_run.h"

namespace erl2d::cli {
namespace {

struct SimulateArgs {
  std::string morph;
  std::string config;
  int steps = 0;  // 0 = env.episode_steps
  std::string actions = "random";
  std::uint64_t seed = 1;
  bool json = false;
};

int run_simulate(const SimulateArgs& a) {
  auto body = load_body(a.morph, a.config, a.seed);
  env::WalkerEnv env(body->model, body->config.env);
  const int steps = a.steps > 0 ? a.steps : body->config.env.episode_steps;
  const exp::ScriptedResult r = exp::run_scripted(env, exp::parse_scripted_actions(a.actions), a.seed, steps);
  if (a.json) {
    // Numbers are the shortest decimal text that reads back to the same bits (final_x as a float).
    Json out = {{"final_x", json_float(r.final_x)}, {"return", r.total_return}, {"steps", r.steps},
                {"hash", hex64(r.hash)}, {"actions", a.actions}, {"seed", a.seed}};
    // Only with a terminating health rule, so that every other output keeps its text.
    if (body->config.env.terminate_when_unhealthy) out["terminated"] = r.terminated;
    fmt::print("{}\n", json_text(out));
  } else {
    fmt::print("{}: {} steps of {} actions, seed {}{}\n", a.morph, r.steps, a.actions, a.seed,
               r.terminated ? fmt::format(" (the health rule ended the episode after step {})", r.steps) : "");
    fmt::print("  final x   {:.4f} m\n  return    {:.4f}\n  hash      {}\n", r.final_x, r.total_return, hex64(r.hash));
  }
  return 0;
}

}  // namespace

Run setup_simulate(CLI::App& sub) {
  auto a = std::make_shared<SimulateArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF), e.g. morphologies/antwalker.xml")->required();
  add_decimal_option(sub, "--steps", a->steps, "Physics steps (default: env.episode_steps, 3000)", 1, 10000000);
  sub.add_option("--actions", a->actions, "Scripted actions: zero, random (U(-1,1) each step) or sine (a gait)")
      ->check(CLI::IsMember({"zero", "random", "sine"}));
  add_decimal_option(sub, "--seed", a->seed, "Seed of the reset noise and random actions (decimal)");
  sub.add_flag("--json", a->json, "Print one JSON object: final_x, return, steps, hash");
  add_config_option(sub, a->config);
  return [a] { return run_simulate(*a); };
}

}  // namespace erl2d::cli
