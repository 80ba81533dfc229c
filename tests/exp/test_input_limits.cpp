// Every size an input states or implies is checked before it is allocated, and the message says
// the limit and how to raise it (or that it is fixed).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/file_io.h"
#include "exp/config.h"
#include "exp/seed_list.h"
#include "io/snapshot_file.h"
#include "support/input_error.h"

using namespace erl2d;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

using erl2d::test::input_error;

// A sparse file of `bytes` zeros: its size is what the readers check, so no disk is used.
std::string sparse_file(const std::string& name, std::uintmax_t bytes) {
  const fs::path p = fs::temp_directory_path() / ("erl2d_test_limits_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p).put('\0');
  fs::resize_file(p, bytes);
  return p.string();
}

}  // namespace

TEST_CASE("files over their size cap are refused before they are read", "[exp][limits]") {
  const std::string config = sparse_file("config.toml", (1u << 20) + 1);
  CHECK_THAT(input_error([&] { exp::load_config(config); }),
             Contains(config + ": config file is 1048577 bytes, over the limit of 1048576 bytes; the limit is fixed"));
  const std::string seeds = sparse_file("seeds.txt", (1u << 20) + 1);
  CHECK_THAT(input_error([&] { exp::read_seed_list(seeds); }),
             Contains("seed list is 1048577 bytes, over the limit of 1048576 bytes; the limit is fixed"));
  const std::string snapshot = sparse_file("snapshot.bin", (256ull << 20) + 1);
  CHECK_THAT(input_error([&] { io::read_snapshot_file(snapshot); }),
             Contains(snapshot + ": snapshot is 268435457 bytes, over the limit of 268435456 bytes; the limit is fixed"));
  CHECK_THAT(input_error([&] { read_file(config, 10, "thing", "raise it with --thing-limit"); }),
             Contains("over the limit of 10 bytes; raise it with --thing-limit"));
  for (const std::string& p : {config, seeds, snapshot}) fs::remove(p);
}

TEST_CASE("a seed list past the seed cap is refused with the cap", "[exp][limits]") {
  std::string text;
  for (int i = 0; i <= 10000; ++i) text += "1\n";
  CHECK_THAT(input_error([&] { exp::parse_seed_list(text, "s.txt"); }),
             Contains("s.txt:10001: more than 10000 seeds, the fixed limit of a seed list"));
}

TEST_CASE("network and limit keys are bounded before anything is built", "[exp][limits][config]") {
  auto config_error = [](const std::string& text) { return input_error([&] { exp::parse_config(text, "c.toml"); }); };
  CHECK_THAT(config_error("[ppo]\nhidden = [5000]\n"), Contains("ppo.hidden") && Contains("[1, 4096]"));
  CHECK_THAT(config_error("[ppo]\nhidden = [1, 1, 1, 1, 1, 1, 1, 1, 1]\n"), Contains("1 to 8 layer widths"));
  // Ten learners of two 4096-wide layers: about 4 GiB of snapshot, refused before the first generation.
  CHECK_THAT(config_error("[ppo]\nhidden = [4096, 4096]\n"),
             Contains("c.toml: config key ppo.hidden: with experiment.population = 10 the hidden layers [4096, 4096] need "
                      "at least 3840 MiB of snapshot, over the fixed limit of 256 MiB"));
  CHECK_THAT(config_error("[experiment]\npopulation = 10000\n[ppo]\nhidden = [256, 256]\n"),
             Contains("experiment.population = 10000"));
  CHECK_NOTHROW(exp::parse_config("[ppo]\nhidden = [1024, 1024]\n", "c.toml"));  // 240 MiB for ten learners
  CHECK_THAT(config_error("[morph]\nmax_file_bytes = 0\n"), Contains("config key morph.max_file_bytes: must be in [1, 268435456]"));
  CHECK_THAT(config_error("[morph]\nmax_file_bytes = 1000000000\n"), Contains("morph.max_file_bytes"));
  CHECK_THAT(config_error("[morph]\nmax_segments = 257\n"), Contains("morph.max_segments: must be in [1, 256]"));
}
