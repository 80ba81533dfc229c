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
#include "core/json.h"
#include "evo/generation.h"
#include "evo/registry.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"
#include "nn/isa.h"

namespace erl2d::exp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kEpisodesCsvHeader = "generation,individual,episode,final_x,episode_return,learner_hash\n";

constexpr const char* kFailuresCsvHeader = "generation,individual,episode,reason\n";

// A CSV field in double quotes (quotes doubled): failure reasons contain commas.
std::string csv_field(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string morphology_file(std::uint64_t id) { return fmt::format("morphologies/ind_{:04}.xml", id); }

std::string manifest_json(const Config& c, int trial, std::uint64_t seed, int generations_done, bool complete) {
  const Json m = {{"erl2d_version", build::kVersion}, {"git_commit", build::kGitCommit}, {"compiler", build::kCompiler},
                  {"build_type", build::kBuildType}, {"flags", build::kFlags}, {"box2d", build::kBox2d},
                  {"eigen", build::kEigen}, {"sleef", build::kSleef},
                  {"isa", nn::isa_name(nn::active_isa())},  // nn's vector path: speed only, in no hash or golden
                  {"method", c.experiment.method},
                  {"trial", trial}, {"seed", fmt::format("{:016x}", seed)}, {"config_hash", hex64(config_hash(c))},
                  {"generations", c.experiment.generations}, {"population", c.experiment.population},
                  {"generations_done", generations_done}, {"complete", complete}};
  return json_text(m, {.expanded_levels = 1}) + "\n";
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

// The trial folder's subfolders (snapshots/ only when the config keeps the history).
void make_trial_folders(const Config& config, const std::string& dir) {
  for (const char* sub : {"morphologies", "best", "snapshots"}) {
    if (std::string_view(sub) == "snapshots" && config.snapshots.keep != "all") continue;
    std::error_code ec;
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw RuntimeError(fmt::format("{}: cannot create the trial folder: {}", dir, ec.message()));
  }
}

// The result CSVs as the snapshot state holds them.
void write_results(const io::TrialSnapshot& state, const std::string& dir) {
  auto path = [&](const char* name) { return (fs::path(dir) / name).string(); };
  write_file_atomically(path("generations.csv"), state.generations_csv);
  write_file_atomically(path("episodes.csv"), state.episodes_csv);
  write_file_atomically(path("failures.csv"), state.failures_csv);
}

// Results first, then the snapshot that says they are done, then the manifest: after a crash
// between writes, resume rewrites the results from the snapshot.
void save_state(const Config& config, const io::TrialSnapshot& state, const std::string& dir) {
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  write_results(state, dir);
  io::save_snapshot(dir, state);
  if (state.generation_episodes.empty()) {  // between generations
    if (config.snapshots.keep == "all")
      io::write_snapshot_file(path(fmt::format("snapshots/gen_{:03}.bin", state.next_generation)), state);
    write_file_atomically(path("manifest.json"),
                          manifest_json(config, state.trial, state.seed, state.next_generation,
                                        state.next_generation == config.experiment.generations));
  }
}

// The generation loop from where `state` stands (between generations or inside one) to the end,
// or to a stop; state is what the snapshot holds.
TrialSummary run_generations(const Config& config, io::TrialSnapshot& state, const std::string& dir,
                             EvaluationDispatcher& dispatcher, const TrialProgressFn& progress,
                             const StopRule& stop) {
  const ExperimentParams& ex = config.experiment;
  const bool erl = ex.method == "erl";
  const int trial = state.trial;
  const std::uint64_t seed = state.seed;
  const int per_individual = ex.episodes_per_generation;
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  const auto selection = evo::make_selection(ex.selection);
  const auto mutation = evo::make_mutation(ex.mutation);
  std::map<std::uint64_t, rl::LearnerState> learners(state.learners.begin(), state.learners.end());

  const std::size_t per_generation = static_cast<std::size_t>(ex.population) * per_individual;
  std::atomic<std::size_t> episodes_done{static_cast<std::size_t>(state.next_generation) * per_generation +
                                         io::episodes_in_progress(state, per_individual)};
  std::atomic<std::size_t> episodes_this_call{0};
  const std::size_t episodes_total = static_cast<std::size_t>(ex.generations) * per_generation;
  TrialSummary summary;
  summary.generations = state.next_generation;
  auto stop_requested = [&] {
    return (stop.requested && stop.requested->load()) ||
           (stop.after_generations > 0 && summary.ran >= stop.after_generations) ||
           (stop.after_episodes > 0 && episodes_this_call.load() >= stop.after_episodes);
  };
  std::vector<evo::Individual>& pop = state.population;
  while (state.next_generation < ex.generations) {
    if (stop_requested()) {
      summary.stopped = true;
      break;
    }
    const int g = state.next_generation;
    if (state.generation_episodes.empty()) state.generation_episodes.assign(pop.size(), {});
    std::vector<EvaluationTask> tasks;
    std::vector<std::size_t> member;  // population index of each task
    int individuals_before = 0;       // individuals of this generation done before this dispatch
    for (std::size_t i = 0; i < pop.size(); ++i) {
      if (io::evaluation_finished(state, i, per_individual)) {
        ++individuals_before;
        continue;
      }
      const int left = per_individual - static_cast<int>(state.generation_episodes[i].size());
      EvaluationTask& task = tasks.emplace_back();
      task.trial_seed = seed;
      task.individual = pop[i].id;
      task.morphology = pop[i].morphology;
      if (auto it = learners.find(pop[i].id); it != learners.end()) task.learner = it->second;
      task.episodes = left;
      member.push_back(i);
    }
    PauseFlag pause{false};
    std::atomic<int> individuals_done{individuals_before};
    const auto results = dispatcher.evaluate_all(tasks, config, [&](std::size_t t, int episode, bool failed) {
      const bool last = failed || episode + 1 == tasks[t].episodes;
      const int inds = last ? ++individuals_done : individuals_done.load();
      // A failed evaluation's remaining episodes count as done: they will never run.
      const std::size_t skipped = failed ? static_cast<std::size_t>(tasks[t].episodes - episode - 1) : 0;
      const std::size_t done = episodes_done += 1 + skipped;
      ++episodes_this_call;
      const auto every = static_cast<std::size_t>(config.snapshots.every_episodes);
      if (stop_requested() || (every > 0 && (done - 1 - skipped) / every != done / every)) pause = true;
      if (progress) progress(TrialProgress{trial, g, ex.generations, inds, ex.population, done, episodes_total});
    }, &pause);

    bool generation_done = true;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      const std::size_t i = member[t];
      if (results[t].failed)  // its learner holds the NaN: it is dropped (a survivor starts afresh)
        learners.erase(pop[i].id);
      else if (!results[t].episodes.empty())
        learners[pop[i].id] = results[t].learner;
      for (const EpisodeRecord& r : results[t].episodes)
        state.generation_episodes[i].push_back({r.episode, r.episode_return, r.final_x, r.learner_hash, r.failure});
      if (!io::evaluation_finished(state, i, per_individual)) generation_done = false;
    }
    if (!generation_done) {  // paused inside the generation: snapshot where every individual stands
      state.learners.assign(learners.begin(), learners.end());
      save_state(config, state, dir);
      if (stop_requested()) {
        summary.stopped = true;
        summary.episodes_in_generation = io::episodes_in_progress(state, per_individual);
        break;
      }
      continue;
    }

    for (std::size_t i = 0; i < pop.size(); ++i) {
      const std::vector<io::EpisodeDone>& episodes = state.generation_episodes[i];
      const io::EpisodeDone& last = episodes.back();
      // A failed evaluation's fitness is NaN: every selection and report ranks it last.
      pop[i].fitness = last.failure.empty() ? static_cast<double>(last.final_x) : std::nan("");
      if (!last.failure.empty()) {
        state.failures_csv += fmt::format("{},{},{},{}\n", g, pop[i].id, last.episode, csv_field(last.failure));
        ++summary.failed;
      }
      state.generations_csv += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{}\n", g, pop[i].id, pop[i].parent_id, pop[i].age,
          morph::count_segments(pop[i].morphology.root), pop[i].morphology.motors.size(), last.final_x,
          last.episode_return, morphology_file(pop[i].id), hex64(morph::morphology_hash(pop[i].morphology)),
          hex64(last.learner_hash));
      for (const io::EpisodeDone& e : episodes)
        state.episodes_csv += fmt::format("{},{},{},{},{},{}\n", g, pop[i].id, e.episode, e.final_x, e.episode_return,
                                          hex64(e.learner_hash));
    }
    const std::size_t b = best_index(pop);
    save_morphology(pop[b].morphology, path(fmt::format("best/gen_{:03}.xml", g)));
    summary.best_fitness = pop[b].fitness;
    summary.best_return = state.generation_episodes[b].back().episode_return;
    summary.best_segments = morph::count_segments(pop[b].morphology.root);
    state.generation_episodes.clear();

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
    save_state(config, state, dir);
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
  make_trial_folders(config, dir);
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
  state.episodes_csv = kEpisodesCsvHeader;
  state.failures_csv = kFailuresCsvHeader;
  write_file_atomically(path("config.toml"), state.config_toml);
  save_state(config, state, dir);  // readers see 0 generations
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
  if (state.episodes_csv.empty()) state.episodes_csv = kEpisodesCsvHeader;  // a version-1 snapshot
  if (state.failures_csv.empty()) state.failures_csv = kFailuresCsvHeader;
  write_results(state, dir);
  make_trial_folders(config, dir);  // [snapshots] keep = "all" may be new to this trial
  return run_generations(config, state, dir, dispatcher, progress, stop);
}

}  // namespace erl2d::exp
