#include "exp/trial.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <span>

#include "core/build_info.h"
#include "core/build_stamp.h"
#include "core/error.h"
#include "core/utc_time.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/json.h"
#include "evo/generation.h"
#include "evo/registry.h"
#include "exp/controller_choice.h"
#include "exp/controller_streams.h"
#include "exp/design_learning.h"
#include "exp/inheritance.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"
#include "nn/isa.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/table_file.h"
#include "runfolder/timing_row.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"
#include "sim/terrain.h"

namespace erl2d::exp {
namespace {

namespace fs = std::filesystem;

runfolder::Manifest trial_manifest(const Config& c, int trial, std::uint64_t seed, int generations_done,
                                   bool complete) {
  runfolder::Manifest m;
  m.erl2d_version = build::kVersion;
  m.git_commit = build::source_stamp();
  m.compiler = build::kCompiler;
  m.build_type = build::kBuildType;
  m.flags = build::kFlags;
  m.box2d = build::kBox2d;
  m.eigen = build::kEigen;
  m.sleef = build::kSleef;
  m.isa = nn::isa_name(nn::active_isa());  // nn's vector path: speed only, in no hash or golden
  m.method = config_name(c.experiment.method);
  m.trial = trial;
  m.seed = fmt::format("{:016x}", seed);
  m.config_hash = hex64(config_hash(c));
  m.terrain = sim::describe_terrain(c.sim);
  m.planned_generations = c.experiment.generations;
  m.population = c.experiment.population;
  m.generations_done = generations_done;
  m.complete = complete;
  return m;
}

// The trial folder's subfolders (snapshots/ only when the config keeps the history).
void make_trial_folders(const Config& config, const std::string& dir) {
  for (const char* sub : {runfolder::kMorphologiesFolder, runfolder::kBestFolder, runfolder::kSnapshotHistoryFolder}) {
    if (sub == runfolder::kSnapshotHistoryFolder && config.snapshots.keep != SnapshotKeep::kAll) continue;
    std::error_code ec;
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw RuntimeError(fmt::format("{}: cannot create the trial folder: {}", dir, ec.message()));
  }
}

// The result CSVs from the rows the snapshot state holds.
void write_results(const io::TrialSnapshot& state, const std::string& dir) {
  auto path = [&](const char* name) { return (fs::path(dir) / name).string(); };
  write_file_atomically(path(runfolder::kGenerationsFile), runfolder::table_text(state.generation_rows));
  write_file_atomically(path(runfolder::kEpisodesFile), runfolder::table_text(state.episode_rows));
  write_file_atomically(path(runfolder::kFailuresFile), runfolder::table_text(state.failure_rows));
  if (state.controllers > 1)  // only then: a one-controller trial folder holds the files it always held
    write_file_atomically(path(runfolder::kControllersFile), runfolder::table_text(state.controller_rows));
}

// Results first, then the snapshot that says they are done, then the manifest: after a crash
// between writes, resume rewrites the results from the snapshot.
void save_state(const Config& config, const io::TrialSnapshot& state, const std::string& dir) {
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  write_results(state, dir);
  io::save_snapshot(dir, state);
  if (state.generation_episodes.empty()) {  // between generations
    if (config.snapshots.keep == SnapshotKeep::kAll)
      io::write_snapshot_file(path(runfolder::history_snapshot_file(state.next_generation)), state);
    write_file_atomically(path(runfolder::kManifestFile),
                          runfolder::manifest_json(trial_manifest(config, state.trial, state.seed, state.next_generation,
                                                                  state.next_generation == config.experiment.generations)));
  }
}

// The generation loop from where `state` stands (between generations or inside one) to the end,
// or to a stop; `state` is what the snapshot holds. Each generation is four steps: evaluate
// (dispatch what is left of every individual's evaluation), record (fitness, the result rows,
// the best body), select and refill (the next population), persist (results, snapshot,
// manifest). A pause inside evaluate persists where every individual stands instead.
class GenerationLoop {
 public:
  GenerationLoop(const Config& config, io::TrialSnapshot& state, const std::string& dir,
                 EvaluationDispatcher& dispatcher, const TrialProgressFn& progress, const StopRule& stop)
      : config_(config), ex_(config.experiment), state_(state), dir_(dir), dispatcher_(dispatcher),
        progress_(progress), stop_(stop), selection_(evo::make_selection(ex_.selection)),
        mutation_(evo::make_mutation(ex_.mutation, config.mutation)), controllers_(ex_.controllers_per_body),
        per_generation_(static_cast<std::size_t>(ex_.population) * ex_.episodes_per_generation * controllers_),
        episodes_done_(static_cast<std::size_t>(state.next_generation) * per_generation_ +
                       io::episodes_in_progress(state, ex_.episodes_per_generation)) {
    summary_.generations = state.next_generation;
    for (const io::ControllerLearner& c : state.learners)
      learners_.emplace(ControllerKey{c.individual, c.controller}, c.learner);
  }

  TrialSummary run() {
    // A generation already under way (a resume inside it) is timed from here, and says so.
    bool resumed_inside = !state_.generation_episodes.empty();
    auto generation_start = std::chrono::steady_clock::now();
    while (state_.next_generation < ex_.generations) {
      if (stop_requested()) {
        summary_.stopped = true;
        break;
      }
      const int g = state_.next_generation;
      if (!evaluate(g)) {  // paused inside the generation: snapshot where every individual stands
        persist();
        if (stop_requested()) {
          summary_.stopped = true;
          summary_.episodes_in_generation = io::episodes_in_progress(state_, ex_.episodes_per_generation);
          break;
        }
        continue;
      }
      record(g);
      if (g + 1 < ex_.generations) select_and_refill(g);
      state_.next_generation = g + 1;
      persist();
      record_time(g, resumed_inside, generation_start);
      resumed_inside = false;
      generation_start = std::chrono::steady_clock::now();
      summary_.generations = state_.next_generation;
      ++summary_.ran;
    }
    summary_.complete = state_.next_generation == ex_.generations;
    // Again here: a kill between the last snapshot and its manifest leaves an old manifest.
    write_file_atomically(path(runfolder::kManifestFile),
                          runfolder::manifest_json(trial_manifest(config_, state_.trial, state_.seed,
                                                                  state_.next_generation, summary_.complete)));
    return summary_;
  }

 private:
  std::string path(const std::string& rel) const { return (fs::path(dir_) / rel).string(); }

  bool stop_requested() const {
    return stop_.interrupted() ||
           (stop_.after_generations > 0 && summary_.ran >= stop_.after_generations) ||
           (stop_.after_episodes > 0 && episodes_this_call_.load() >= stop_.after_episodes);
  }

  // Runs what is left of generation g's evaluations (one per individual and controller, all
  // of them tasks of the one dispatch, so the K controllers train in parallel like the
  // individuals); their episodes go into the state. False when the dispatcher paused (a stop,
  // or an every_episodes snapshot) before all finished.
  bool evaluate(int g) {
    std::vector<evo::Individual>& pop = state_.population;
    const int per_individual = ex_.episodes_per_generation;
    const std::size_t k_count = static_cast<std::size_t>(controllers_);
    if (state_.generation_episodes.empty()) state_.generation_episodes.assign(pop.size() * k_count, {});
    std::vector<EvaluationTask> tasks;
    std::vector<std::size_t> member;  // evaluation index of each task: population index x K + controller
    std::vector<std::atomic<int>> controllers_done(pop.size());  // per individual: controllers whose evaluation ended
    int individuals_before = 0;       // individuals of this generation done before this dispatch
    for (std::size_t i = 0; i < pop.size(); ++i) {
      for (std::size_t k = 0; k < k_count; ++k) {
        const std::size_t j = i * k_count + k;
        if (io::evaluation_finished(state_, j, per_individual)) {
          ++controllers_done[i];
          continue;
        }
        EvaluationTask& task = tasks.emplace_back();
        task.trial_seed = state_.seed;
        task.individual = pop[i].id;
        task.controller = static_cast<int>(k);
        task.morphology = pop[i].morphology;
        if (auto it = learners_.find({pop[i].id, task.controller}); it != learners_.end()) task.learner = it->second;
        task.episodes = per_individual - static_cast<int>(state_.generation_episodes[j].size());
        member.push_back(j);
      }
      if (controllers_done[i].load() == controllers_) ++individuals_before;
    }
    const std::size_t episodes_total = static_cast<std::size_t>(ex_.generations) * per_generation_;
    PauseFlag pause{false};
    std::atomic<int> individuals_done{individuals_before};
    const auto results = dispatcher_.evaluate_all(tasks, config_, [&](std::size_t t, int episode, bool failed) {
      // The counts and their report in one step, so reports arrive in the order of the counts
      // (workers finish episodes at once): episodes_done strictly increases (exp/run_events.h).
      const std::lock_guard<std::mutex> lock(progress_mutex_);
      const bool last = failed || episode + 1 == tasks[t].episodes;
      const bool individual_last = last && ++controllers_done[member[t] / k_count] == controllers_;
      const int inds = individual_last ? ++individuals_done : individuals_done.load();
      // A failed evaluation's remaining episodes count as done: they will never run.
      const std::size_t skipped = failed ? static_cast<std::size_t>(tasks[t].episodes - episode - 1) : 0;
      const std::size_t done = episodes_done_ += 1 + skipped;
      ++episodes_this_call_;
      const auto every = static_cast<std::size_t>(config_.snapshots.every_episodes);
      if (stop_requested() || (every > 0 && (done - 1 - skipped) / every != done / every)) pause = true;
      if (progress_)
        progress_(TrialProgress{state_.trial, g, ex_.generations, inds, ex_.population, done, episodes_total});
    }, &pause);

    bool generation_done = true;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      const std::size_t j = member[t];
      const ControllerKey key{tasks[t].individual, tasks[t].controller};
      if (results[t].failed)  // its learner holds the NaN: it is dropped (a survivor starts afresh)
        learners_.erase(key);
      else if (!results[t].episodes.empty())
        learners_[key] = results[t].learner;
      for (const EpisodeRecord& r : results[t].episodes)
        state_.generation_episodes[j].push_back(
            {r.episode, r.episode_return, r.final_x, r.learner_hash, r.failure, gait_cells(r.gait)});
      if (!io::evaluation_finished(state_, j, per_individual)) generation_done = false;
    }
    return generation_done;
  }

  // Generation g evaluated: each individual's fitness (its best controller's: exp/controller_choice.h),
  // its rows of the result CSVs, and the best body of the generation.
  void record(int g) {
    std::vector<evo::Individual>& pop = state_.population;
    const std::size_t first_row = state_.generation_rows.size();
    const std::size_t k_count = static_cast<std::size_t>(controllers_);
    best_controller_.assign(pop.size(), 0);
    for (std::size_t i = 0; i < pop.size(); ++i) {
      // A failed evaluation's fitness is NaN: every selection and report ranks it last.
      std::vector<double> fitness(k_count);
      for (std::size_t k = 0; k < k_count; ++k) {
        const io::EpisodeDone& last = state_.generation_episodes[i * k_count + k].back();
        fitness[k] = last.failure.empty() ? static_cast<double>(last.final_x) : std::nan("");
        if (!last.failure.empty()) {
          state_.failure_rows.push_back(
              {g, pop[i].id, last.episode, controllers_ > 1 ? fmt::format("controller {}: {}", k, last.failure) : last.failure});
          ++summary_.failed;
        }
      }
      const int b = best_controller(fitness);
      best_controller_[i] = b;
      const std::vector<io::EpisodeDone>& episodes = state_.generation_episodes[i * k_count + b];
      const io::EpisodeDone& last = episodes.back();
      pop[i].fitness = fitness[b];
      state_.generation_rows.push_back({.generation = g,
                                        .individual = pop[i].id,
                                        .parent = pop[i].parent_id,
                                        .age = pop[i].age,
                                        .segments = morph::count_segments(pop[i].morphology.root),
                                        .motors = static_cast<int>(pop[i].morphology.motors.size()),
                                        .fitness = last.final_x,
                                        .last_return = last.episode_return,
                                        .morphology_file = runfolder::morphology_file(pop[i].id),
                                        .morphology_hash = morph::morphology_hash(pop[i].morphology),
                                        .learner_hash = last.learner_hash,
                                        .gait = last.gait});
      for (const io::EpisodeDone& e : episodes)
        state_.episode_rows.push_back({g, pop[i].id, e.episode, e.final_x, e.episode_return, e.learner_hash, e.gait});
      if (controllers_ > 1)
        for (std::size_t k = 0; k < k_count; ++k)
          for (const io::EpisodeDone& e : state_.generation_episodes[i * k_count + k])
            state_.controller_rows.push_back({g, pop[i].id, static_cast<int>(k), e.episode, e.final_x, e.episode_return,
                                              e.learner_hash, static_cast<int>(k) == b ? 1 : 0});
    }
    const std::size_t b = runfolder::best_of_generation(
        std::span<const runfolder::GenerationRow>(state_.generation_rows).subspan(first_row));
    save_morphology(body_of_fitness(pop[b], best_controller_[b]), path(runfolder::best_body_file(g)));
    summary_.best_fitness = pop[b].fitness;
    summary_.best_return = state_.generation_rows[first_row + b].last_return;
    summary_.best_segments = morph::count_segments(pop[b].morphology.root);
    state_.generation_episodes.clear();
  }

  // The body an individual's fitness episode ran on: its genome, or with design learning the mean
  // body of its (best controller's) learned distribution.
  morph::Morphology body_of_fitness(const evo::Individual& ind, int controller) const {
    if (ex_.design_learning == DesignLearning::kNone) return ind.morphology;
    const auto it = learners_.find({ind.id, controller});
    if (it == learners_.end()) return ind.morphology;  // it failed: no distribution
    return learned_body(ind.morphology, it->second, config_.design, config_.mutation, config_.morph);
  }

  // After generation g: ERL selects survivors and refills with mutants (their bodies written,
  // the removed individuals' controllers dropped); RL only keeps every individual, one older.
  void select_and_refill(int g) {
    std::vector<evo::Individual>& pop = state_.population;
    if (controllers_ > 1) carry_best_controllers(g);
    if (ex_.method == Method::kRlOnly) {  // the same individuals train on; a block is a "generation"
      for (evo::Individual& ind : pop) ++ind.age;
      return;
    }
    Stream selection_rng(state_.seed, Purpose::kSelection, {static_cast<std::uint64_t>(g)});
    const Stream mutation_base(state_.seed, Purpose::kMutation, {static_cast<std::uint64_t>(g)});
    evo::GenerationStep step = evo::next_generation(pop, pop.size(), *selection_, *mutation_, selection_rng,
                                                    mutation_base, state_.next_id, config_.morph);
    for (evo::Offspring& o : step.offspring) {
      o.child.morphology.description =
          fmt::format("erl2d mutant: individual {} of trial {} (seed {:016x}), made after generation {} from "
                      "individual {} by {}: {}.",
                      o.child.id, state_.trial, state_.seed, g, o.child.parent_id, ex_.mutation, o.mutation);
      save_morphology(o.child.morphology, path(runfolder::morphology_file(o.child.id)));
    }
    if (ex_.inheritance == Inheritance::kLamarckian) inherit_controllers(step);
    pop = evo::apply(pop, step);
    std::erase_if(learners_, [&](const auto& kv) {
      for (const evo::Individual& ind : pop)
        if (ind.id == kv.first.first) return false;
      return true;
    });
  }

  // Lamarckian inheritance (exp/inheritance.h): every controller of each mutant starts from its
  // parent's trained one (slot 0: the parent's only, or with K controllers its best, which
  // carry_best_controllers has put there), moved onto the child's body over the fresh learner of
  // that slot. A parent whose learner was dropped (it failed) leaves its child fresh learners.
  void inherit_controllers(const evo::GenerationStep& step) {
    for (const evo::Offspring& o : step.offspring) {
      const evo::Individual& parent = state_.population.at(o.parent_index);
      const auto it = learners_.find({parent.id, 0});
      if (it == learners_.end()) continue;
      const SignalSources sources = signal_sources(parent.morphology, o.child.morphology, config_);
      for (int k = 0; k < controllers_; ++k)
        learners_[{o.child.id, k}] = inherited_learner(config_, sources, it->second, state_.seed, o.child.id, k);
    }
  }

  // Several controllers per body, after generation g: every individual goes on with its best
  // controller (best_controller_) in all K slots, slot 0 exactly, slots 1..K-1 with their own
  // action and minibatch streams (exp/controller_streams.h), so the copies train on apart. A
  // best that failed (so every controller failed) leaves no learner: K fresh ones, as one
  // failed controller is replaced today. Children never see this: they start with fresh ones.
  void carry_best_controllers(int g) {
    const std::vector<evo::Individual>& pop = state_.population;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      const std::uint64_t id = pop[i].id;
      const auto it = learners_.find({id, best_controller_[i]});
      if (it == learners_.end()) {
        for (int k = 0; k < controllers_; ++k) learners_.erase({id, k});
        continue;
      }
      const rl::LearnerState best = it->second;
      for (int k = 0; k < controllers_; ++k) learners_[{id, k}] = controller_copy(best, state_.seed, id, k, g);
    }
  }

  // Appends generation g's wall-clock time to timing.csv (runfolder::TimingRow): seconds of
  // this invocation (a generation continued after a resume counts from the resume, resumed 1),
  // and when it finished (UTC). After the snapshot: a kill in between loses only this row. The
  // file is read once per invocation (a resume appends to the earlier rows), then kept here.
  void record_time(int g, bool resumed, std::chrono::steady_clock::time_point start) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string file = path(runfolder::kTimingFile);
    if (!timing_read_) {  // the earlier rows (a resume's); a file that does not read is kept aside, not lost
      std::error_code ec;
      if (fs::exists(file, ec) && fs::file_size(file, ec) > 0) {
        try {
          timing_ = runfolder::read_table<runfolder::TimingRow>(file).rows;
        } catch (const InputError&) {  // wall-clock only: never a reason to stop a trial
          fs::rename(file, file + ".unreadable", ec);
        }
      }
      timing_read_ = true;
    }
    timing_.push_back({g, std::round(seconds * 1000) / 1000, resumed ? 1 : 0, utc_text(std::time(nullptr))});
    write_file_atomically(file, runfolder::table_text(timing_));
  }

  // The controllers into the state (controller 0's in `learners`, the others beside them), then
  // results, snapshot and manifest (save_state).
  void persist() {
    state_.learners.clear();
    for (const auto& [key, learner] : learners_)  // ascending (id, controller)
      state_.learners.push_back({key.first, key.second, learner});
    save_state(config_, state_, dir_);
  }

  const Config& config_;
  const ExperimentParams& ex_;
  io::TrialSnapshot& state_;
  const std::string& dir_;
  EvaluationDispatcher& dispatcher_;
  const TrialProgressFn& progress_;
  const StopRule& stop_;
  const std::unique_ptr<evo::Selection> selection_;
  const std::unique_ptr<evo::Mutation> mutation_;
  using ControllerKey = std::pair<std::uint64_t, int>;  // (individual id, controller 0..K-1)
  const int controllers_;                               // experiment.controllers_per_body, K
  std::map<ControllerKey, rl::LearnerState> learners_;  // controllers by (id, controller), kept across generations
  std::vector<int> best_controller_;                    // per population index: its best controller in the last record()
  const std::size_t per_generation_;                    // episodes in one generation (all K controllers)
  std::atomic<std::size_t> episodes_done_;              // episodes of the trial done, in all invocations
  std::atomic<std::size_t> episodes_this_call_{0};      // episodes done by this invocation
  std::mutex progress_mutex_;                           // one episode's counts and report at a time
  TrialSummary summary_;
  std::vector<runfolder::TimingRow> timing_;  // timing.csv as written so far
  bool timing_read_ = false;                  // timing_ holds the file's earlier rows (a resume's)
};

TrialSummary run_generations(const Config& config, io::TrialSnapshot& state, const std::string& dir,
                             EvaluationDispatcher& dispatcher, const TrialProgressFn& progress,
                             const StopRule& stop) {
  return GenerationLoop(config, state, dir, dispatcher, progress, stop).run();
}

}  // namespace

TrialSummary run_trial(const Config& config, int trial, std::uint64_t seed, const std::string& dir,
                       EvaluationDispatcher& dispatcher, const TrialProgressFn& progress, const StopRule& stop) {
  const ExperimentParams& ex = config.experiment;
  make_trial_folders(config, dir);
  auto path = [&](const std::string& rel) { return (fs::path(dir) / rel).string(); };
  evo::make_selection(ex.selection);  // unknown operator names fail before any file is written
  evo::make_mutation(ex.mutation);
  if (const std::string stand_in = evo::selection_override_label(ex.selection); !stand_in.empty())
    write_file_atomically(path(runfolder::kSelectionOverrideFile),
                          fmt::format("selection '{}' of this trial is {}\n", ex.selection, stand_in));
  // Without file name and line numbers: the trial's state must not depend on where the file lies.
  const morph::Morphology base = morph::without_locations(morph::read_morphology(ex.morphology_path(), config.morph));

  io::TrialSnapshot state;
  state.config_toml = to_toml(config);
  state.config_hash = config_hash(config);
  state.trial = trial;
  state.seed = seed;
  state.controllers = ex.controllers_per_body;
  state.population.resize(static_cast<std::size_t>(ex.population));
  for (evo::Individual& ind : state.population) {
    ind.id = state.next_id++;
    ind.morphology = base;
    save_morphology(ind.morphology, path(runfolder::morphology_file(ind.id)));
  }
  write_file_atomically(path(runfolder::kConfigFile), state.config_toml);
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
  const Config config = parse_config(state.config_toml, (fs::path(dir) / runfolder::kConfigFile).string());
  if (config_hash(config) != state.config_hash)
    throw InputError(fmt::format("{}: the snapshot's config does not match its recorded hash (written by another "
                                 "erl2d version?); cannot resume it exactly",
                                 loaded.path));
  // A trial run with a stand-in selection resumes only with one (the same function is the user's to
  // give: it cannot be stored).
  const fs::path marker = fs::path(dir) / runfolder::kSelectionOverrideFile;
  if (std::error_code ec; fs::exists(marker, ec) && evo::selection_override_label(config.experiment.selection).empty()) {
    std::string what = read_file(marker.string(), 4096, "selection override record");
    while (!what.empty() && (what.back() == '\n' || what.back() == '\r')) what.pop_back();
    throw InputError(fmt::format("{}: {}: resuming it with the registered operator would give other results; "
                                 "resume from Python with the same function: erl2d.resume(..., "
                                 "selection_override={{'{}': survivors}})",
                                 marker.string(), what, config.experiment.selection));
  }
  if (state.controllers != config.experiment.controllers_per_body)
    throw InputError(fmt::format("{}: the snapshot holds {} controllers per body, but its config's "
                                 "experiment.controllers_per_body is {}; cannot resume it exactly",
                                 loaded.path, state.controllers, config.experiment.controllers_per_body));
  for (const io::ControllerLearner& c : state.learners)  // before any worker starts: the message names the file
    if (c.learner.algorithm != config.experiment.learner)
      throw InputError(fmt::format("{}: individual {}'s {} was made by '{}', but the config's experiment.learner is "
                                   "'{}'; a trial cannot change its algorithm",
                                   loaded.path, c.individual,
                                   state.controllers > 1 ? fmt::format("controller {}", c.controller) : "learner",
                                   c.learner.algorithm, config.experiment.learner));
  // The files after the snapshot's generation may be ahead (a crash between writes): rewrite
  // them from the snapshot so the folder matches it before going on.
  write_results(state, dir);
  make_trial_folders(config, dir);  // [snapshots] keep = "all" may be new to this trial
  return run_generations(config, state, dir, dispatcher, progress, stop);
}

}  // namespace erl2d::exp
