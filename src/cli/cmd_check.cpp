// erl2d check MORPH: validate a morphology file (and that it compiles into a Box2D model).
#include <fmt/format.h>

#include "cli/body_loading.h"
#include "cli/commands.h"
#include "morph/morphology.h"
#include "morph/solid_mass.h"

namespace erl2d::cli {
namespace {

struct CheckArgs {
  std::string morph;
  std::string config;
};

int run_check(const CheckArgs& a) {
  auto body = load_body(a.morph, a.config);
  for (const std::string& w : body->warnings) fmt::print(stderr, "{}: note: {}\n", a.morph, w);
  // Two masses: the planar one erl2d simulates (slabs of depth sim.planar_depth) and the one a 3D
  // MJCF solver computes from the same file (morph/solid_mass.h), which MuJoCo confirms
  // (tests/mujoco).
  // Counts in the words of every command and doc (docs/morphology-format.md, "Counting a body"):
  // segments are the file's <body> elements, links the rigid bodies they make (segments joined
  // without a hinge move as one).
  fmt::print("{}: ok: model '{}', {} segments in {} links, {} hinges, {} motors, {:.3f} kg (planar, depth {} m), "
             "{:.6f} kg as a 3D solid\n",
             a.morph, body->morphology.model, morph::count_segments(body->morphology.root), body->model.links.size(),
             body->model.joints.size(),
             body->model.motors.size(), body->model.total_mass, body->config.sim.planar_depth,
             morph::solid_mass(body->morphology));
  return 0;
}

}  // namespace

Run setup_check(CLI::App& sub) {
  auto a = std::make_shared<CheckArgs>();
  sub.add_option("morphology", a->morph, "Morphology file (planar MJCF)")->required();
  add_config_option(sub, a->config);
  return [a] { return run_check(*a); };
}

}  // namespace erl2d::cli
