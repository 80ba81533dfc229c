#include "golden/trial_golden.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "golden/golden_text.h"
#include "runfolder/controller_row.h"
#include "runfolder/table_file.h"
#include "runfolder/episode_row.h"
#include "runfolder/generation_row.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"

namespace erl2d::golden {
namespace {

namespace fs = std::filesystem;


Section trials_section() {
  return {"trials", {{"trial", Kind::kInt, true}, {"method", Kind::kText}, {"seed", Kind::kHash},
                     {"config_hash", Kind::kHash}}, {}, {}};
}
Section generations_section() {
  return {"generations", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true},
                          {"individual", Kind::kInt, true}, {"parent", Kind::kInt}, {"age", Kind::kInt},
                          {"segments", Kind::kInt}, {"motors", Kind::kInt}, {"fitness", Kind::kF32},
                          {"last_return", Kind::kF64}, {"morphology_hash", Kind::kHash}, {"learner_hash", Kind::kHash}},
          {}, {}};
}
Section episodes_section() {
  return {"episodes", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true}, {"individual", Kind::kInt, true},
                       {"episode", Kind::kInt, true}, {"final_x", Kind::kF32}, {"episode_return", Kind::kF64},
                       {"learner_hash", Kind::kHash}},
          {}, {}};
}

// Only in goldens of trials with several controllers per body (controllers.csv).
Section controllers_section() {
  return {"controllers", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true},
                          {"individual", Kind::kInt, true}, {"controller", Kind::kInt, true},
                          {"episode", Kind::kInt, true}, {"final_x", Kind::kF32}, {"episode_return", Kind::kF64},
                          {"learner_hash", Kind::kHash}, {"best", Kind::kInt}},
          {}, {}};
}

// Only in goldens of trials whose episodes.csv has the gait measures (erl2d since the gait
// measures; goldens made before them have no [gait] and are compared without it).
Section gait_section() {
  return {"gait", {{"trial", Kind::kInt, true}, {"generation", Kind::kInt, true}, {"individual", Kind::kInt, true},
                   {"episode", Kind::kInt, true}, {"torso_height", Kind::kF64}, {"torso_contact", Kind::kF64},
                   {"upright", Kind::kF64}, {"falls", Kind::kInt}, {"terminations", Kind::kInt}},
          {}, {}};
}

using runfolder::read_table;

}  // namespace

runfolder::ParsedTable<runfolder::GenerationRow> read_generations_table(const std::string& file) {
  return read_table<runfolder::GenerationRow>(file);
}

void add_generation_rows(Section& gens, int trial, const runfolder::ParsedTable<runfolder::GenerationRow>& t) {
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const runfolder::GenerationRow& r = t.rows[i];
    gens.add({int_cell(trial), int_cell(r.generation), int_cell(static_cast<std::int64_t>(r.individual)),
              int_cell(r.parent), int_cell(r.age), int_cell(r.segments), int_cell(r.motors), f32_cell(r.fitness),
              f64_cell(r.last_return), hash_cell(r.morphology_hash), hash_cell(r.learner_hash)});
    gens.lines.push_back(t.lines[i]);
  }
}

namespace {

// "compiler; flags" as io::build_fingerprint() writes it, from the manifest's fields.
std::string manifest_build(const runfolder::Manifest& m) {
  return m.compiler.value_or("?") + "; " + m.flags.value_or("?");
}

void read_trial(const fs::path& dir, GoldenFile& g) {
  const std::string manifest_path = (dir / runfolder::kManifestFile).string();
  const runfolder::Manifest m = runfolder::read_manifest(manifest_path);
  Cell seed, hash;
  std::string seed_text = m.seed;
  std::transform(seed_text.begin(), seed_text.end(), seed_text.begin(), [](unsigned char c) { return std::tolower(c); });
  parse_cell(seed_text, Kind::kHash, seed);
  if (!parse_cell(m.config_hash, Kind::kHash, hash))
    throw InputError(located(manifest_path, 0, "no config_hash of 16 lower-case hex digits"));
  g.section("trials").add({int_cell(m.trial), text_cell(m.method), seed, hash});
  if (g.meta_value("build").empty()) g.set_meta("build", manifest_build(m));
  // The erl2d commit that computed the trial (provenance only: verification compares sections,
  // never metadata; goldens from before this line have none).
  if (g.meta_value("commit").empty() && !m.git_commit.empty()) g.set_meta("commit", m.git_commit);
  add_generation_rows(g.section("generations"), m.trial,
                      read_generations_table((dir / runfolder::kGenerationsFile).string()));
  Section& eps = g.section("episodes");
  const auto episodes = read_table<runfolder::EpisodeRow>((dir / runfolder::kEpisodesFile).string());
  for (std::size_t i = 0; i < episodes.rows.size(); ++i) {
    const runfolder::EpisodeRow& r = episodes.rows[i];
    eps.add({int_cell(m.trial), int_cell(r.generation), int_cell(static_cast<std::int64_t>(r.individual)),
             int_cell(static_cast<std::int64_t>(r.episode)), f32_cell(r.final_x), f64_cell(r.episode_return),
             hash_cell(r.learner_hash)});
    eps.lines.push_back(episodes.lines[i]);
  }
  if (episodes.version >= 2) {  // the gait measures: in episodes.csv since its version 2
    Section& gait = g.section("gait");
    for (std::size_t i = 0; i < episodes.rows.size(); ++i) {
      const runfolder::EpisodeRow& r = episodes.rows[i];
      gait.add({int_cell(m.trial), int_cell(r.generation), int_cell(static_cast<std::int64_t>(r.individual)),
                int_cell(static_cast<std::int64_t>(r.episode)), f64_cell(r.gait.torso_height),
                f64_cell(r.gait.torso_contact), f64_cell(r.gait.upright), int_cell(r.gait.falls),
                int_cell(r.gait.terminations)});
      gait.lines.push_back(episodes.lines[i]);
    }
  }
  const fs::path controllers = dir / runfolder::kControllersFile;
  if (std::error_code ec; !fs::exists(controllers, ec)) return;  // one controller per body
  Section& ctl = g.section("controllers");
  const auto rows = read_table<runfolder::ControllerRow>(controllers.string());
  for (std::size_t i = 0; i < rows.rows.size(); ++i) {
    const runfolder::ControllerRow& r = rows.rows[i];
    ctl.add({int_cell(m.trial), int_cell(r.generation), int_cell(static_cast<std::int64_t>(r.individual)),
             int_cell(r.controller), int_cell(static_cast<std::int64_t>(r.episode)), f32_cell(r.final_x),
             f64_cell(r.episode_return), hash_cell(r.learner_hash), int_cell(r.best)});
    ctl.lines.push_back(rows.lines[i]);
  }
}

}  // namespace

GoldenFile trial_golden_shape() {
  GoldenFile g;
  g.name = "trial";
  g.sections = {trials_section(), generations_section(), episodes_section(), controllers_section(), gait_section()};
  g.optional_from = 3;  // [controllers]: trials with several controllers per body only; [gait]: runs with gait measures
  return g;
}

GoldenFile read_run(const std::string& run_dir, const std::string& command) {
  GoldenFile g = trial_golden_shape();
  g.set_meta("what", "per trial its seed and config hash; per generation every individual's row of generations.csv; "
                     "per episode its row of episodes.csv (docs/experiments.md)");
  g.set_meta("command", command.empty() ? "(not recorded)" : command);
  std::vector<fs::path> trials;
  if (runfolder::is_trial_folder(run_dir)) {
    trials.push_back(run_dir);
  } else {
    std::error_code ec;
    if (!fs::is_directory(run_dir, ec))
      throw InputError(fmt::format("{}: no such folder (expected a run folder or a trial folder)", run_dir));
    for (const std::string& t : runfolder::trial_folders_in(run_dir)) trials.push_back(t);
    if (trials.empty())
      throw InputError(fmt::format("{}: neither a trial folder (no manifest.json) nor a run folder (no trial_KK "
                                   "folders)", run_dir));
  }
  g.set_meta("build", "");
  for (const fs::path& t : trials) read_trial(t, g);
  if (!g.section("controllers").rows.empty())  // only then: one-controller goldens keep their text
    g.set_meta("what", g.meta_value("what") + "; per episode of every controller its row of controllers.csv "
                                              "(several controllers per body)");
  if (!g.section("gait").rows.empty())
    g.set_meta("what", g.meta_value("what") + "; per episode its gait measures (episodes.csv)");
  return g;
}

}  // namespace erl2d::golden
