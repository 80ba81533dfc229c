#include "picture/trained_controller.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "sim/world.h"

namespace erl2d::picture {

io::PolicyFile trained_controller(const ReplayRequest& q) {
  const PreparedReplay p = prepare_replay(q);
  sim::initialize_box2d_globals();
  exp::EvaluationResult r = exp::evaluate(p.task, p.config, 0, {});
  if (r.failed || r.episodes.empty())
    throw RuntimeError(fmt::format("{}: generation {}'s individual {} failed its evaluation again (a NaN or infinity)",
                                   q.trial_dir, q.generation, p.row.individual));
  const std::uint64_t hash = rl::hash_learner_state(r.learner);
  if (hash != p.expect_hash)
    throw RuntimeError(fmt::format("{}: the recomputed controller of generation {}'s individual {} has learner hash "
                                   "{}, the record {}: another build or machine that computes other bits "
                                   "(tools/cross-check)",
                                   q.trial_dir, q.generation, p.row.individual, hex64(hash), hex64(p.expect_hash)));
  io::PolicyFile out;
  out.config_toml = p.loaded.snapshot.config_toml;
  out.source = fmt::format("{}, generation {}, individual {}{}", q.trial_dir, q.generation, p.row.individual,
                           p.controllers > 1 ? fmt::format(", controller {}", p.task.controller) : "");
  out.trial_seed = p.loaded.snapshot.seed;
  out.individual = p.row.individual;
  out.controller = p.task.controller;
  out.body = p.task.morphology;
  out.learner = std::move(r.learner);
  return out;
}

}  // namespace erl2d::picture
