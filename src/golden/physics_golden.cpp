#include "golden/physics_golden.h"

#include <fmt/format.h>

#include "core/hash.h"
#include "env/walker_env.h"
#include "exp/scripted_run.h"
#include "golden/body_file.h"
#include "golden/build_stamp.h"
#include "sim/model.h"
#include "sim/terrain.h"

namespace erl2d::golden {
namespace {

constexpr int kEpisodeSteps = 3000;       // one thesis episode
constexpr int kEvery = 100;        // sampling period of the trajectory, steps
constexpr int kJoints = 4;         // hinge angles recorded (the first four in file order)

struct Script {
  const char* actions;  // zero | random | sine
  std::uint64_t seed;   // reset noise and random actions
};
constexpr Script kScripts[] = {{"random", 7}, {"sine", 1}};

}  // namespace

namespace {

// The physics golden of the baseline on `terrain` (flat: golden/physics.csv, exactly as it always
// was). Each script's world is compiled with its seed as the terrain seed, as `erl2d simulate
// --seed S` compiles it.
GoldenFile make_golden(const std::string& root, sim::Terrain terrain) {
  auto body = load_baseline(root);
  const bool flat = terrain == sim::Terrain::kFlat;
  exp::Config config = body->config;
  config.sim.terrain = terrain;
  GoldenFile g;
  g.name = flat ? "physics" : fmt::format("terrain-{}", config_name(terrain));
  const std::string on = flat ? "" : fmt::format(" on {} ground ([sim] terrain = \"{}\", other keys default: {})",
                                                 config_name(terrain), config_name(terrain),
                                                 sim::describe_terrain(config.sim));
  g.set_meta("what", fmt::format("{} under scripted actions{}, {} steps: torso x (m), height z (m), angle (rad), "
                                 "hinge angles q0-q{} (rad) and the return so far at step 1 and every {}th step",
                                 kBaselineBody, on, kEpisodeSteps, kJoints - 1, kEvery));
  g.set_meta("command", fmt::format("erl2d simulate {} --steps {} --actions random --seed 7 --json (and --actions sine "
                                    "--seed 1){}, sampled by erl2d golden golden --write",
                                    kBaselineBody, kEpisodeSteps, flat ? "" : " --config CONFIG"));
  g.set_meta("config_hash", hex64(exp::config_hash(config)) +
                                (flat ? " (the default config)"
                                      : fmt::format(" (the default config with [sim] terrain = \"{}\")", config_name(terrain))));
  stamp_build(g);
  std::vector<Column> cols = {{"actions", Kind::kText, true}, {"step", Kind::kInt, true}, {"torso_x", Kind::kF32},
                              {"torso_z", Kind::kF32}, {"torso_angle", Kind::kF32}};
  for (int j = 0; j < kJoints; ++j) cols.push_back({fmt::format("q{}", j), Kind::kF32});
  cols.push_back({"return", Kind::kF64});
  Section traj{"trajectory", cols, {}, {}};
  Section fin{"final", {{"actions", Kind::kText, true}, {"seed", Kind::kInt}, {"steps", Kind::kInt},
                        {"final_x", Kind::kF32}, {"return", Kind::kF64}, {"hash", Kind::kHash}}, {}, {}};
  for (const Script& s : kScripts) {
    const sim::Model model = flat ? body->model : sim::compile(body->morphology, config.sim, s.seed);
    env::WalkerEnv env(model, config.env);
    const auto observe = [&](int step, const env::WalkerEnv& e, double ret) {
      if (step != 1 && step % kEvery != 0) return;
      const sim::LinkState torso = e.world().link_state(0);
      std::vector<Cell> row = {text_cell(s.actions), int_cell(step), f32_cell(torso.x), f32_cell(torso.y),
                               f32_cell(torso.angle)};
      for (int j = 0; j < kJoints; ++j) row.push_back(f32_cell(e.world().joint_angle(j)));
      row.push_back(f64_cell(ret));
      traj.add(std::move(row));
    };
    const exp::ScriptedResult r =
        exp::run_scripted(env, exp::parse_scripted_actions(s.actions), s.seed, kEpisodeSteps, observe);
    fin.add({text_cell(s.actions), int_cell(static_cast<std::int64_t>(s.seed)), int_cell(r.steps),
             f32_cell(r.final_x), f64_cell(r.total_return), hash_cell(r.hash)});
  }
  g.sections = {traj, fin};
  return g;
}

}  // namespace

GoldenFile make_physics_golden(const std::string& root) { return make_golden(root, sim::Terrain::kFlat); }

GoldenFile make_terrain_golden(const std::string& root, sim::Terrain terrain) { return make_golden(root, terrain); }

}  // namespace erl2d::golden
