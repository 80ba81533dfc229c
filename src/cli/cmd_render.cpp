// erl2d render MORPH [-o out.svg]: a picture of the body at rest (default out/NAME.svg).
// erl2d render RUN_DIR --generation G [-o sheet.svg]: every body of generation G in a grid (a
// contact sheet), each with its id, fitness, segments; the generation's best framed (default
// out/sheet_genG.svg). The output's folder is created.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "cli/figure_files.h"
#include "core/error.h"
#include "core/file_io.h"
#include "morph/morphology.h"
#include "picture/generation_sheet.h"
#include "picture/trial_folder.h"
#include "viz/body_svg.h"

namespace erl2d::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string morph;
  std::string config;
  std::string out;
  bool no_labels = false;
  int generation = -1;  // >= 0: contact sheet of that generation (morph is then a trial or run folder)
  int trial = 0;
  int columns = 5;
};

int run_sheet(const RenderArgs& a) {
  const std::string dir = picture::resolve_trial_folder(a.morph, a.trial);
  const picture::GenerationSheet sheet = picture::generation_sheet(dir, a.generation, a.columns);
  write_file_atomically(a.out, sheet.svg);
  fmt::print("wrote {} (generation {}: {} bodies, best #{} with fitness {} m)\n", a.out, a.generation, sheet.bodies,
             sheet.best, sheet.best_fitness);
  return 0;
}

int run_render(RenderArgs a) {
  const bool folder = fs::is_directory(a.morph);
  if (folder != (a.generation >= 0))
    throw InputError(folder ? fmt::format("{} is a folder: give --generation G to draw that generation", a.morph)
                            : fmt::format("--generation draws a trial folder's generation; {} is a file", a.morph));
  // render draws SVG only: another ending would hold SVG under a name that says otherwise.
  if (!a.out.empty() && lowercase_extension(a.out) != ".svg")
    throw InputError(fmt::format("-o {}: render writes SVG; name the file NAME.svg (PNG and PDF pictures of a run "
                                 "are erl2d report's figures and erl2d replay --strip's film strips)", a.out));
  a.out = picture_path(a.out, folder ? fmt::format("sheet_gen{}.svg", a.generation)
                                     : fs::path(a.morph).stem().string() + ".svg");
  if (folder) return run_sheet(a);
  auto body = load_body(a.morph, a.config);
  viz::SvgOptions opt;
  opt.labels = !a.no_labels;
  opt.title = body->morphology.model;
  write_file_atomically(a.out, viz::render_rest_svg(body->model, opt));
  fmt::print("wrote {} ({} segments in {} links, {} hinges, {} motors)\n", a.out,
             morph::count_segments(body->morphology.root), body->model.links.size(), body->model.joints.size(),
             body->model.motors.size());
  return 0;
}

}  // namespace

Run setup_render(CLI::App& sub) {
  auto a = std::make_shared<RenderArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF), or a trial/run folder with --generation")
      ->required();
  sub.add_option("-o,--output", a->out,
                 "SVG file to write (default out/sheet_genG.svg for a generation, out/NAME.svg for a body)");
  sub.add_flag("--no-labels", a->no_labels, "Draw shapes and hinges only");
  add_decimal_option(sub, "--generation", a->generation, "Contact sheet of this generation of a trial folder", 0,
                     1000000);
  add_decimal_option(sub, "--trial", a->trial, "Trial index when the folder is a run folder (default 0)", 0, 99);
  add_decimal_option(sub, "--columns", a->columns, "Bodies per row of the contact sheet (default 5)", 1, 50);
  add_config_option(sub, a->config);
  return [a] { return run_render(*a); };
}

}  // namespace erl2d::cli
