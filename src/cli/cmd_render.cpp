// erl2d render MORPH -o out.svg: a picture of the body at rest.
#include <fmt/format.h>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "viz/body_svg.h"

namespace erl2d::cli {
namespace {

struct RenderArgs {
  std::string morph;
  std::string config;
  std::string out;
  bool no_labels = false;
};

int run_render(const RenderArgs& a) {
  auto body = load_body(a.morph, a.config);
  viz::SvgOptions opt;
  opt.labels = !a.no_labels;
  opt.title = body->morphology.model;
  write_file_atomically(a.out, viz::render_rest_svg(body->model, opt));
  fmt::print("wrote {} ({} links, {} hinges, {} motors)\n", a.out, body->model.links.size(), body->model.joints.size(),
             body->model.motors.size());
  return 0;
}

}  // namespace

Run setup_render(CLI::App& sub) {
  auto a = std::make_shared<RenderArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF)")->required();
  sub.add_option("-o,--output", a->out, "SVG file to write")->required();
  sub.add_flag("--no-labels", a->no_labels, "Draw shapes and hinges only");
  add_config_option(sub, a->config);
  return [a] { return run_render(*a); };
}

}  // namespace erl2d::cli
