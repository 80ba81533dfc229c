// The vector paths through the erl2d CLI (nn/isa.h): ERL2D_ISA forces one, an impossible or
// unknown request is bad input, --version names the path, and the layer goldens and both smoke
// trials verify unchanged under every path this machine runs; under qemu the CPUID choice falls
// to SSE2 on a Nehalem and to AVX2 on a Haswell, and the goldens hold there too.
#include <catch2/catch.hpp>

#ifdef ERL2D_CLI  // the full test binary (tests/CMakeLists.txt), which knows where erl2d is

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nn/isa.h"
#include "support/run_cli.h"
#include "support/skip.h"
#include "nn/nn_test_support.h"

using erl2d::test::run_cli;
namespace fs = std::filesystem;
namespace nn = erl2d::nn;

namespace {

using erl2d::nn_test::runnable_isas;

std::string force(nn::Isa isa) { return std::string("ERL2D_ISA=") + nn::isa_name(isa); }

using erl2d::test::have_qemu;

// qemu-user warns about CPUID bits its TCG lacks; only erl2d's own lines matter.
std::string without_qemu_warnings(const std::string& s) {
  std::string out, line;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == '\n') {
      if (line.rfind("qemu-x86_64: warning", 0) != 0) out += line + "\n";
      line.clear();
    } else {
      line += s[i];
    }
  }
  return out;
}

}  // namespace

TEST_CASE("erl2d --version names the vector path, ERL2D_ISA forces it or is refused", "[nn][simd][cli]") {
  const auto native = run_cli("--version");
  INFO(native.output);
  CHECK(native.code == 0);
  CHECK(native.output.find(std::string("; isa ") + nn::isa_name(nn::widest_supported_isa()) + ")") !=
        std::string::npos);
  for (const nn::Isa isa : runnable_isas()) {
    const auto r = run_cli("--version", force(isa));
    INFO(r.output);
    CHECK(r.code == 0);
    CHECK(r.output.find(std::string("; isa ") + nn::isa_name(isa) + ")") != std::string::npos);
  }
  const auto bad = run_cli("golden golden --layer rng", "ERL2D_ISA=avx");
  INFO(bad.output);
  CHECK(bad.code == 2);
  CHECK(bad.output.find("ERL2D_ISA=avx: not a vector path; use sse2, avx2 or avx512") != std::string::npos);
  for (const nn::Isa isa : nn::kAllIsas)
    if (!nn::isa_supported(isa)) {
      const auto r = run_cli("--version", force(isa));
      INFO(r.output);
      CHECK(r.code == 2);
      CHECK(r.output.find("cannot run") != std::string::npos);
    }
}

TEST_CASE("the layer goldens and both smoke trials verify under every forced vector path",
          "[nn][simd][golden][whole-run]") {
  for (const nn::Isa isa : runnable_isas()) {
    INFO("ERL2D_ISA=" << nn::isa_name(isa));
    const auto layers = run_cli("golden golden", force(isa));
    INFO(layers.output);
    CHECK(layers.code == 0);
    for (const char* layer : {"det_math", "rng", "physics", "ppo_update", "train", "es_update"})
      CHECK(layers.output.find(std::string(layer) + std::string(12 - std::string(layer).size(), ' ') +
                               "identical") != std::string::npos);
    for (const auto& [config, golden] : {std::pair{"configs/smoke.toml", "golden/trial-smoke-erl.csv"},
                                         std::pair{"configs/smoke-rl-only.toml", "golden/trial-smoke-rl-only.csv"}}) {
      const fs::path dir = fs::temp_directory_path() / (std::string("erl2d_test_isa_") + nn::isa_name(isa));
      fs::remove_all(dir);
      const auto run = run_cli(std::string("run ") + config + " --trials 0-1 --threads 2 --out " + dir.string(),
                               force(isa));
      INFO(config << "\n" << run.output);
      REQUIRE(run.code == 0);
      const auto v = run_cli("verify " + dir.string() + " --golden " + golden, force(isa));
      INFO(v.output);
      CHECK(v.code == 0);
      fs::remove_all(dir);
    }
  }
}

TEST_CASE("configuration refuses ISA flags outside the registered kernel files", "[nn][simd][cmake]") {
  // A small project that uses cmake/Determinism.cmake as erl2d's own CMakeLists.txt does (CMake
  // wraps the message lines, so only short pieces of it are looked for).
  const fs::path dir = fs::temp_directory_path() / "erl2d_test_isa_cmake";
  auto configure = [&](const std::string& body) {
    fs::remove_all(dir);
    fs::create_directories(dir / "src/nn/simd");
    for (const char* f : {"a.cpp", "src/nn/simd/kernels_avx2.cpp"}) std::ofstream(dir / f) << "int f() { return 0; }\n";
    std::ofstream(dir / "CMakeLists.txt") << "cmake_minimum_required(VERSION 3.22)\nproject(t LANGUAGES CXX)\n"
                                          << "include(" ERL2D_SOURCE_DIR "/cmake/Determinism.cmake)\n"
                                          << body;
    return erl2d::test::run_shell("cmake -S '" + dir.string() + "' -B '" + (dir / "b").string() + "' 2>&1");
  };
  const auto ok = configure("add_library(t STATIC a.cpp src/nn/simd/kernels_avx2.cpp)\n"
                            "erl2d_isa_kernel(t src/nn/simd/kernels_avx2.cpp avx2)\n");
  INFO(ok.output);
  CHECK(ok.code == 0);
  const auto on_source = configure("add_library(t STATIC a.cpp)\n"
                                   "set_source_files_properties(a.cpp PROPERTIES COMPILE_OPTIONS -mavx2)\n");
  INFO(on_source.output);
  CHECK(on_source.code != 0);
  CHECK(on_source.output.find("'-mavx2'") != std::string::npos);
  const auto on_target = configure("add_library(t STATIC a.cpp)\ntarget_compile_options(t PRIVATE -mfma)\n");
  INFO(on_target.output);
  CHECK(on_target.code != 0);
  CHECK(on_target.output.find("'-mfma'") != std::string::npos);
  const auto other_file = configure("add_library(t STATIC a.cpp)\nerl2d_isa_kernel(t a.cpp avx2)\n");
  INFO(other_file.output);
  CHECK(other_file.code != 0);
  CHECK(other_file.output.find("kernel files") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("under qemu the CPUID choice is SSE2 on a Nehalem and AVX2 on a Haswell, and the goldens hold",
          "[nn][simd][qemu]") {
  if (!have_qemu()) ERL2D_SKIP("qemu-x86_64 (Debian package qemu-user) is not installed");
  if (erl2d::test::kAddressSanitizer) ERL2D_SKIP("qemu-user cannot host AddressSanitizer");
  const auto nehalem = run_cli("--version", erl2d::test::kNehalem);
  INFO(nehalem.output);
  CHECK(nehalem.output.find("; isa sse2)") != std::string::npos);
  const auto refused = run_cli("--version", "ERL2D_ISA=avx2 qemu-x86_64 -cpu Nehalem");
  INFO(refused.output);
  CHECK(refused.code == 2);
  CHECK(refused.output.find("ERL2D_ISA=avx2: this CPU or OS cannot run the avx2 path (the widest it supports is "
                            "sse2)") != std::string::npos);
  // Debian 12's qemu 7.2 emulates AVX2 (not AVX-512): the Haswell model takes the AVX2 path by
  // itself. The nn layer golden there (the Nehalem run of every layer is in tests/golden).
  const auto haswell = run_cli("--version", "qemu-x86_64 -cpu Haswell");
  const std::string hv = without_qemu_warnings(haswell.output);
  INFO(hv);
  CHECK(hv.find("; isa avx2)") != std::string::npos);
  const auto layer = run_cli("golden golden --layer ppo_update", "qemu-x86_64 -cpu Haswell");
  const std::string lv = without_qemu_warnings(layer.output);
  INFO(lv);
  CHECK(layer.code == 0);
  CHECK(lv.find("ppo_update  identical") != std::string::npos);
}

#endif
