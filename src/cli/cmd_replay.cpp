// erl2d replay RUN_DIR --generation G [--individual I] [-o episode.svg]: an individual's last
// episode of generation G, recomputed from the snapshot of the start of G (not from recorded
// positions), drawn as an animated SVG. The recomputed final x, return and learner hash must
// equal generations.csv bit for bit: the output says so, and the exit status is 1 if not.
// Without -o it writes out/walk_genG.svg (out/ is ignored by git); the output's folder is created.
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
  for (const auto& [id, learner] : s.learners)
    if (id == row.individual) task.learner = learner;

  sim::initialize_box2d_globals();
  const exp::Replay r = exp::replay_evaluation(task, config, a.every);
  const exp::EpisodeRecord& last = r.episodes.back();
  const std::string final_x = fmt::format("{}", last.final_x), ret = fmt::format("{}", last.episode_return),
                    hash = hex64(last.learner_hash);
  // Shortest round-trip decimals: equal text is equal bits (and any NaN matches "nan").
  const std::string row_fitness = fmt::format("{}", row.fitness), row_return = fmt::format("{}", row.last_return),
                    row_hash = hex64(row.learner_hash);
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
      fmt::format("final x {} m, return {:.1f}: {}", final_x, last.episode_return,
                  same ? "recomputed from the snapshot, equal to generations.csv bit for bit"
                       : "recomputed from the snapshot, DIFFERENT from generations.csv"),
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

  fmt::print("replayed generation {} individual {} from {}: {} episodes, the last recorded every {} steps ({} frames)\n",
             a.generation, row.individual, loaded.path, task.episodes, a.every, r.frames.size());
  fmt::print("  final x      {} m (generations.csv {})\n  return       {} (generations.csv {})\n"
             "  learner hash {} (generations.csv {})\n",
             final_x, row_fitness, ret, row_return, hash, row_hash);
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
  add_decimal_option(sub, "--trial", a->trial, "Trial index when RUN is a run folder (default 0)", 0, 99);
  add_decimal_option(sub, "--every", a->every, "Record a frame every K steps (default 4)", 1, 1000);
  return [a] { return run_replay(*a); };
}

}  // namespace erl2d::cli
