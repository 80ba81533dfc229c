// A trained controller taken out of a course run (picture/trained_controller.h): recomputed from
// the snapshot and checked against the record, written to a policy file and read back bit for
// bit, and its mean actions on observations of its own episode pinned in
// tests/data/policy/course_trial0_gen1.txt, which tests/python/test_policy.py holds erl2d.Policy to.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <bit>
#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "env/walker_env.h"
#include "exp/config.h"
#include "exp/learner_registry.h"
#include "io/policy_file.h"
#include "picture/trained_controller.h"
#include "sim/model.h"
#include "support/files.h"
#include "support/run_cli.h"

namespace fs = std::filesystem;

namespace {

const fs::path kPins = fs::path(ERL2D_SOURCE_DIR) / "tests/data/policy/course_trial0_gen1.txt";

// configs/course.toml's trial 0 stopped after generation 1: snapshot.prev.bin is the start of 1.
fs::path course_run() {
  static const fs::path dir = [] {
    const fs::path d = erl2d::test::fresh_dir("policy_course_" + std::to_string(::getpid()));
    const auto r = erl2d::test::run_cli("run configs/course.toml --trials 0 --stop-after 2 --out '" + d.string() + "'");
    REQUIRE(r.code == 75);  // stopped as asked, resumable
    return d / "trial_00";
  }();
  return dir;
}

std::string hex_floats(std::span<const float> v) {
  std::string out;
  for (const float f : v) out += fmt::format("{}{:08x}", out.empty() ? "" : " ", std::bit_cast<std::uint32_t>(f));
  return out;
}

// "obs HEX..." then "action HEX..." lines: the policy's own episode (reset seed 7, its mean
// actions), at steps 0, 25, 50 and 100.
std::string pins_of(const erl2d::io::PolicyFile& p) {
  const erl2d::exp::Config config = erl2d::exp::parse_config(p.config_toml, "policy config");
  const erl2d::sim::Model model = erl2d::sim::compile(p.body, config.sim, p.trial_seed);
  erl2d::env::WalkerEnv env(model, config.env);
  auto learner = erl2d::exp::make_learner(config, p.learner.obs_dim, p.learner.act_dim, p.trial_seed, p.individual,
                                          p.learner, p.controller);
  erl2d::Stream rng(7, erl2d::Purpose::kEnvReset, {0});
  env.Reset(rng);
  std::string out;
  for (int t = 0; t <= 100; ++t) {
    const std::vector<float> obs(env.observation().begin(), env.observation().end());
    const std::span<const float> a = learner->act_deterministic(obs);
    if (t == 0 || t == 25 || t == 50 || t == 100) out += "obs " + hex_floats(obs) + "\naction " + hex_floats(a) + "\n";
    const std::vector<float> action(a.begin(), a.end());
    env.Step(action);
  }
  return out;
}

}  // namespace

TEST_CASE("a course run's trained controller is checked, saved, read back and acts as pinned", "[picture][policy]") {
  const erl2d::io::PolicyFile p = erl2d::picture::trained_controller({course_run().string(), 1});
  CHECK(p.source.find("generation 1, individual ") != std::string::npos);
  CHECK(p.learner.episodes >= 5);  // at least generation 1's 5 episodes (configs/course.toml)
  const fs::path file = course_run() / "policy.bin";
  erl2d::io::write_policy_file(file.string(), p);
  const erl2d::io::PolicyFile back = erl2d::io::read_policy_file(file.string());
  CHECK(back.learner == p.learner);
  CHECK(erl2d::io::encode_policy(back) == erl2d::io::encode_policy(p));
  CHECK(pins_of(back) == erl2d::test::slurp(kPins));
  // A policy file cut short, or with its learner changed, is refused naming the file.
  std::string bytes = erl2d::io::encode_policy(p);
  CHECK_THROWS_AS(erl2d::io::decode_policy(bytes.substr(0, bytes.size() / 2), "cut.bin"), erl2d::InputError);
  bytes[bytes.size() - 20] ^= 1;
  CHECK_THROWS_AS(erl2d::io::decode_policy(bytes, "flipped.bin"), erl2d::InputError);
}

// Hidden (not run by ctest): how tests/data/policy/course_trial0_gen1.txt was made.
//   build/tests/erl2d_tests '[policy-pins]'
TEST_CASE("write the pinned actions of the course policy", "[.][policy-pins]") {
  erl2d::test::spit(kPins, pins_of(erl2d::picture::trained_controller({course_run().string(), 1})));
}
