#include "picture/generation_sheet.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "exp/config.h"
#include "morph/mjcf_reader.h"
#include "picture/trial_folder.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/manifest.h"
#include "runfolder/trial_files.h"
#include "viz/body_svg.h"
#include "viz/contact_sheet.h"

namespace erl2d::picture {

namespace fs = std::filesystem;

namespace {

// The trial's seed keys its rough terrain (the ground a body stands on).
std::uint64_t trial_seed(const std::string& dir) {
  return std::stoull(runfolder::read_manifest((fs::path(dir) / runfolder::kManifestFile).string()).seed, nullptr, 16);
}

}  // namespace

GenerationSheet generation_sheet(const std::string& dir, int g, int columns) {
  const exp::Config config = trial_config(dir);
  const std::vector<runfolder::GenerationRow> rows = generation_rows(dir, g);
  const std::size_t best = runfolder::best_of_generation(rows);
  const std::uint64_t seed = trial_seed(dir);
  std::vector<std::unique_ptr<sim::Model>> models;
  std::vector<viz::SheetCell> cells;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const runfolder::GenerationRow& r = rows[i];
    const std::string file = (fs::path(dir) / r.morphology_file).string();
    models.push_back(std::make_unique<sim::Model>(sim::compile(morph::read_morphology(file, config.morph), config.sim, seed)));
    viz::SheetCell c;
    c.model = models.back().get();
    c.lines = {fmt::format("#{}{}", r.individual, i == best ? "  (best)" : ""),
               fmt::format("fitness {} m", r.fitness),
               fmt::format("{} segments, {} motors", r.segments, r.motors),
               r.parent == -1 ? fmt::format("age {}, initial body", r.age)
                                : fmt::format("age {}, parent #{}", r.age, r.parent)};
    c.highlight = i == best;
    cells.push_back(std::move(c));
  }
  const std::string title = fmt::format("generation {} of {} ({}, {} individuals)", g, dir,
                                        config_name(config.experiment.method), rows.size());
  return {viz::render_contact_sheet(cells, title, columns), rows.size(), rows[best].individual, rows[best].fitness};
}

std::string individual_body_svg(const std::string& dir, const runfolder::GenerationRow& row, const std::string& title) {
  const exp::Config config = trial_config(dir);
  const sim::Model model = sim::compile(
      morph::read_morphology((fs::path(dir) / row.morphology_file).string(), config.morph), config.sim, trial_seed(dir));
  viz::SvgOptions opt;
  opt.title = title;
  return viz::render_rest_svg(model, opt);
}

}  // namespace erl2d::picture
