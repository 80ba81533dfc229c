#pragma once
// What every golden records about the build that made it, and the notes a comparison prints
// when a golden was made by another build or from another config.
#include <string>
#include <vector>

#include "golden/table.h"

namespace erl2d::golden {

// Sets "build" (io::build_fingerprint(): compiler and flags) and "versions" (erl2d, Box2D,
// Eigen, SLEEF). The git commit is left out on purpose: it would move every golden at every
// regeneration; the commit that changes a golden says why.
void stamp_build(GoldenFile& g);

// Notes for a comparison: "config differs" when the config hashes differ (that explains a
// divergence), "made by another build" when the fingerprints differ (results are promised
// identical across builds made with the project's flags, so this is information only).
std::vector<std::string> meta_notes(const GoldenFile& golden, const GoldenFile& now, const std::string& golden_file);

}  // namespace erl2d::golden
