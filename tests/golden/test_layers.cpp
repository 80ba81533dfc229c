// Every layer golden recomputed and compared exactly with its file in golden/. A failure names
// the first divergence; a golden changes only on purpose (docs/goldens.md), never to pass this.
#include <catch2/catch.hpp>

#include "core/hash.h"
#include "golden/layers.h"

using namespace erl2d::golden;

namespace {

void check(const char* name) {
  const LayerCheck c = check_layer(find_layer(name), ERL2D_SOURCE_DIR, ERL2D_SOURCE_DIR "/golden");
  for (const std::string& n : c.notes) WARN(n);
  if (c.divergence) FAIL(name << " diverges from " << c.file << ": first divergence: " << describe(*c.divergence));
}

std::uint64_t final_hash(const GoldenFile& g, const char* section, const char* column) {
  const Section* s = g.find_section(section);
  REQUIRE(s);
  return s->rows.at(0).at(s->column(column)).u;
}

}  // namespace

TEST_CASE("golden det_math: deterministic math on a grid", "[golden][layers]") { check("det_math"); }
TEST_CASE("golden rng: Philox streams and their distributions", "[golden][layers]") { check("rng"); }
TEST_CASE("golden physics: the baseline under scripted actions", "[golden][layers]") { check("physics"); }
TEST_CASE("golden terrain-slope: the physics scripts on a slope", "[golden][layers][terrain]") { check("terrain-slope"); }
TEST_CASE("golden terrain-steps: the physics scripts on steps", "[golden][layers][terrain]") { check("terrain-steps"); }
TEST_CASE("golden terrain-rough: the physics scripts on rough ground", "[golden][layers][terrain]") { check("terrain-rough"); }
TEST_CASE("golden ppo_update: two PPO updates on a fixed batch", "[golden][layers]") { check("ppo_update"); }
TEST_CASE("golden train: three PPO episodes on the baseline", "[golden][layers]") { check("train"); }

TEST_CASE("the layer goldens hold the pinned simulate and train hashes", "[golden][layers]") {
  // Pinned in the README and the CLI tests: erl2d simulate ... --actions random --seed 7 and
  // erl2d train ... --episodes 3 --seed 1.
  const GoldenFile physics = find_layer("physics").make(ERL2D_SOURCE_DIR);
  CHECK(erl2d::hex64(final_hash(physics, "final", "hash")) == "df53cf08d1829bab");
  const GoldenFile train = find_layer("train").make(ERL2D_SOURCE_DIR);
  CHECK(erl2d::hex64(final_hash(train, "final", "final_learner_hash")) == "6cf07233544b4f1b");
}
