// erl2d bench [--steps N] [--repetitions R] [--json]: speed figures as ratios to a baseline
// measured in the same run (these machines are noisy; absolute times are for context only).
#include <fmt/format.h>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "exp/env_benchmark.h"

namespace erl2d::cli {
namespace {

struct BenchArgs {
  std::string morph = "morphologies/antwalker.xml";
  std::string config;
  int steps = 3000;
  int repetitions = 5;
  bool json = false;
};

int run_bench(const BenchArgs& a) {
  auto body = load_body(a.morph, a.config);
  const exp::EnvBenchmark e = exp::benchmark_env(body->model, body->config.env, a.steps, a.repetitions);
  if (a.json) {
    fmt::print("{{\"morphology\": \"{}\", \"steps\": {}, \"repetitions\": {}, \"raw_step_us\": {:.4f}, "
               "\"env_step_us\": {:.4f}, \"env_to_raw_ratio\": {:.4f}, \"ground_contacts\": {}}}\n",
               a.morph, e.steps, e.repetitions, e.raw_step_us, e.env_step_us, e.env_to_raw_ratio, e.ground_contacts);
  } else {
    fmt::print("environment step on {} ({} steps, best of {}, {} ground contacts at the end)\n", a.morph, e.steps,
               e.repetitions, e.ground_contacts);
    fmt::print("  raw b2World::Step   {:8.3f} us\n  WalkerEnv::Step     {:8.3f} us\n  ratio env/raw       {:8.4f}  (target <= 1.15)\n",
               e.raw_step_us, e.env_step_us, e.env_to_raw_ratio);
  }
  return 0;
}

}  // namespace

Run setup_bench(CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("--morphology", a->morph, "Body to measure (default: the baseline AntWalker)");
  sub.add_option("--steps", a->steps, "Steps per timed repetition")->check(CLI::Range(10, 1000000));
  sub.add_option("--repetitions", a->repetitions, "Timed repetitions; the best is reported")->check(CLI::Range(1, 100));
  sub.add_flag("--json", a->json, "Print one JSON object");
  add_config_option(sub, a->config);
  return [a] { return run_bench(*a); };
}

}  // namespace erl2d::cli
