// erl2d replay RUN_DIR --generation G [--individual I] [-o episode.svg]: an individual's last
// episode of generation G, recomputed from the snapshot of the start of G (not from recorded
// positions), drawn as an animated SVG. The recomputed final x, return and learner hash must
// equal generations.csv bit for bit: the output says so, and the exit status is 1 if not.
// Without -o it writes out/walk_genG.svg (out/ is ignored by git); the output's folder is created.
// With several controllers per body it replays the individual's best controller (the one
// generations.csv reports), or --controller K, checked against its last row of controllers.csv.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/trial_folder.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "exp/replay.h"
#include "io/snapshot_file.h"
#include "raster/cairo_canvas.h"
#include "raster/video.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/controller_row.h"
#include "runfolder/csv_table.h"
#include "runfolder/trial_files.h"
#include "viz/episode_frame.h"
#include "viz/episode_svg.h"

namespace erl2d::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string dir;
  std::string out;
  int generation = 0;
  std::int64_t individual = -1;  // -1: the generation's best
  int controller = -1;           // -1: the individual's best controller (the only one when K = 1)
  int trial = 0;
  int every = 4;
};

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

int run_replay(ReplayArgs a) {
  a.out = picture_path(a.out, fmt::format("walk_gen{}.svg", a.generation));
  raster::VideoFormat format{};
  const bool video = raster::video_format_of(a.out, format);
  if (video) raster::require_ffmpeg(a.out);  // before the replay's seconds, not after
  const std::string dir = resolve_trial_folder(a.dir, a.trial);
  const std::vector<runfolder::GenerationRow> rows = generation_rows(dir, a.generation);
  std::size_t which = runfolder::best_of_generation(rows);
  if (a.individual >= 0) {
    which = rows.size();
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].individual == static_cast<std::uint64_t>(a.individual)) which = i;
    if (which == rows.size())
      throw InputError(fmt::format("{}: individual {} is not in generation {}", dir, a.individual, a.generation));
  }
  const runfolder::GenerationRow& row = rows[which];
  const io::LoadedSnapshot loaded = snapshot_at_start_of(dir, a.generation);
  const io::TrialSnapshot& s = loaded.snapshot;
  const exp::Config config = exp::parse_config(s.config_toml, (fs::path(dir) / runfolder::kConfigFile).string());

  exp::EvaluationTask task;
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
  if (a.controller >= controllers)
    throw InputError(fmt::format("--controller {}: the trial has {} controller{} per body (0 to {})", a.controller,
                                 controllers, controllers == 1 ? "" : "s", controllers - 1));
  float expect_x = row.fitness;
  double expect_return = row.last_return;
  std::uint64_t expect_hash = row.learner_hash;
  task.controller = 0;
  if (controllers > 1) {
    const std::string file = (fs::path(dir) / runfolder::kControllersFile).string();
    const auto table = runfolder::parse_table<runfolder::ControllerRow>(read_file(file, 256u << 20, "results file"), file);
    const runfolder::ControllerRow* last = nullptr;  // the chosen controller's last episode of the generation
    for (const runfolder::ControllerRow& c : table.rows) {
      if (c.generation != a.generation || c.individual != row.individual) continue;
      if (a.controller < 0 ? c.best == 1 : c.controller == a.controller) last = &c;
    }
    if (!last)
      throw InputError(fmt::format("{}: no row of individual {}'s controller{} in generation {}", file, row.individual,
                                   a.controller < 0 ? "s" : fmt::format(" {}", a.controller), a.generation));
    task.controller = last->controller;
    expect_x = last->final_x;
    expect_return = last->episode_return;
    expect_hash = last->learner_hash;
  }
  if (task.controller == 0) {
    for (const auto& [id, learner] : s.learners)
      if (id == row.individual) task.learner = learner;
  } else {
    for (const io::ControllerLearner& c : s.controller_learners)
      if (c.individual == row.individual && c.controller == task.controller) task.learner = c.learner;
  }

  sim::initialize_box2d_globals();
  const exp::Replay r = exp::replay_evaluation(task, config, a.every);
  const exp::EpisodeRecord& last = r.episodes.back();
  const std::string final_x = fmt::format("{}", last.final_x), ret = fmt::format("{}", last.episode_return),
                    hash = hex64(last.learner_hash);
  // Shortest round-trip decimals: equal text is equal bits (and any NaN matches "nan").
  const std::string row_fitness = fmt::format("{}", expect_x), row_return = fmt::format("{}", expect_return),
                    row_hash = hex64(expect_hash);
  const char* record = controllers > 1 ? "controllers.csv" : "generations.csv";
  const bool same = final_x == row_fitness && ret == row_return && hash == row_hash;

  std::vector<std::vector<sim::LinkState>> poses;
  std::vector<int> steps;
  for (const exp::ReplayFrame& f : r.frames) {
    poses.push_back(f.links);
    steps.push_back(f.step);
  }
  viz::EpisodeSvgOptions opt;
  opt.seconds_per_step = config.sim.dt;
  opt.caption = {
      fmt::format("generation {}, individual {} (parent {}, age {}; {} segments, {} motors): episode {} of {}",
                  a.generation, row.individual, row.parent, row.age, row.segments, row.motors, task.episodes,
                  task.episodes),
      fmt::format("final x {} m, return {:.1f}{}: {}", final_x, last.episode_return,
                  controllers > 1 ? fmt::format(", controller {} of {}", task.controller, controllers) : "",
                  same ? fmt::format("recomputed from the snapshot, equal to {} bit for bit", record)
                       : fmt::format("recomputed from the snapshot, DIFFERENT from {}", record)),
      fmt::format("{} ({} seed {:016x})", dir, config_name(config.experiment.method), s.seed)};
  std::string what = "animated SVG";
  if (video) {
    // One frame per recorded pose, played in real time: `every` simulated steps per frame.
    const viz::FrameSize size = viz::episode_frame_size(r.model, poses, opt);
    const double fps = 1.0 / (static_cast<double>(a.every) * static_cast<double>(config.sim.dt));
    raster::FrameCanvas canvas(size.width, size.height);
    raster::encode_video({a.out, format, size.width, size.height, fps}, static_cast<int>(poses.size()),
                         [&](int i) -> std::span<const std::uint8_t> {
                           return canvas.render([&](draw::Canvas& c) {
                             viz::draw_episode_frame(c, r.model, poses, steps, static_cast<std::size_t>(i), opt);
                           });
                         });
    what = fmt::format("{} video, {}x{}, {} frames at {:.2f} fps", format == raster::VideoFormat::kMp4 ? "MP4" : "GIF",
                       size.width, size.height, poses.size(), fps);
  } else {
    write_file_atomically(a.out, viz::render_episode_svg(r.model, poses, steps, opt));
  }

  fmt::print("replayed generation {} individual {}{} from {}: {} episodes, the last recorded every {} steps ({} frames)\n",
             a.generation, row.individual,
             controllers > 1 ? fmt::format(" controller {} ({})", task.controller,
                                           a.controller < 0 ? "its best" : "as asked")
                             : "",
             loaded.path, task.episodes, a.every, r.frames.size());
  fmt::print("  final x      {} m ({} {})\n  return       {} ({} {})\n"
             "  learner hash {} ({} {})\n",
             final_x, record, row_fitness, ret, record, row_return, hash, record, row_hash);
  fmt::print("{}\nwrote {} ({})\n",
             same ? "bit-identical: the recomputed episode equals the trial's record"
                  : "MISMATCH: the recomputed episode differs from the trial's record (another build or machine "
                    "that computes other bits? see tools/cross-check)",
             a.out, what);
  return same ? 0 : 1;
}

}  // namespace

Run setup_replay(CLI::App& sub) {
  auto a = std::make_shared<ReplayArgs>();
  sub.add_option("run", a->dir, "Trial folder (or a run folder with --trial)")->required();
  add_decimal_option(sub, "--generation", a->generation, "Generation whose evaluation is replayed", 0, 1000000)
      ->required();
  add_decimal_option(sub, "--individual", a->individual, "Individual id (default: the generation's best)",
                     std::int64_t{0}, std::numeric_limits<std::int64_t>::max());
  sub.add_option("-o,--output", a->out, "Output: an animated SVG, or a video when it ends in .mp4 or .gif (needs ffmpeg); default out/walk_genG.svg");
  add_decimal_option(sub, "--controller", a->controller,
                     "With several controllers per body: which one (default: the individual's best)", 0, 15);
  add_decimal_option(sub, "--trial", a->trial, "Trial index when RUN is a run folder (default 0)", 0, 99);
  add_decimal_option(sub, "--every", a->every, "Record a frame every K steps (default 4)", 1, 1000);
  return [a] { return run_replay(*a); };
}

}  // namespace erl2d::cli
