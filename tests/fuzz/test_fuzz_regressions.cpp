// Replays every input the fuzzers found (tests/data/regressions/TARGET/, README.md there says
// what each broke) through the same code the fuzz target runs: each must now be accepted or
// refused with an erl2d error, never crash, throw anything else or break a round trip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "fuzz/fuzz_inputs.h"

namespace fs = std::filesystem;

TEST_CASE("inputs the fuzzers found are read without a crash", "[fuzz][regression]") {
  const fs::path root = fs::path(ERL2D_SOURCE_DIR) / "tests/data/regressions";
  const std::pair<const char*, bool (*)(std::string_view)> targets[] = {
      {"morphology", erl2d::fuzz::morphology},
      {"config", erl2d::fuzz::config},
      {"seed_list", erl2d::fuzz::seed_list},
      {"snapshot", erl2d::fuzz::snapshot}};
  int files = 0;
  for (const auto& [name, run] : targets) {
    const fs::path dir = root / name;
    if (!fs::is_directory(dir)) continue;
    std::vector<fs::path> inputs;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != "README.md") inputs.push_back(e.path());
    std::sort(inputs.begin(), inputs.end());
    for (const fs::path& p : inputs) {
      std::ifstream in(p, std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      INFO(p.string());
      CHECK_NOTHROW(run(bytes.str()));  // an abort or a sanitizer report ends the test binary instead
      ++files;
    }
  }
  WARN(files << " fuzz regression inputs replayed");
}
