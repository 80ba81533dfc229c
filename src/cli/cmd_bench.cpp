// erl2d bench [all|env|ppo] [--json]: speed figures as ratios to baselines measured in the same
// run (these machines are noisy; absolute times are for context only):
//   env  WalkerEnv::Step against raw b2World::Step on the same world
//   ppo  the PPO learner's rollout inference and update against the PyTorch anchor
#include <fmt/format.h>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/torch_anchor.h"
#include "core/json_text.h"
#include "env/walker_env.h"
#include "exp/env_benchmark.h"
#include "exp/ppo_benchmark.h"

namespace erl2d::cli {
namespace {

struct BenchArgs {
  std::string what = "all";
  std::string morph = "morphologies/antwalker.xml";
  std::string config;
  std::string anchor = default_anchor_path();
  int steps = 3000;
  int repetitions = 5;
  bool no_torch = false;
  bool json = false;
};

// Collects "key": value pairs for --json and aligned lines for people.
struct Report {
  std::string json, text;
  void num(const char* key, double v, const char* unit, int decimals = 4) {
    json += fmt::format("{}\"{}\": {:.{}f}", json.empty() ? "" : ", ", key, v, decimals);
    text += fmt::format("  {:<26} {:>14.{}f} {}\n", key, v, decimals, unit);
  }
  void str(const char* key, const std::string& v) {
    json += fmt::format("{}\"{}\": {}", json.empty() ? "" : ", ", key, json_string(v));
    text += fmt::format("  {:<26} {:>14}\n", key, v);
  }
};

int run_bench(const BenchArgs& a) {
  auto body = load_body(a.morph, a.config);
  Report r;
  r.str("morphology", a.morph);
  if (a.what == "all" || a.what == "env") {
    const exp::EnvBenchmark e = exp::benchmark_env(body->model, body->config.env, a.steps, a.repetitions);
    r.num("raw_step_us", e.raw_step_us, "us  b2World::Step, same world, same actions");
    r.num("env_step_us", e.env_step_us, "us  WalkerEnv::Step");
    r.num("env_to_raw_ratio", e.env_to_raw_ratio, "    target <= 1.15");
  }
  if (a.what == "all" || a.what == "ppo") {
    const env::WalkerEnv env(body->model, body->config.env);
    const rl::PpoParams& p = body->config.ppo;
    const exp::PpoBenchmark b = exp::benchmark_ppo(env.obs_dim(), env.act_dim(), a.steps, p, a.repetitions);
    r.num("obs_dim", b.obs_dim, "", 0);
    r.num("act_dim", b.act_dim, "", 0);
    r.num("update_samples_per_s", b.update_samples_per_s, "sample-gradients/s (fwd, bwd, clip, Adam)", 0);
    r.num("update_s_per_episode", b.update_s_per_episode, "s  per 3000-step episode update");
    r.num("infer_steps_per_s", b.infer_steps_per_s, "rollout steps/s (normalise, act, value, record)", 0);
    if (!a.no_torch) {
      std::string why;
      const auto t = run_torch_anchor(a.anchor, b.obs_dim, b.act_dim, p.hidden.front(), a.steps, p.epochs,
                                      p.minibatch, why);
      if (t) {
        r.str("torch_version", t->torch_version);
        r.num("torch_update_samples_per_s", t->update_samples_per_s, "", 0);
        r.num("torch_infer_steps_per_s", t->infer_steps_per_s, "", 0);
        r.num("torch_update_ratio", b.update_samples_per_s / t->update_samples_per_s, "    target >= 10", 2);
        r.num("torch_infer_ratio", b.infer_steps_per_s / t->infer_steps_per_s, "    target >= 20", 2);
      } else {
        r.str("torch_skipped", why);
      }
    }
  }
  if (a.json) fmt::print("{{{}}}\n", r.json);
  else fmt::print("erl2d bench {} (one thread; best of {} repetitions)\n{}", a.what, a.repetitions, r.text);
  return 0;
}

}  // namespace

Run setup_bench(CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("what", a->what, "all (default), env or ppo")->check(CLI::IsMember({"all", "env", "ppo"}));
  sub.add_option("--morphology", a->morph, "Body to measure (default: the baseline AntWalker)");
  add_decimal_option(sub, "--steps", a->steps, "Steps per timed repetition (an episode)", 100, 1000000);
  add_decimal_option(sub, "--repetitions", a->repetitions, "Timed repetitions; the best is reported", 1, 100);
  sub.add_option("--anchor", a->anchor, "The PyTorch anchor script (default: ../shared/anchors/torch_ppo_anchor.py)");
  sub.add_flag("--no-torch", a->no_torch, "Do not run the PyTorch anchor");
  sub.add_flag("--json", a->json, "Print one JSON object");
  add_config_option(sub, a->config);
  return [a] { return run_bench(*a); };
}

}  // namespace erl2d::cli
