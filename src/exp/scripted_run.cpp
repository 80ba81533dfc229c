#include "exp/scripted_run.h"

#include <vector>

#include "core/det_math.h"
#include "core/error.h"
#include "core/fp_env.h"
#include "core/hash.h"

namespace erl2d::exp {
namespace {

// Gait of the sine script, a_m(t) = sin(2 pi (f t + phase_m)) at f = 1.5 Hz. Motors are taken in
// pairs along the actuator list (thigh, shin of one leg, as in the baseline) and legs in pairs
// (front upper and lower, back upper and lower): the legs of a pair are half a period apart, the
// back pair half a period from the front pair, and a shin half a period from its thigh. Found
// by a grid search over frequency and phases on the baseline: it walks about 22 m forward in
// 50 s and keeps the torso above 0.7 m.
constexpr double kSineHz = 1.5;

double sine_phase(int motor) { return 0.5 * ((motor / 2) % 2) + 0.5 * ((motor / 4) % 2) + 0.5 * (motor % 2); }

}  // namespace

ScriptedActions parse_scripted_actions(const std::string& name) {
  if (name == "zero") return ScriptedActions::kZero;
  if (name == "random") return ScriptedActions::kRandom;
  if (name == "sine") return ScriptedActions::kSine;
  throw InputError("--actions: '" + name + "' is not one of zero, random, sine");
}

ScriptedResult run_scripted(env::WalkerEnv& env, ScriptedActions actions, std::uint64_t seed, int steps,
                            const ScriptedStepObserver& observe) {
  require_default_fp_env("erl2d simulate");
  Stream reset_rng(seed, Purpose::kEnvReset, {0});
  Stream action_rng(seed, Purpose::kSimActions);
  env.Reset(reset_rng);
  const int na = env.act_dim();
  const int nl = static_cast<int>(env.model().links.size());
  const double dt = env.model().params.dt;
  std::vector<float> a(na, 0.0f);
  Hasher h;
  ScriptedResult r;
  for (int t = 0; t < steps; ++t) {
    switch (actions) {
      case ScriptedActions::kZero:
        break;
      case ScriptedActions::kRandom:
        for (float& x : a) x = static_cast<float>(action_rng.uniform(-1.0, 1.0));
        break;
      case ScriptedActions::kSine:
        for (int m = 0; m < na; ++m)
          a[m] = static_cast<float>(det::sin(2.0 * det::kPi * (kSineHz * t * dt + sine_phase(m))));
        break;
    }
    const env::StepResult s = env.Step(a);
    r.total_return += s.reward;
    h.f32(s.reward);
    for (int l = 0; l < nl; ++l) {
      const sim::LinkState ls = env.world().link_state(l);
      for (float v : {ls.x, ls.y, ls.angle, ls.vx, ls.vy, ls.omega}) h.f32(v);
    }
    if (observe) observe(t + 1, env, r.total_return);
    r.steps = t + 1;
    if (s.terminated) {  // the episode is over (Gymnasium's contract): nothing steps a terminated env
      r.terminated = true;
      break;
    }
  }
  r.final_x = env.fitness();
  r.hash = h.value();
  return r;
}

}  // namespace erl2d::exp
