// erl2d replay RUN_DIR --generation G [--individual I] [-o episode.svg]: an individual's last
// episode of generation G, recomputed from the snapshot of the start of G (not from recorded
// positions), drawn as an animated SVG. The recomputed final x, return and learner hash must
// equal generations.csv bit for bit: the output says so, and the exit status is 1 if not.
// Without -o it writes out/walk_genG.svg (out/ is ignored by git); the output's folder is created.
// With several controllers per body it replays the individual's best controller (the one
// generations.csv reports), or --controller K, checked against its last row of controllers.csv.
// The episode's gait measures are recomputed too and checked against generations.csv's gait
// columns where the file has them (version 2). --strip draws a film strip instead (PNG, PDF or
// SVG, default out/strip_genG.png): --frames N panels at even times (default 8), or one every
// --interval seconds, from --from seconds on (default 0). With a terminating health rule the replayed rollout can hold several
// environment episodes (a reset after each termination): the pictures mark every reset.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/figure_files.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "draw/svg_canvas.h"
#include "picture/checked_replay.h"
#include "picture/figure_bytes.h"
#include "picture/trial_folder.h"
#include "io/snapshot_file.h"
#include "raster/cairo_canvas.h"
#include "raster/video.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/controller_row.h"
#include "runfolder/table_file.h"
#include "runfolder/trial_files.h"
#include "viz/episode_frame.h"
#include "viz/episode_strip.h"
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
  bool strip = false;  // a film strip (PNG, PDF or SVG) instead of the animation
  int frames = 8;      // the strip's panels
  double interval = 0; // > 0: the strip's panels this many seconds apart
  double from = 0;     // the strip's first panel, seconds into the episode
  // Which of the options the command line gave (combinations are checked before the replay).
  bool every_given = false, frames_given = false, interval_given = false, from_given = false;
};

// The options that only make sense together, checked before the replay's seconds.
void check_combination(const ReplayArgs& a) {
  const std::string ext = lowercase_extension(a.out);
  if (a.strip) {
    if (ext != ".png" && ext != ".pdf" && ext != ".svg")
      throw InputError(fmt::format("-o {}: --strip writes a picture: .png, .pdf or .svg (a video is -o walk.mp4 or "
                                   "walk.gif without --strip)", a.out));
    if (a.every_given)
      throw InputError("--every: sets the animated SVG's or the video's frame rate; a --strip's panels are set by "
                       "--frames N or --interval SECONDS");
    if (a.interval_given && !(a.interval > 0 && std::isfinite(a.interval)))
      throw InputError(fmt::format("--interval {}: must be a number of seconds > 0", a.interval));
    if (a.from_given && !(a.from >= 0 && std::isfinite(a.from)))
      throw InputError(fmt::format("--from {}: must be a number of seconds >= 0", a.from));
  } else {
    if (a.frames_given || a.interval_given || a.from_given)
      throw InputError(fmt::format("{}: sets a film strip's panels; add --strip (-o strip.png, .pdf or .svg)",
                                   a.frames_given ? "--frames" : a.interval_given ? "--interval" : "--from"));
    if (ext == ".png" || ext == ".pdf")
      throw InputError(fmt::format("-o {}: a PNG or PDF of the episode is a film strip: add --strip (the animation "
                                   "is .svg, a video .mp4 or .gif)", a.out));
    // Any other name would hold an animated SVG under a name that says otherwise.
    if (!a.out.empty() && ext != ".svg" && ext != ".mp4" && ext != ".gif")
      throw InputError(fmt::format("-o {}: replay writes an animated .svg, a video .mp4 or .gif, or with --strip a "
                                   "picture .png, .pdf or .svg; name the file with one of those endings", a.out));
  }
}

// The rollout steps the strip's panels show, from --from seconds (default 0) on: --frames N at
// even times from there to the rollout's end (N = 1: its end), or every --interval seconds (N of
// them with --frames, else as many as fit).
std::vector<int> strip_targets(const ReplayArgs& a, int total, double dt) {
  std::vector<int> out;
  if (a.from / dt >= total - 0.5)  // compared in double: a huge --from must not wrap as an int
    throw InputError(fmt::format("--from {}: at or past the episode's end ({} s)", a.from,
                                 viz::strip_seconds(total * dt)));
  const int first = static_cast<int>(std::lround(a.from / dt));
  const int span = total - first;
  if (a.interval_given) {
    const double every = a.interval / dt;
    if (every < 0.5)
      throw InputError(fmt::format("--interval {}: shorter than one step ({} s)", a.interval, dt));
    const int fit = static_cast<int>(std::floor(span / every + 1e-9)) + 1;
    const int n = a.frames_given ? a.frames : fit;
    if (n > fit)
      throw InputError(fmt::format("--interval {} --frames {}: the last panel at {} s is past the episode's end ({} s)",
                                   a.interval, a.frames, a.from + a.interval * (n - 1), viz::strip_seconds(total * dt)));
    if (n > 50)
      throw InputError(fmt::format("--interval {}: {} panels (at most 50; give --frames N or a longer interval)",
                                   a.interval, n));
    for (int i = 0; i < n; ++i) out.push_back(first + static_cast<int>(std::lround(i * every)));
  } else if (a.frames == 1) {
    out.push_back(a.from_given ? first : total);  // one panel: at --from, else the end
  } else {
    for (int i = 0; i < a.frames; ++i)
      out.push_back(first + static_cast<int>(std::lround(static_cast<double>(i) * span / (a.frames - 1))));
  }
  return out;
}

int run_replay(ReplayArgs a) {
  if (a.out.empty()) a.out = a.strip ? fmt::format("out/strip_gen{}.png", a.generation) : "";
  check_combination(a);
  a.out = picture_path(a.out, fmt::format("walk_gen{}.svg", a.generation));
  raster::VideoFormat format{};
  const bool video = !a.strip && raster::video_format_of(a.out, format);
  if (video) raster::require_ffmpeg(a.out);  // before the replay's seconds, not after
  const std::string dir = picture::resolve_trial_folder(a.dir, a.trial);
  // A strip picks its panels' steps from every step of the episode; a bad --interval is refused
  // before the replay's seconds.
  const picture::CheckedReplay r = picture::checked_replay(
      {dir, a.generation, a.individual, a.controller, a.strip ? 1 : a.every}, [&](const exp::Config& config) {
        if (a.strip) strip_targets(a, config.env.episode_steps, config.sim.dt);
      });
  const exp::Config& config = r.config;
  const std::vector<std::vector<sim::LinkState>>& poses = r.poses;
  const std::vector<int>& steps = r.steps;
  const viz::EpisodeSvgOptions opt = picture::episode_options(r);
  std::string what = "animated SVG";
  if (a.strip) {
    const std::vector<int> targets = strip_targets(a, steps.back(), config.sim.dt);
    const std::vector<std::size_t> picks = viz::strip_frames(steps, targets);
    viz::StripOptions so;
    so.seconds_per_step = config.sim.dt;
    so.caption = opt.caption;
    so.resets = r.resets;
    so.terminals = r.terminals;
    const viz::StripSize size = viz::episode_strip_size(r.replay.model, poses, picks, so);
    const auto drawing = [&](draw::Canvas& c) { viz::draw_episode_strip(c, r.replay.model, poses, steps, picks, so); };
    const std::string ext = lowercase_extension(a.out);
    if (ext == ".png") {
      write_file_atomically(a.out, raster::render_png(size.width, size.height, drawing, picture::kPngScale));
      what = fmt::format("film strip, PNG {:.0f}x{:.0f}", std::round(size.width * picture::kPngScale),
                         std::round(size.height * picture::kPngScale));
    } else if (ext == ".pdf") {
      write_file_atomically(a.out, raster::render_pdf(size.width, size.height, drawing));
      what = fmt::format("film strip, PDF {:.0f}x{:.0f} pt", size.width, size.height);
    } else {
      draw::SvgCanvas canvas(size.width, size.height, opt.caption.front());
      drawing(canvas);
      write_file_atomically(a.out, canvas.finish());
      what = fmt::format("film strip, SVG {:.0f}x{:.0f}", size.width, size.height);
    }
    std::string times;
    for (const std::size_t p : picks)
      times += fmt::format("{}{}", times.empty() ? "" : ", ", viz::strip_seconds(steps[p] * config.sim.dt));
    what += fmt::format(", {} frames at t = {} s", picks.size(), times);
  } else if (video) {
    // One video frame per `every` simulated steps, in real time: at rollout step g the pose last
    // recorded at or before g. Without resets that is every recorded pose; with them, the
    // terminal poses and restarts recorded off the grid are shown from the next grid step on, so
    // the video keeps the simulated clock.
    std::vector<std::size_t> shown;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const bool last = i + 1 == steps.size();
      if ((steps[i] % a.every == 0 || last) && (last || steps[i + 1] != steps[i])) shown.push_back(i);
    }
    const viz::FrameSize size = viz::episode_frame_size(r.replay.model, poses, opt);
    const double fps = 1.0 / (static_cast<double>(a.every) * static_cast<double>(config.sim.dt));
    raster::FrameCanvas canvas(size.width, size.height);
    raster::encode_video({a.out, format, size.width, size.height, fps}, static_cast<int>(shown.size()),
                         [&](int i) -> std::span<const std::uint8_t> {
                           return canvas.render([&](draw::Canvas& c) {
                             viz::draw_episode_frame(c, r.replay.model, poses, steps, shown[static_cast<std::size_t>(i)], opt);
                           });
                         });
    what = fmt::format("{} video, {}x{}, {} frames at {:.2f} fps", format == raster::VideoFormat::kMp4 ? "MP4" : "GIF",
                       size.width, size.height, shown.size(), fps);
  } else {
    write_file_atomically(a.out, picture::replay_svg(r));
  }

  fmt::print("replayed generation {} individual {}{} from {}: {} episodes, the last recorded every {} steps ({} frames)\n",
             a.generation, r.row.individual,
             r.controllers > 1 ? fmt::format(" controller {} ({})", r.controller,
                                             a.controller < 0 ? "its best" : "as asked")
                               : "",
             r.snapshot, r.episodes, a.strip ? 1 : a.every, r.replay.frames.size());
  fmt::print("  final x      {} m ({} {})\n  return       {} ({} {})\n"
             "  learner hash {} ({} {})\n",
             r.final_x, r.record, r.record_final_x, r.episode_return, r.record, r.record_return, r.learner_hash,
             r.record, r.record_hash);
  fmt::print("  gait         {}\n               {}\n", r.gait, r.gait_check);
  if (!r.episodes_note.empty()) {
    std::string at;
    for (const std::size_t i : r.resets) at += fmt::format("{}{}", at.empty() ? "" : ", ", viz::strip_seconds(steps[i] * config.sim.dt));
    fmt::print("  resets       {}; reset at t = {} s\n", r.episodes_note, at.empty() ? "(none: the last step)" : at);
  }
  fmt::print("{}\nwrote {} ({})\n",
             r.same() ? "bit-identical: the recomputed episode equals the trial's record"
                  : "MISMATCH: the recomputed episode differs from the trial's record (another build or machine "
                    "that computes other bits? see tools/cross-check)",
             a.out, what);
  return r.same() ? 0 : 1;
}

}  // namespace

Run setup_replay(CLI::App& sub) {
  auto a = std::make_shared<ReplayArgs>();
  sub.add_option("run", a->dir, "Trial folder (or a run folder with --trial)")->required();
  add_decimal_option(sub, "--generation", a->generation, "Generation whose evaluation is replayed", 0, 1000000)
      ->required();
  add_decimal_option(sub, "--individual", a->individual, "Individual id (default: the generation's best)",
                     std::int64_t{0}, std::numeric_limits<std::int64_t>::max());
  sub.add_option("-o,--output", a->out, "Output: an animated SVG, or a video when it ends in .mp4 or .gif (needs ffmpeg); default out/walk_genG.svg; with --strip .png, .pdf or .svg");
  add_decimal_option(sub, "--controller", a->controller,
                     "With several controllers per body: which one (default: the individual's best)", 0, 15);
  add_decimal_option(sub, "--trial", a->trial, "Trial index when RUN is a run folder (default 0)", 0, 99);
  CLI::Option* every = add_decimal_option(sub, "--every", a->every, "Record a frame every K steps (default 4)", 1, 1000);
  sub.add_flag("--strip", a->strip,
               "Draw a film strip (frames side by side on one scale, with times and the torso's x) as -o strip.png, "
               ".pdf or .svg (default out/strip_genG.png)");
  CLI::Option* frames = add_decimal_option(sub, "--frames", a->frames,
                                           "With --strip: how many frames, at even times from --from (default 0) to the end (default 8)", 1, 50);
  CLI::Option* interval = sub.add_option("--interval", a->interval,
                                         "With --strip: a frame every SECONDS of simulated time from --from (with --frames N: N of them)")
                              ->type_name("SECONDS");
  CLI::Option* from = sub.add_option("--from", a->from,
                                     "With --strip: the first frame at SECONDS of simulated time (default 0)")
                          ->type_name("SECONDS");
  return [a, every, frames, interval, from] {
    a->from_given = from->count() > 0;
    a->every_given = every->count() > 0;
    a->frames_given = frames->count() > 0;
    a->interval_given = interval->count() > 0;
    return run_replay(*a);
  };
}

}  // namespace erl2d::cli
