#include "picture/checked_replay.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.h"
#include "core/hash.h"
#include "io/snapshot_file.h"
#include "picture/trial_folder.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/controller_row.h"
#include "runfolder/table_file.h"
#include "runfolder/trial_files.h"
#include "sim/world.h"
#include "viz/episode_svg.h"

namespace erl2d::picture {
namespace {

namespace fs = std::filesystem;

std::string percent(double fraction) { return fmt::format("{:.1f} %", 100 * fraction); }

std::string gait_text(const env::GaitMeasures& g) {
  return fmt::format("torso height {:.3f} m, torso contact {}, upright {}, falls {}, terminations {}", g.torso_height,
                     percent(g.torso_contact), percent(g.upright), g.falls, g.terminations);
}

// The gait cells as the results files write them (shortest round-trip decimals: equal text is equal bits).
std::vector<std::pair<std::string, std::string>> gait_fields(const runfolder::Gait& g) {
  return {{"torso_height", fmt::format("{}", g.torso_height)},
          {"torso_contact", fmt::format("{}", g.torso_contact)},
          {"upright", fmt::format("{}", g.upright)},
          {"falls", fmt::format("{}", g.falls)},
          {"terminations", fmt::format("{}", g.terminations)}};
}

// The trial state at the start of generation g: snapshots/gen_GGG.bin when the trial kept its
// history ([snapshots] keep = "all"), else snapshot.prev.bin or snapshot.bin if one of them is
// that state (the snapshot after generation g-1, as a run stopped with --stop-after leaves).
io::LoadedSnapshot snapshot_at_start_of(const std::string& dir, int g) {
  const std::string candidates[] = {(fs::path(dir) / runfolder::history_snapshot_file(g)).string(),
                                    io::previous_snapshot_path(dir), io::snapshot_path(dir)};
  std::string seen;
  for (const std::string& path : candidates) {
    if (!fs::exists(path)) continue;
    io::LoadedSnapshot s = io::read_snapshot_file(path);
    // A snapshot taken inside generation g holds learners part-way through it: not the start.
    const bool inside = !s.snapshot.generation_episodes.empty();
    if (s.snapshot.next_generation == g && !inside) return s;
    seen += fmt::format("{}{} ({} generation {})", seen.empty() ? "" : ", ", fs::path(path).filename().string(),
                        inside ? "inside" : "start of", s.snapshot.next_generation);
  }
  throw InputError(fmt::format(
      "{}: no snapshot of the start of generation {} (found: {}). A trial keeps only its last two snapshots; "
      "run it with --stop-after {} to stop right after generation {}, or keep the start of every generation with "
      "[snapshots] keep = \"all\" (snapshots/gen_GGG.bin)",
      dir, g, seen.empty() ? "none" : seen, g + 1, g));
}

}  // namespace

PreparedReplay prepare_replay(const ReplayRequest& q, const std::function<void(const exp::Config&)>& before_replay) {
  const std::string& dir = q.trial_dir;
  const std::vector<runfolder::GenerationRow> rows = generation_rows(dir, q.generation);
  std::size_t which = runfolder::best_of_generation(rows);
  if (q.individual >= 0) {
    which = rows.size();
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].individual == static_cast<std::uint64_t>(q.individual)) which = i;
    if (which == rows.size())
      throw InputError(fmt::format("{}: individual {} is not in generation {}", dir, q.individual, q.generation));
  }
  PreparedReplay p;
  p.row = rows[which];
  const runfolder::GenerationRow& row = p.row;
  p.loaded = snapshot_at_start_of(dir, q.generation);
  const io::LoadedSnapshot& loaded = p.loaded;
  const io::TrialSnapshot& s = loaded.snapshot;
  p.config = exp::parse_config(s.config_toml, (fs::path(dir) / runfolder::kConfigFile).string());
  const exp::Config& config = p.config;
  if (before_replay) before_replay(config);

  exp::EvaluationTask& task = p.task;
  task.trial_seed = s.seed;
  task.individual = row.individual;
  task.episodes = config.experiment.episodes_per_generation;
  bool found = false;
  for (const evo::Individual& ind : s.population)
    if (ind.id == row.individual) {
      task.morphology = ind.morphology;
      found = true;
    }
  if (!found)
    throw InputError(fmt::format("{}: individual {} is not in its population (the snapshot belongs to another run?)",
                                 loaded.path, row.individual));
  // Which controller, and the record it must reproduce: generations.csv's row for the best one.
  const int controllers = config.experiment.controllers_per_body;
  if (q.controller >= controllers)
    throw InputError(fmt::format("--controller {}: the trial has {} controller{} per body (0 to {})", q.controller,
                                 controllers, controllers == 1 ? "" : "s", controllers - 1));
  p.controllers = controllers;
  p.expect_x = row.fitness;
  p.expect_return = row.last_return;
  p.expect_hash = row.learner_hash;
  task.controller = 0;
  if (controllers > 1) {
    const std::string file = (fs::path(dir) / runfolder::kControllersFile).string();
    const auto table = runfolder::read_table<runfolder::ControllerRow>(file);
    const runfolder::ControllerRow* last = nullptr;  // the chosen controller's last episode of the generation
    for (const runfolder::ControllerRow& c : table.rows) {
      if (c.generation != q.generation || c.individual != row.individual) continue;
      if (q.controller < 0 ? c.best == 1 : c.controller == q.controller) last = &c;
    }
    for (const runfolder::ControllerRow& c : table.rows)
      if (c.generation == q.generation && c.individual == row.individual && c.best == 1) p.best_controller = c.controller;
    if (!last)
      throw InputError(fmt::format("{}: no row of individual {}'s controller{} in generation {}", file, row.individual,
                                   q.controller < 0 ? "s" : fmt::format(" {}", q.controller), q.generation));
    task.controller = last->controller;
    p.expect_x = last->final_x;
    p.expect_return = last->episode_return;
    p.expect_hash = last->learner_hash;
  }
  if (const rl::LearnerState* learner = io::find_learner(s, row.individual, task.controller)) task.learner = *learner;

  return p;
}

CheckedReplay checked_replay(const ReplayRequest& q, const std::function<void(const exp::Config&)>& before_replay,
                             const exp::PauseFlag* cancel) {
  const std::string& dir = q.trial_dir;
  CheckedReplay out;
  const PreparedReplay p = prepare_replay(q, before_replay);
  const runfolder::GenerationRow& row = p.row;
  const io::LoadedSnapshot& loaded = p.loaded;
  const io::TrialSnapshot& s = loaded.snapshot;
  const exp::Config& config = p.config;
  const exp::EvaluationTask& task = p.task;
  const int controllers = p.controllers, best_controller = p.best_controller;
  const float expect_x = p.expect_x;
  const double expect_return = p.expect_return;
  const std::uint64_t expect_hash = p.expect_hash;
  sim::initialize_box2d_globals();
  exp::Replay r = exp::replay_evaluation(task, config, q.every, cancel);
  const exp::EpisodeRecord& last = r.episodes.back();
  const std::string final_x = fmt::format("{}", last.final_x), ret = fmt::format("{}", last.episode_return),
                    hash = hex64(last.learner_hash);
  // Shortest round-trip decimals: equal text is equal bits (and any NaN matches "nan").
  const std::string row_fitness = fmt::format("{}", expect_x), row_return = fmt::format("{}", expect_return),
                    row_hash = hex64(expect_hash);
  const char* record = controllers > 1 ? "controllers.csv" : "generations.csv";
  const bool same_record = final_x == row_fitness && ret == row_return && hash == row_hash;
  // The gait measures, recomputed, against generations.csv's (the best controller's last episode):
  // checked where the file has them (version 2) and generations.csv reports this controller.
  const runfolder::Gait gait = exp::gait_cells(last.gait);
  const bool reported = controllers == 1 || q.controller < 0 || q.controller == best_controller;
  const bool gait_recorded = row.gait.falls >= 0 && row.gait.terminations >= 0;
  std::string gait_check, gait_caption;
  bool gait_same = true;
  if (!gait_recorded) {
    gait_check = "not checked: generations.csv has no gait columns (a version 1 file, written before erl2d measured gaits)";
    gait_caption = "not in generations.csv (version 1)";
  } else if (!reported) {
    gait_check = fmt::format("not checked: generations.csv holds the gait of controller {}, the best", best_controller);
    gait_caption = "not recorded for this controller";
  } else {
    const auto mine = gait_fields(gait), theirs = gait_fields(row.gait);
    std::string diff, both;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      both += fmt::format("{}{} {}", i ? ", " : "", mine[i].first, mine[i].second);
      if (mine[i].second != theirs[i].second)
        diff += fmt::format("{}{} {} (generations.csv {})", diff.empty() ? "" : ", ", mine[i].first, mine[i].second,
                            theirs[i].second);
    }
    gait_same = diff.empty();
    gait_check = gait_same ? fmt::format("equal to generations.csv bit for bit ({})", both)
                           : fmt::format("DIFFERENT from generations.csv: {}", diff);
    gait_caption = gait_same ? "equal to generations.csv bit for bit" : "DIFFERENT from generations.csv";
  }

  // The frames on the rollout's clock; where the environment was reset (a health rule's
  // termination), the frame after the reset starts a new environment episode.
  std::vector<std::vector<sim::LinkState>> poses;
  std::vector<int> steps;
  std::vector<std::size_t> resets, terminals;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const exp::ReplayFrame& f = r.frames[i];
    poses.push_back(f.links);
    steps.push_back(f.rollout_step);
    if (i > 0 && f.episode != r.frames[i - 1].episode) resets.push_back(i);
    if (f.terminated) terminals.push_back(i);
  }
  const std::string episodes_note =
      last.gait.terminations > 0
          ? fmt::format("the rollout of {} steps held {} environment episode{}: the health rule ended {} (a reset after "
                        "each); final x and return are the last complete one's",
                        config.env.episode_steps, resets.size() + 1, resets.size() ? "s" : "", last.gait.terminations)
          : "";
  out.caption = {
      fmt::format("generation {}, individual {} (parent {}, age {}; {} segments, {} motors): episode {} of {}",
                  q.generation, row.individual, row.parent, row.age, row.segments, row.motors, task.episodes,
                  task.episodes),
      fmt::format("final x {} m, return {:.1f}{}: {}", final_x, last.episode_return,
                  controllers > 1 ? fmt::format(", controller {} of {}", task.controller, controllers) : "",
                  same_record ? fmt::format("recomputed from the snapshot, equal to {} bit for bit", record)
                       : fmt::format("recomputed from the snapshot, DIFFERENT from {}", record)),
      fmt::format("gait: {} ({})", gait_text(last.gait), gait_caption),
      fmt::format("{} ({} seed {:016x})", dir, config_name(config.experiment.method), s.seed)};
  if (!episodes_note.empty()) out.caption.insert(out.caption.end() - 1, episodes_note);
  out.config = config;
  out.seed = s.seed;
  out.snapshot = loaded.path;
  out.row = row;
  out.controller = task.controller;
  out.controllers = controllers;
  out.episodes = task.episodes;
  out.final_x = final_x;
  out.episode_return = ret;
  out.learner_hash = hash;
  out.record_final_x = row_fitness;
  out.record_return = row_return;
  out.record_hash = row_hash;
  out.record = record;
  out.same_record = same_record;
  out.same_gait = gait_same;
  out.gait = gait_text(last.gait);
  out.gait_check = gait_check;
  out.episodes_note = episodes_note;
  out.poses = std::move(poses);
  out.steps = std::move(steps);
  out.resets = std::move(resets);
  out.terminals = std::move(terminals);
  out.replay = std::move(r);
  return out;
}

viz::EpisodeSvgOptions episode_options(const CheckedReplay& r) {
  viz::EpisodeSvgOptions opt;
  opt.seconds_per_step = r.config.sim.dt;
  opt.resets = r.resets;
  if (!r.terminals.empty()) opt.final_x = r.replay.episodes.back().final_x;  // the last complete episode's, not the cut one's
  opt.caption = r.caption;
  return opt;
}

std::string replay_svg(const CheckedReplay& r) {
  return viz::render_episode_svg(r.replay.model, r.poses, r.steps, episode_options(r));
}

}  // namespace erl2d::picture
