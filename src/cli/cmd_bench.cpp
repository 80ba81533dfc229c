// erl2d bench [all|env|ppo] [--json]: speed figures as ratios to baselines measured in the same
// run (these machines are noisy; absolute times are for context only):
//   env  WalkerEnv::Step against raw b2World::Step on the same world
//   ppo  the PPO learner's rollout inference and update against the PyTorch anchor
//   es   the OpenAI-ES learner's rollout inference and update against its PyTorch anchor
//   e2e  a shortened thesis-erl trial on 1 and 2 threads, and the size of a thesis snapshot
//   mpi  (under `mpirun -n N`, not part of all) evaluation throughput on 1..N-1 worker ranks
//        against rank 0's own threads evaluating the same tasks
#include <fmt/format.h>

#include <cmath>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/evaluation_backend.h"
#include "cli/torch_anchor.h"
#include "core/json.h"
#include "env/walker_env.h"
#include "core/error.h"
#include "exp/env_benchmark.h"
#include "exp/evaluation.h"
#include "exp/es_benchmark.h"
#include "exp/ppo_benchmark.h"
#include "exp/seed_list.h"
#include "exp/train_episode.h"
#include "exp/trial.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "io/trial_snapshot.h"
#include "nn/isa.h"
#include "rl/ppo_learner.h"
#include "runfolder/trial_files.h"

namespace erl2d::cli {
namespace {

struct BenchArgs {
  std::string what = "all";
  std::string morph = "morphologies/antwalker.xml";
  std::string config;
  std::string anchor = default_anchor_path();
  std::string es_anchor = default_es_anchor_path();
  int steps = 3000;
  int repetitions = 5;
  int e2e_generations = 1;
  bool no_torch = false;
  bool json = false;
  int threads = 1;  // mpi: evaluation threads of each rank
  int tasks = 0;    // mpi: tasks per timed batch (0: 4 per worker thread of all the workers)
};

// Collects "key": value pairs for --json and aligned lines for people.
struct Report {
  Json json = Json::object();
  std::string text;
  void num(const char* key, double v, const char* unit, int decimals = 4) {
    // Rounded as printed for people; a count (no decimals) is a JSON integer, not 24.0.
    if (decimals == 0 && std::isfinite(v))
      json[key] = static_cast<std::int64_t>(std::llround(v));
    else
      json[key] = std::stod(fmt::format("{:.{}f}", v, decimals));
    text += fmt::format("  {:<26} {:>14.{}f} {}\n", key, v, decimals, unit);
  }
  void str(const char* key, const std::string& v) {
    json[key] = v;
    text += fmt::format("  {:<26} {:>14}\n", key, v);
  }
};

// The learner hashes of a batch's results: what must not change with the ranks.
std::vector<std::uint64_t> result_hashes(const std::vector<exp::EvaluationResult>& results) {
  std::vector<std::uint64_t> h;
  for (const exp::EvaluationResult& e : results)
    for (const exp::EpisodeRecord& r : e.episodes) h.push_back(r.learner_hash);
  return h;
}

// bench mpi: one batch of fresh one-episode evaluations, timed on rank 0's threads and then on
// worker ranks 1..k for every k; the results must be the same bits every time.
int run_bench_mpi(const BenchArgs& a) {
  EvaluationBackend backend(MpiOptions{.enabled = true}, a.threads);
  if (backend.worker()) return backend.serve();
  auto body = load_body(a.morph, a.config);
  exp::Config c = body->config;
  c.env.episode_steps = a.steps;
  const int workers = backend.workers();
  const int all_threads = backend.threads();
  std::vector<exp::EvaluationTask> tasks(static_cast<std::size_t>(a.tasks > 0 ? a.tasks : 4 * all_threads));
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    tasks[i].trial_seed = 1;
    tasks[i].individual = i;
    tasks[i].morphology = body->morphology;
    tasks[i].episodes = 1;
  }
  auto timed = [&](exp::EvaluationDispatcher& d, std::vector<std::uint64_t>& hashes) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = d.evaluate_all(tasks, c, {}, nullptr);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    hashes = result_hashes(results);
    return static_cast<double>(tasks.size()) / s;
  };
  Report r;
  r.str("morphology", a.morph);
  r.num("tasks", static_cast<double>(tasks.size()), "one-episode evaluations per batch", 0);
  r.num("episode_steps", a.steps, "", 0);
  r.num("threads_per_rank", a.threads, "", 0);
  std::vector<std::uint64_t> baseline_hashes, hashes;
  double baseline = 0;
  {
    exp::ThreadDispatcher local(a.threads);
    baseline = timed(local, baseline_hashes);
  }
  r.num("rank0_threads_tasks_per_s", baseline, "tasks/s on rank 0's own threads (the baseline)", 2);
  bool identical = true;
  double one = 0;
  for (int k = 1; k <= workers; ++k) {
    backend.use_workers(k);
    const double rate = timed(backend.dispatcher(), hashes);
    identical = identical && hashes == baseline_hashes;
    if (k == 1) one = rate;
    r.num(fmt::format("workers_{}_tasks_per_s", k).c_str(), rate, "tasks/s", 2);
    r.num(fmt::format("workers_{}_vs_rank0", k).c_str(), rate / baseline, "    ratio to the baseline", 3);
    r.num(fmt::format("workers_{}_scaling", k).c_str(), rate / one, "    ratio to 1 worker rank", 3);
  }
  r.str("results_identical", identical ? "yes" : "NO");
  if (a.json) fmt::print("{}\n", json_text(r.json));
  else fmt::print("erl2d bench mpi ({} worker rank(s) x {} thread(s), {}; one batch per rank count)\n{}", workers,
                  a.threads, backend.describe(), r.text);
  if (!identical) throw RuntimeError("bench mpi: the results differ between rank counts (a determinism bug)");
  return 0;
}

int run_bench(const BenchArgs& a) {
  if (a.what == "mpi") return run_bench_mpi(a);
  auto body = load_body(a.morph, a.config);
  Report r;
  r.str("morphology", a.morph);
  r.str("isa", nn::isa_name(nn::active_isa()));  // the vector path in use (nn/isa.h, ERL2D_ISA)
  if (a.what == "all" || a.what == "env") {
    const exp::EnvBenchmark e = exp::benchmark_env(body->model, body->config.env, a.steps, a.repetitions);
    r.num("raw_step_us", e.raw_step_us, "us  b2World::Step, same world, same actions");
    r.num("env_step_us", e.env_step_us, "us  WalkerEnv::Step");
    r.num("env_to_raw_ratio", e.env_to_raw_ratio, "    target <= 1.15");
  }
  if (a.what == "all" || a.what == "ppo") {
    const env::WalkerEnv env(body->model, body->config.env);
    const rl::PpoParams& p = body->config.ppo;
    // Every vector path this machine runs, side by side; the unsuffixed figures are the path in use.
    const auto paths = exp::benchmark_ppo_paths(env.obs_dim(), env.act_dim(), a.steps, p, a.repetitions);
    const std::string isa = nn::isa_name(nn::active_isa());
    exp::PpoBenchmark b = paths.front().b;
    for (const auto& q : paths)
      if (q.isa == isa) b = q.b;
    r.num("obs_dim", b.obs_dim, "", 0);
    r.num("act_dim", b.act_dim, "", 0);
    r.num("update_samples_per_s", b.update_samples_per_s, "sample-gradients/s (fwd, bwd, clip, Adam)", 0);
    r.num("update_s_per_episode", b.update_s_per_episode, "s  per 3000-step episode update");
    r.num("infer_steps_per_s", b.infer_steps_per_s, "rollout steps/s (normalise, act, value, record)", 0);
    for (const auto& q : paths) {
      r.num(("update_samples_per_s_" + q.isa).c_str(), q.b.update_samples_per_s, "the same, that path", 0);
      r.num(("infer_steps_per_s_" + q.isa).c_str(), q.b.infer_steps_per_s, "the same, that path", 0);
    }
    if (!a.no_torch) {
      std::string why;
      const auto t = run_torch_anchor(a.anchor, b.obs_dim, b.act_dim, p.hidden.front(), a.steps, p.epochs,
                                      p.minibatch, why);
      if (t) {
        r.str("torch_version", t->torch_version);
        r.num("torch_update_samples_per_s", t->update_samples_per_s, "", 0);
        r.num("torch_infer_steps_per_s", t->infer_steps_per_s, "", 0);
        r.num("torch_update_ratio", b.update_samples_per_s / t->update_samples_per_s, "    target >= 25", 2);
        r.num("torch_infer_ratio", b.infer_steps_per_s / t->infer_steps_per_s, "    target >= 40", 2);
      } else {
        r.str("torch_skipped", why);
      }
    }
  }
  if (a.what == "all" || a.what == "es") {
    const env::WalkerEnv env(body->model, body->config.env);
    const rl::EsParams& p = body->config.es;
    const exp::EsBenchmark b = exp::benchmark_es(env.obs_dim(), env.act_dim(), p, a.repetitions);
    r.num("es_parameters", b.parameters, "weights of the ES policy", 0);
    r.num("es_updates_per_s", b.updates_per_s, fmt::format("ES updates/s ({} pairs: noise, ranks, sum, Adam)", p.pairs).c_str(), 1);
    r.num("es_infer_steps_per_s", b.infer_steps_per_s, "rollout steps/s (normalise, forward)", 0);
    if (!a.no_torch) {
      std::string why;
      const auto t = run_torch_es_anchor(a.es_anchor, b.obs_dim, b.act_dim, p.hidden.front(), p.pairs, why);
      if (t) {
        r.str("torch_es_version", t->torch_version);
        r.num("torch_es_updates_per_s", t->updates_per_s, "", 1);
        r.num("torch_es_infer_steps_per_s", t->infer_steps_per_s, "", 0);
        r.num("torch_es_update_ratio", b.updates_per_s / t->updates_per_s, "", 2);
        r.num("torch_es_infer_ratio", b.infer_steps_per_s / t->infer_steps_per_s, "", 2);
      } else {
        r.str("torch_es_skipped", why);
      }
    }
  }
  if (a.what == "all" || a.what == "e2e") {
    // A shortened thesis-erl trial (the thesis sizes, fewer generations) on 1 and 2 threads.
    namespace fs = std::filesystem;
    exp::Config c = body->config;
    c.experiment.morphology = fs::absolute(a.morph).string();
    c.experiment.base_dir.clear();
    const int full_generations = c.experiment.generations;  // the snapshot below is of a finished trial
    c.experiment.generations = a.e2e_generations;
    const fs::path tmp = fs::temp_directory_path() / fmt::format("erl2d_bench_{}", ::getpid());
    double seconds[2] = {0, 0};
    for (int threads : {1, 2}) {
      fs::remove_all(tmp);
      exp::ThreadDispatcher d(threads);
      const auto t0 = std::chrono::steady_clock::now();
      exp::run_trial(c, 0, 1, (tmp / runfolder::trial_folder_name(0)).string(), d, nullptr);
      seconds[threads - 1] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    fs::remove_all(tmp);
    const double steps = static_cast<double>(c.experiment.generations) * c.experiment.population *
                         c.experiment.episodes_per_generation * c.env.episode_steps;
    r.num("end_to_end_steps_per_s", steps / seconds[0], "simulated steps/s incl. learning, 1 thread", 0);
    r.num("end_to_end_steps_per_s_2", steps / seconds[1], "the same on 2 threads", 0);
    r.num("thread_scaling_2", seconds[0] / seconds[1], "    target >= 1.85", 3);
    // The largest snapshot of a thesis population: every individual with a trained-size learner.
    const env::WalkerEnv env(body->model, c.env);
    io::TrialSnapshot snap;
    snap.config_toml = exp::to_toml(c);
    snap.config_hash = exp::config_hash(c);
    for (int i = 0; i < c.experiment.population; ++i) {
      evo::Individual ind;
      ind.id = static_cast<std::uint64_t>(i);
      ind.morphology = body->morphology;
      snap.population.push_back(ind);
      rl::PpoLearner l(env.obs_dim(), env.act_dim(), 1, c.ppo, exp::learner_seeds(1, {ind.id}));
      snap.learners.push_back({ind.id, 0, l.state()});
    }
    // The results of a finished trial, rows like real ones: 500 in generations.csv, 5000 in
    // episodes.csv.
    for (int g = 0; g < full_generations; ++g)
      for (int i = 0; i < c.experiment.population; ++i) {
        const auto id = static_cast<std::uint64_t>(100 + i);
        snap.generation_rows.push_back({g, id, 50 + i, g % 7, 13, 8, 169.21234f + g, 10800.123456789012 + g,
                                        runfolder::morphology_file(id), 0x5ea71189a61a917cull, 0x6cf07233544b4f1bull});
        for (int e = 0; e < c.experiment.episodes_per_generation; ++e)
          snap.episode_rows.push_back({g, id, static_cast<std::uint64_t>(10 * g + e), 169.21234f + e,
                                       10800.123456789012 + e, 0x6cf07233544b4f1bull});
      }
    r.num("snapshot_bytes", static_cast<double>(io::encode_snapshot(snap).size()),
          "bytes: population with every learner and a finished trial's result rows (target <= 2 MiB)", 0);
    // Writing it as a trial does: encode, temporary file, fsync, renames, folder fsyncs.
    fs::create_directories(tmp);
    double write_s = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      io::save_snapshot(tmp.string(), snap);
      write_s = std::min(write_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    fs::remove_all(tmp);
    r.num("snapshot_write_ms", write_s * 1e3, "ms to save it crash-safely (best of 3)", 2);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  r.num("peak_rss_mib", static_cast<double>(usage.ru_maxrss) / 1024.0, "MiB, this whole bench process", 1);
  if (a.json) fmt::print("{}\n", json_text(r.json));
  else fmt::print("erl2d bench {} (env, ppo: one thread, best of {} repetitions; e2e: one trial per thread count)\n{}", a.what, a.repetitions, r.text);
  return 0;
}

}  // namespace

Run setup_bench(CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("what", a->what, "all (default), env, ppo, es, e2e, or mpi (under `mpirun -n N`: 1..N-1 worker ranks)")
      ->check(CLI::IsMember({"all", "env", "ppo", "es", "e2e", "mpi"}));
  add_decimal_option(sub, "--threads", a->threads, "mpi: evaluation threads of each rank", 1, 1024);
  add_decimal_option(sub, "--tasks", a->tasks,
                     "mpi: one-episode evaluations per timed batch (default 4 per worker thread)", 0, 100000);
  add_decimal_option(sub, "--e2e-generations", a->e2e_generations,
                     "Generations of the shortened thesis-erl trial timed by e2e (thesis sizes otherwise)", 1, 50);
  sub.add_option("--morphology", a->morph, "Body to measure (default: the baseline AntWalker)");
  add_decimal_option(sub, "--steps", a->steps, "Steps per timed repetition (an episode)", 100, 1000000);
  add_decimal_option(sub, "--repetitions", a->repetitions, "Timed repetitions; the best is reported", 1, 100);
  sub.add_option("--anchor", a->anchor, "The PyTorch anchor script (default: $ERL2D_TORCH_ANCHOR, else ../shared/anchors/torch_ppo_anchor.py beside the checkout)");
  sub.add_option("--es-anchor", a->es_anchor, "The PyTorch OpenAI-ES anchor script (default: $ERL2D_TORCH_ES_ANCHOR, else tools/anchors/torch_es_anchor.py of the checkout)");
  sub.add_flag("--no-torch", a->no_torch, "Do not run the PyTorch anchors");
  sub.add_flag("--json", a->json, "Print one JSON object");
  add_config_option(sub, a->config);
  return [a] { return run_bench(*a); };
}

}  // namespace erl2d::cli
