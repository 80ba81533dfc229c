#pragma once
// The byte-identity check of the stop/resume tests: every file of each trial folder of one run
// equals its copy in another run, except the three that are not results: snapshot.prev.bin (after
// a stop inside a generation it holds that in-generation state), timing.csv (wall-clock) and
// liveness.json (a killed process leaves its heartbeat).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "support/files.h"

namespace erl2d::test {

// Trials 0..trials-1 of `straight` against `other`; each of `other`'s must say complete.
// Returns the number of files compared.
inline int require_same_trials(const std::filesystem::path& straight, const std::filesystem::path& other, int trials) {
  namespace fs = std::filesystem;
  int files = 0;
  for (int t = 0; t < trials; ++t) {
    const fs::path dir = straight / ("trial_0" + std::to_string(t));
    REQUIRE(fs::exists(other / dir.filename() / "manifest.json"));
    CHECK(slurp(other / dir.filename() / "manifest.json").find("\"complete\": true") != std::string::npos);
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name == "snapshot.prev.bin" || name == "timing.csv" || name == "liveness.json") continue;
      const fs::path rel = fs::relative(e.path(), straight);
      INFO(rel.string());
      CHECK(slurp(e.path()) == slurp(other / rel));
      ++files;
    }
  }
  return files;
}

}  // namespace erl2d::test
