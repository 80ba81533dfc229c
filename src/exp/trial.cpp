#include "exp/trial.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/build_info.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/json_text.h"
#include "evo/generation.h"
#include "evo/registry.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"

namespace erl2d::exp {
namespace {

namespace fs = std::filesystem;

std::string morphology_file(std::uint64_t id) { return fmt::format("morphologies/ind_{:04}.xml", id); }

std::string manifest_json(const Config& c, int trial, std::uint64_t seed, int generations_done, bool complete) {
  return fmt::format(
      "{{\n  \"erl2d_version\": {},\n  \"git_commit\": {},\n  \"compiler\": {},\n  \"build_type\": {},\n"
      "  \"flags\": {},\n  \"box2d\": {},\n  \"eigen\": {},\n  \"sleef\": {},\n  \"method\": {},\n"
      "  \"trial\": {},\n  \"seed\": \"{:016x}\",\n  \"config_hash\": \"{}\",\n  \"generations\": {},\n"
      "  \"population\": {},\n  \"generations_done\": {},\n  \"complete\": {}\n}}\n",
      json_string(build::kVersion), json_string(build::kGitCommit), json_string(build::kCompiler),
      json_string(build::kBuildType), json_string(build::kFlags), json_string(build::kBox2d),
      json_string(build::kEigen), json_string(build::kSleef), json_string(c.experiment.method), trial, seed,
      hex64(config_hash(c)), c.experiment.generations, c.experiment.population, generations_done, complete);
}

// Best of a generation: highest fitness, NaN lowest, ties to the lower id.
std::size_t best_index(const std::vector<evo::Individual>& pop) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pop.size(); ++i) {
    const double f = pop[i].fitness, b = pop[best].fitness;
    if (std::isnan(b) ? !std::isnan(f) : (f > b || (f == b && pop[i].id < pop[best].id))) best = i;
  }
  return best;
}

// The generation loop from state.next_generation on; state is what the snapshot holds.
TrialSummary run_generations(const Config& config, io::TrialSnapshot& state, const std::string& dir,
                             EvaluationDispatcher& dispatcher, const TrialProgressFn& progress,
                             const StopRule& stop) {
  const ExperimentParams& ex = config.experiment;
  const bool erl = ex.method == "erl";
  const int trial = state.trial;
  const std::uint64_t seed = state.seed;
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  const auto selection = evo::make_selection(ex.selection);
  const auto mutation = evo::make_mutation(ex.mutation);
  std::map<std::uint64_t, rl::LearnerState> learners(state.learners.begin(), state.learners.end());

  const std::size_t per_generation = static_cast<std::size_t>(ex.population) * ex.episodes_per_generation;
  std::atomic<std::size_t> episodes_done{static_cast<std::size_t>(state.next_generation) * per_generation};
  const std::size_t episodes_total = static_cast<std::size_t>(ex.generations) * per_generation;
  TrialSummary summary;
  summary.generations = state.next_generation;
  std::vector<evo::Individual>& pop = state.population;
  while (state.next_generation < ex.generations) {
    if (stop.requested && stop.requested->load()) {
      summary.stopped = true;
      break;
    }
    if (stop.after_generations > 0 && summary.ran >= stop.after_generations) {
      summary.stopped = true;
      break;
    }
    const int g = state.next_generation;
    std::vector<EvaluationTask> tasks(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i) {
      tasks[i].trial_seed = seed;
      tasks[i].individual = pop[i].id;
      tasks[i].morphology = pop[i].morphology;
      if (auto it = learners.find(pop[i].id); it != learners.end()) tasks[i].learner = it->second;
      tasks[i].episodes = ex.episodes_per_generation;
    }
    std::atomic<int> individuals_done{0};
    const auto results = dispatcher.evaluate_all(tasks, config, [&](std::size_t, int episode) {
      const int inds = episode + 1 == ex.episodes_per_generation ? ++individuals_done : individuals_done.load();
      const std::size_t done = ++episodes_done;
      if (progress) progress(TrialProgress{trial, g, ex.generations, inds, ex.population, done, episodes_total});
    });

    learners.clear();  // only the evaluated (living) individuals keep controllers
    for (std::size_t i = 0; i < pop.size(); ++i) {
      const EpisodeRecord& last = results[i].episodes.back();
      pop[i].fitness = last.final_x;
      learners[pop[i].id] = results[i].learner;
      state.generations_csv += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{}\n", g, pop[i].id, pop[i].parent_id, pop[i].age,
          morph::count_segments(pop[i].morphology.root), pop[i].morphology.motors.size(), last.final_x,
          last.episode_return, morphology_file(pop[i].id), hex64(morph::morphology_hash(pop[i].morphology)),
          hex64(last.learner_hash));
    }
    const std::size_t b = best_index(pop);
    save_morphology(pop[b].morphology, path(fmt::format("best/gen_{:03}.xml", g)));
    summary.best_fitness = pop[b].fitness;
    summary.best_return = results[b].episodes.back().episode_return;
    summary.best_segments = morph::count_segments(pop[b].morphology.root);

    if (g + 1 < ex.generations) {
      if (erl) {
        Stream selection_rng(seed, Purpose::kSelection, {static_cast<std::uint64_t>(g)});
        const Stream mutation_base(seed, Purpose::kMutation, {static_cast<std::uint64_t>(g)});
        evo::GenerationStep step = evo::next_generation(pop, pop.size(), *selection, *mutation, selection_rng,
                                                        mutation_base, state.next_id, config.morph);
        for (evo::Offspring& o : step.offspring) {
          o.child.morphology.description =
              fmt::format("erl2d mutant: individual {} of trial {} (seed {:016x}), made after generation {} from "
                          "individual {} by {}: {}.",
                          o.child.id, trial, seed, g, o.child.parent_id, ex.mutation, o.mutation);
          save_morphology(o.child.morphology, path(morphology_file(o.child.id)));
        }
        pop = evo::apply(pop, step);
        std::erase_if(learners, [&](const auto& kv) {  // the removed individuals' controllers go
          for (const evo::Individual& ind : pop)
            if (ind.id == kv.first) return false;
          return true;
        });
      } else {  // RL-only: the same individuals train on; a block is a "generation"
        for (evo::Individual& ind : pop) ++ind.age;
      }
    }
    state.next_generation = g + 1;
    state.learners.assign(learners.begin(), learners.end());
    const bool complete = state.next_generation == ex.generations;
    // Order matters for a crash between writes: results first, then the snapshot that says
    // they are done, then the manifest (a resume rewrites all three from the snapshot).
    write_file_atomically(path("generations.csv"), state.generations_csv);
    io::save_snapshot(dir, state);
    write_file_atomically(path("manifest.json"), manifest_json(config, trial, seed, state.next_generation, complete));
    summary.generations = state.next_generation;
    ++summary.ran;
  }
  summary.complete = state.next_generation == ex.generations;
  // Again here: a kill between the last snapshot and its manifest leaves an old manifest.
  write_file_atomically(path("manifest.json"),
                        manifest_json(config, trial, seed, state.next_generation, summary.complete));
  return summary;
}

}  // namespace

TrialSummary run_trial(const Config& config, int trial, std::uint64_t seed, const std::string& dir,
                       EvaluationDispatcher& dispatcher, const TrialProgressFn& progress, const StopRule& stop) {
  const ExperimentParams& ex = config.experiment;
  for (const char* sub : {"morphologies", "best"}) {
    std::error_code ec;
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw RuntimeError(fmt::format("{}: cannot create the trial folder: {}", dir, ec.message()));
  }
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  evo::make_selection(ex.selection);  // unknown operator names fail before any file is written
  evo::make_mutation(ex.mutation);
  // Without file name and line numbers: the trial's state must not depend on where the file lies.
  const morph::Morphology base = morph::without_locations(morph::read_morphology(ex.morphology_path(), config.morph));

  io::TrialSnapshot state;
  state.config_toml = to_toml(config);
  state.config_hash = config_hash(config);
  state.trial = trial;
  state.seed = seed;
  state.population.resize(static_cast<std::size_t>(ex.population));
  for (evo::Individual& ind : state.population) {
    ind.id = state.next_id++;
    ind.morphology = base;
    save_morphology(ind.morphology, path(morphology_file(ind.id)));
  }
  state.generations_csv = "generation,individual,parent,age,segments,motors,fitness,last_return,morphology_file,"
                          "morphology_hash,learner_hash\n";
  write_file_atomically(path("config.toml"), state.config_toml);
  write_file_atomically(path("generations.csv"), state.generations_csv);  // readers see 0 generations
  io::save_snapshot(dir, state);
  write_file_atomically(path("manifest.json"), manifest_json(config, trial, seed, 0, false));
  return run_generations(config, state, dir, dispatcher, progress, stop);
}

TrialSummary resume_trial(const std::string& dir, EvaluationDispatcher& dispatcher, const TrialProgressFn& progress,
                          const StopRule& stop, std::string& warning) {
  io::LoadedSnapshot loaded = io::load_latest_snapshot(dir);
  warning = loaded.warning;
  if (loaded.info.fingerprint != io::build_fingerprint())  // allowed, but the user must know
    warning += fmt::format("{}{} was written by another build ({}; this one is {}): the results continue "
                           "exactly only if both builds compute the same bits (tools/cross-check)",
                           warning.empty() ? "" : "; ", loaded.path, loaded.info.fingerprint,
                           io::build_fingerprint());
  io::TrialSnapshot& state = loaded.snapshot;
  const Config config = parse_config(state.config_toml, (fs::path(dir) / "config.toml").string());
  if (config_hash(config) != state.config_hash)
    throw InputError(fmt::format("{}: the snapshot's config does not match its recorded hash (written by another "
                                 "erl2d version?); cannot resume it exactly",
                                 loaded.path));
  // The files after the snapshot's generation may be ahead (a crash between writes): rewrite
  // them from the snapshot so the folder matches it before going on.
  write_file_atomically((fs::path(dir) / "generations.csv").string(), state.generations_csv);
  return run_generations(config, state, dir, dispatcher, progress, stop);
}

}  // namespace erl2d::exp
