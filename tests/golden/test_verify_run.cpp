// erl2d verify: smoke trials (the AntWalker's, the Hopper's) against their goldens, a reward constant changed (the divergence
// is named), a run edited by one bit, and bad input (exit 2 naming the file and line).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.h"
#include "support/files.h"

using erl2d::test::slurp;
using erl2d::test::spit;
using erl2d::test::run_cli;
namespace fs = std::filesystem;

namespace {

const std::string kGoldenErl = "golden/trial-smoke-erl.csv";
const std::string kGoldenRlOnly = "golden/trial-smoke-rl-only.csv";
const std::string kGoldenHopper = "golden/trial-smoke-hopper.csv";
const std::string kGoldenBodyEdit = "golden/trial-smoke-body-edit.csv";
const std::string kGoldenControllers = "golden/trial-smoke-controllers.csv";
const std::string kGoldenHealth = "golden/trial-smoke-health.csv";
const std::string kGoldenLamarckian = "golden/trial-smoke-lamarckian.csv";
const std::string kGoldenEs = "golden/trial-smoke-es.csv";
const std::string kGoldenDesign = "golden/trial-smoke-design.csv";

// TMPDIR/erl2d_test_golden_NAME, with nothing there (the run creates it).
fs::path removed_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("erl2d_test_golden_" + name);
  fs::remove_all(d);
  return d;
}


// Runs `config` trials 0-1 into a fresh folder (once per test binary run and config).
fs::path smoke_run(const std::string& config, const std::string& name) {
  const fs::path out = removed_dir(name);
  const auto r = run_cli("run " + config + " --trials 0-1 --threads 2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  return out;
}

}  // namespace

TEST_CASE("the body-edit smoke trial (every shape operator and part shape, rough ground) equals its golden",
          "[golden][trials][body-edit]") {
  const fs::path run = smoke_run("configs/smoke-body-edit.toml", "body_edit");
  const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenBodyEdit);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  // The plain smoke golden is not this run's: the config differs, and is named first.
  const auto b = run_cli("verify " + run.string() + " --golden " + kGoldenErl);
  INFO(b.output);
  CHECK(b.code == 1);
  fs::remove_all(run);
}

TEST_CASE("smoke ERL and RL-only trials equal their goldens", "[golden][trials]") {
  const fs::path erl = smoke_run("configs/smoke.toml", "erl");
  const auto a = run_cli("verify " + erl.string() + " --golden " + kGoldenErl);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);  // after any notes
  // A trial folder alone is compared with its trial of the golden.
  const auto one = run_cli("verify " + (erl / "trial_01").string() + " --golden " + kGoldenErl);
  INFO(one.output);
  CHECK(one.code == 0);
  const fs::path rl = smoke_run("configs/smoke-rl-only.toml", "rl_only");
  const auto b = run_cli("verify " + rl.string() + " --golden " + kGoldenRlOnly);
  INFO(b.output);
  CHECK(b.code == 0);
  // The ERL golden is not the RL-only run's: the method differs, and so does the first number.
  const auto c = run_cli("verify " + rl.string() + " --golden " + kGoldenErl);
  INFO(c.output);
  CHECK(c.code == 1);
  CHECK(c.output.find("note: method differs for trial 0") != std::string::npos);
  fs::remove_all(erl);
  fs::remove_all(rl);
}

TEST_CASE("the Hopper's smoke ERL trials (standing-height reward) equal their golden", "[golden][trials][robots]") {
  const fs::path hopper = smoke_run("configs/smoke-hopper.toml", "hopper");
  const auto a = run_cli("verify " + hopper.string() + " --golden " + kGoldenHopper);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  // Not the AntWalker's golden: another body, another reward.
  const auto b = run_cli("verify " + hopper.string() + " --golden " + kGoldenErl);
  INFO(b.output);
  CHECK(b.code == 1);
  CHECK(b.output.find("note: config_hash differs for trial 0") != std::string::npos);
  fs::remove_all(hopper);
}

TEST_CASE("the Lamarckian smoke trials (mutants start from their parents' controllers) equal their golden",
          "[golden][trials][inheritance]") {
  const fs::path run = smoke_run("configs/smoke-lamarckian.toml", "lamarckian");
  const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenLamarckian);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  // The Darwinian golden of the same bodies and ground is not this run's.
  const auto b = run_cli("verify " + run.string() + " --golden " + kGoldenBodyEdit);
  INFO(b.output);
  CHECK(b.code == 1);
  CHECK(b.output.find("note: config_hash differs for trial 0") != std::string::npos);
  fs::remove_all(run);
}

TEST_CASE("the design-learning smoke trials (experiment.design_learning = \"reinforce\") equal their golden",
          "[golden][trials][design]") {
  const fs::path run = smoke_run("configs/smoke-design.toml", "design");
  const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenDesign);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  fs::remove_all(run);
}

TEST_CASE("the OpenAI-ES smoke trials (experiment.learner = \"es\") equal their golden", "[golden][trials][es]") {
  const fs::path run = smoke_run("configs/smoke-es.toml", "es");
  const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenEs);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  fs::remove_all(run);
}

TEST_CASE("the smoke trials with two controllers per body equal their golden, every controller compared",
          "[golden][trials][controllers]") {
  const fs::path run = smoke_run("configs/smoke-controllers.toml", "controllers");
  const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenControllers);
  INFO(a.output);
  CHECK(a.code == 0);
  CHECK(a.output.find("identical: ") != std::string::npos);
  CHECK(slurp(fs::path(ERL2D_SOURCE_DIR) / kGoldenControllers).find("\n[controllers]\n") != std::string::npos);
  // A losing controller's return changed by one digit is the first divergence, in [controllers].
  const fs::path csv = run / "trial_00" / "controllers.csv";
  std::string text = slurp(csv);
  std::size_t row = text.find("\n0,0,1,1,");  // generation 0, individual 0, controller 1, episode 1
  REQUIRE(row != std::string::npos);
  std::size_t cell = row;
  for (int comma = 0; comma < 5; ++comma) cell = text.find(',', cell + 1);  // the episode_return cell
  const std::size_t end = text.find(',', cell + 1);
  text[end - 1] = text[end - 1] == '1' ? '2' : '1';
  spit(csv, text);
  const auto b = run_cli("verify " + run.string() + " --golden " + kGoldenControllers);
  INFO(b.output);
  CHECK(b.code == 1);
  CHECK(b.output.find("first divergence: trial 0, generation 0, individual 0, controller 1, episode 1") !=
        std::string::npos);
  // The one-controller golden is not this run's.
  const auto c = run_cli("verify " + run.string() + " --golden " + kGoldenErl);
  CHECK(c.code == 1);
  fs::remove_all(run);
}

TEST_CASE("the smoke trials with a terminating health rule equal their golden on 1, 2 and 3 threads, gait included",
          "[golden][trials][health]") {
  // The golden's episodes end inside PPO's rollouts: its [gait] rows, one per episode, count
  // terminations.
  const std::string golden = slurp(fs::path(ERL2D_SOURCE_DIR) / kGoldenHealth);
  auto section_rows = [&](const std::string& name) {
    const std::size_t at = golden.find("\n[" + name + "]\n");
    REQUIRE(at != std::string::npos);
    std::istringstream in(golden.substr(at + name.size() + 4));
    std::vector<std::string> rows;
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line) && !line.empty() && line[0] != '[') rows.push_back(line);
    return rows;
  };
  const std::vector<std::string> gait = section_rows("gait"), episodes = section_rows("episodes");
  CHECK(gait.size() == episodes.size());
  int terminating = 0;
  for (const std::string& row : gait) terminating += std::stoi(row.substr(row.rfind(',') + 1)) > 0 ? 1 : 0;
  CHECK(terminating * 4 > static_cast<int>(gait.size()));
  for (const int threads : {1, 2, 3}) {
    const fs::path run = removed_dir("health_" + std::to_string(threads));
    const auto r = run_cli("run configs/smoke-health.toml --trials 0-1 --threads " + std::to_string(threads) +
                           " --out " + run.string());
    INFO(r.output);
    REQUIRE(r.code == 0);
    const auto a = run_cli("verify " + run.string() + " --golden " + kGoldenHealth);
    INFO(a.output);
    CHECK(a.code == 0);
    CHECK(a.output.find("identical: ") != std::string::npos);
    if (threads == 3) {
      // One gait cell moved (the last episode's torso height, last digit) is the first divergence.
      const fs::path csv = run / "trial_01" / "episodes.csv";
      std::string text = slurp(csv);
      const std::size_t line = text.rfind('\n', text.size() - 2) + 1;
      std::size_t cell = text.size() - 1;  // back over the last five cells to the end of torso_height
      for (int comma = 0; comma < 4; ++comma) cell = text.rfind(',', cell - 1);
      REQUIRE(cell > line);
      text[cell - 1] = text[cell - 1] == '1' ? '2' : '1';
      spit(csv, text);
      const auto b = run_cli("verify " + run.string() + " --golden " + kGoldenHealth);
      INFO(b.output);
      CHECK(b.code == 1);
      CHECK(b.output.find("torso_height") != std::string::npos);
    }
    fs::remove_all(run);
  }
}

TEST_CASE("changing one reward constant makes verify fail at generation 0 naming episode_return", "[golden][trials]") {
  // The demonstration of issue 6: smoke.toml with torque_cost 2e-6 instead of 1e-6.
  const fs::path dir = removed_dir("reward");
  fs::create_directories(dir);
  const std::string src = ERL2D_SOURCE_DIR;
  spit(dir / "reward.toml", "[experiment]\nmethod = \"erl\"\ngenerations = 3\npopulation = 4\n"
                            "episodes_per_generation = 2\nmorphology = \"" + src + "/morphologies/antwalker.xml\"\n"
                            "seeds = \"" + src + "/seeds/thesis.txt\"\n\n[env]\nepisode_steps = 200\ntorque_cost = 2e-6\n");
  const auto run = run_cli("run " + (dir / "reward.toml").string() + " --trials 0 --out " + (dir / "run").string());
  INFO(run.output);
  REQUIRE(run.code == 0);
  const auto v = run_cli("verify " + (dir / "run").string() + " --golden " + kGoldenErl);
  INFO(v.output);
  CHECK(v.code == 1);
  CHECK(v.output.find("note: config_hash differs for trial 0") != std::string::npos);
  CHECK(v.output.find("first divergence: trial 0, generation 0, individual 0, episode 0: episode_return: run 0x") !=
        std::string::npos);
  CHECK(v.output.find(", golden 0x") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("one changed bit in a run's episodes.csv is the first divergence", "[golden][trials]") {
  const fs::path erl = smoke_run("configs/smoke.toml", "edited");
  // The last digit of the last episode's return in trial 1 (generation 2, the last individual).
  const fs::path csv = erl / "trial_01" / "episodes.csv";
  std::string text = slurp(csv);
  // episode_return is the fifth cell of the last line (generation,individual,episode,final_x,episode_return,...).
  auto begin = text.rfind('\n', text.size() - 2);
  for (int comma = 0; comma < 4; ++comma) begin = text.find(',', begin + 1);
  const auto end = text.find(',', begin + 1);
  std::string value = text.substr(begin + 1, end - begin - 1);
  value.back() = value.back() == '1' ? '2' : '1';
  text.replace(begin + 1, end - begin - 1, value);
  spit(csv, text);
  const auto v = run_cli("verify " + erl.string() + " --golden " + kGoldenErl);
  INFO(v.output);
  CHECK(v.code == 1);
  CHECK(v.output.find("first divergence: trial 1, generation 2, individual") != std::string::npos);
  CHECK(v.output.find(": episode_return: run 0x") != std::string::npos);
  // Goldens made from the same run folder compare identical to it.
  const fs::path made = erl / "made.csv";
  REQUIRE(run_cli("verify " + erl.string() + " --write-golden " + made.string() + " --command test").code == 0);
  CHECK(run_cli("verify " + erl.string() + " --golden " + made.string()).code == 0);
  CHECK(slurp(made).find("# erl2d golden: trial\n") == 0);
  fs::remove_all(erl);
}

TEST_CASE("verify refuses bad input with exit 2 naming the file and line", "[golden][trials]") {
  const fs::path dir = removed_dir("bad");
  fs::create_directories(dir / "trial_00");
  // Missing golden, missing run.
  auto r = run_cli("verify " + dir.string() + " --golden " + (dir / "none.csv").string());
  CHECK(r.code == 2);
  CHECK(r.output.find("none.csv: no such golden") != std::string::npos);
  r = run_cli("verify " + (dir / "nowhere").string() + " --golden " + kGoldenErl);
  CHECK(r.code == 2);
  CHECK(r.output.find("nowhere: no such folder") != std::string::npos);
  // A golden with wrong columns.
  std::string g = slurp(fs::path(ERL2D_SOURCE_DIR) / kGoldenErl);
  const auto at = g.find("fitness,fitness_hex");
  REQUIRE(at != std::string::npos);
  spit(dir / "bad.csv", std::string(g).replace(at, 19, "fitness"));
  r = run_cli("verify " + dir.string() + " --golden " + (dir / "bad.csv").string());
  CHECK(r.code == 2);
  CHECK(r.output.find("bad.csv:") != std::string::npos);
  CHECK(r.output.find(": wrong columns in [generations]") != std::string::npos);
  // A run folder whose trial has a truncated episodes.csv.
  const auto run = run_cli("run configs/smoke.toml --trials 0 --out " + (dir / "run").string() + " --stop-after 1");
  REQUIRE(run.code == 75);  // stopped after one of three generations
  spit(dir / "run" / "trial_00" / "episodes.csv", "generation,individual,episode,final_x,episode_return\n");
  r = run_cli("verify " + (dir / "run").string() + " --golden " + kGoldenErl);
  CHECK(r.code == 2);
  CHECK(r.output.find("trial_00/episodes.csv:1: header is") != std::string::npos);
  // Neither --golden nor --write-golden.
  CHECK(run_cli("verify " + dir.string()).code == 2);
  fs::remove_all(dir);
}

TEST_CASE("an unfinished run diverges where it ends", "[golden][trials]") {
  const fs::path dir = removed_dir("short");
  const auto run = run_cli("run configs/smoke.toml --trials 0-1 --stop-after 1 --out " + dir.string());
  INFO(run.output);
  REQUIRE(run.code == 75);  // stopped after one of three generations
  const auto v = run_cli("verify " + dir.string() + " --golden " + kGoldenErl);
  INFO(v.output);
  CHECK(v.code == 1);
  CHECK(v.output.find("first divergence: trial 0, generation 1, individual ") != std::string::npos);
  CHECK(v.output.find(": row: run missing (ends after 0 rows of 8)") != std::string::npos);
  fs::remove_all(dir);
}
