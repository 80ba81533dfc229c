// The malformed-input corpus (tests/data/{morph,config,seeds,snapshot,report}): every file is
// refused by the erl2d command that reads it, with exit code 2 and a message on stderr that
// names the file. Each folder says per file what is wrong with it (first-line comments or a
// README.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

#include "support/run_cli.h"

using erl2d::test::run_cli_stderr;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = ERL2D_SOURCE_DIR;

std::vector<fs::path> files_in(const std::string& rel, const std::string& extension) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kSource / rel))
    if (e.path().extension() == extension && !e.path().filename().string().starts_with("valid_"))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Runs `erl2d ARGS` and requires exit 2 with `file` (its path or its name) on stderr.
void require_refusal(const std::string& args, const fs::path& file, int& count) {
  const auto r = run_cli_stderr(args);
  INFO("erl2d " << args << "\nstderr: " << r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find(file.filename().string()) != std::string::npos);
  CHECK(r.output.find("erl2d: error: ") != std::string::npos);
  ++count;
}

}  // namespace

TEST_CASE("every malformed input file is refused with exit 2 and a message naming it", "[cli][malformed]") {
  const fs::path tmp = fs::temp_directory_path() / ("erl2d_test_malformed_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  int morph = 0, config = 0, seeds = 0, snapshot = 0, report = 0;
  for (const fs::path& f : files_in("tests/data/morph", ".xml")) require_refusal("check '" + f.string() + "'", f, morph);
  for (const fs::path& f : files_in("tests/data/config", ".toml"))
    require_refusal("run '" + f.string() + "' --trials 0 --out '" + (tmp / f.stem()).string() + "'", f, config);
  // A seed list is read through a config that names it.
  for (const fs::path& f : files_in("tests/data/seeds", ".txt")) {
    const fs::path cfg = tmp / (f.stem().string() + ".toml");
    std::ofstream(cfg) << "[experiment]\ngenerations = 1\npopulation = 1\nepisodes_per_generation = 1\n"
                       << "morphology = \"" << (kSource / "morphologies/antwalker.xml").string() << "\"\n"
                       << "seeds = \"" << f.string() << "\"\n[env]\nepisode_steps = 10\n";
    require_refusal("run '" + cfg.string() + "' --trials 0 --out '" + (tmp / f.stem()).string() + "'", f, seeds);
  }
  for (const fs::path& f : files_in("tests/data/snapshot", ".bin")) require_refusal("inspect '" + f.string() + "'", f, snapshot);
  // Report inputs are folders of trial files; the message names the file inside that is wrong.
  for (const auto& e : fs::directory_iterator(kSource / "tests/data/report")) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("bad_") && name != "short_generation") continue;
    const auto r = run_cli_stderr("report '" + e.path().string() + "' -o '" + (tmp / name).string() + "'");
    INFO("erl2d report " << e.path().string() << "\nstderr: " << r.output);
    CHECK(r.code == 2);
    CHECK(r.output.find(name + "/") != std::string::npos);
    ++report;
  }
  WARN("malformed inputs refused: " << morph << " morphologies, " << config << " configs, " << seeds << " seed lists, "
                                    << snapshot << " snapshots, " << report << " report folders");
  CHECK(morph >= 20);
  CHECK(config >= 15);
  CHECK(seeds >= 8);
  CHECK(snapshot >= 8);
  CHECK(morph + config + seeds + snapshot + report >= 40);
  fs::remove_all(tmp);
}
