// A consumer of the installed erl2d: the baseline under the scripted random actions of
// `erl2d simulate MORPH --steps 3000 --actions random --seed 7`, printing the trajectory hash
// (the same hex text as `--json`'s "hash"). Built with find_package(erl2d CONFIG) and with
// pkg-config by tests/install/install_test.sh.
//   erl2d_consumer MORPHOLOGY
#include <cstdio>
#include <exception>

#include "core/error.h"
#include "core/hash.h"
#include "env/walker_env.h"
#include "exp/config.h"
#include "exp/scripted_run.h"
#include "morph/mjcf_reader.h"
#include "sim/model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: erl2d_consumer MORPHOLOGY\n");
    return 2;
  }
  try {
    const erl2d::exp::Config config;  // the defaults, as `erl2d simulate` without --config
    const erl2d::morph::Morphology body = erl2d::morph::read_morphology(argv[1], config.morph);
    const erl2d::sim::Model model = erl2d::sim::compile(body, config.sim);
    erl2d::env::WalkerEnv env(model, config.env);
    const erl2d::exp::ScriptedResult r =
        erl2d::exp::run_scripted(env, erl2d::exp::ScriptedActions::kRandom, 7, 3000);
    std::printf("%s\n", erl2d::hex64(r.hash).c_str());
    return 0;
  } catch (const erl2d::InputError& e) {
    std::fprintf(stderr, "erl2d_consumer: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erl2d_consumer: error: %s\n", e.what());
    return 1;
  }
}
