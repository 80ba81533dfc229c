// The "other machine" is real: with FMA/AVX masked, glibc's double exp, log and sin give other
// bits over a dense grid, while erl2d's deterministic functions give identical bits.
#include <catch2/catch.hpp>

#include "support/skip.h"

#include <array>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include "support/run_cli.h"

namespace {

std::map<std::string, std::string> run_probe(const std::string& env_prefix) {
  const std::string cmd = env_prefix + " '" ERL2D_MATH_PROBE "'";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  REQUIRE(p);
  std::map<std::string, std::string> out;
  std::array<char, 256> line{};
  while (fgets(line.data(), line.size(), p.get())) {
    std::istringstream ss(line.data());
    std::string k, v;
    ss >> k >> v;
    out[k] = v;
  }
  return out;
}

}  // namespace

TEST_CASE("glibc changes bits under the hwcaps mask while erl2d's functions do not", "[core][det_math][other_machine]") {
  if (!__builtin_cpu_supports("fma") || !__builtin_cpu_supports("avx2"))
    ERL2D_SKIP("this CPU has no FMA/AVX2: glibc takes its baseline code path natively, so the mask changes nothing here");
  const auto native = run_probe("env -u GLIBC_TUNABLES");
  const auto masked = run_probe(erl2d::test::kHwcapsMask);
  REQUIRE(native.count("erl2d_det"));
  REQUIRE(masked.count("erl2d_det"));
  INFO("native det " << native.at("erl2d_det") << ", masked det " << masked.at("erl2d_det"));
  CHECK(native.at("erl2d_det") == masked.at("erl2d_det"));
  for (const char* f : {"glibc_exp", "glibc_log", "glibc_sin"}) {
    INFO(f << ": native " << native.at(f) << ", masked " << masked.at(f));
    CHECK(native.at(f) != masked.at(f));
  }
}
