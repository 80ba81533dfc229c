// The dispatched float kernels (nn/isa.h, src/nn/simd/): every vector path this machine can run
// gives the same bits as the SSE2 path and as the reference arithmetic, on random shapes that
// include odd sizes and every remainder of every block; the backward products equal Eigen's
// GEMM bit for bit; no FMA instruction is anywhere in erl2d.
#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "nn/adam.h"
#include "nn/affine_kernel.h"
#include "nn/batched_tanh.h"
#include "nn/gaussian_policy.h"
#include "nn/isa.h"
#include "nn/mlp.h"
#include "nn/simd/kernel_table.h"
#ifdef ERL2D_CLI
#include "support/run_cli.h"
#include "nn/nn_test_support.h"
#endif

namespace {

using erl2d::Purpose;
using erl2d::Stream;
namespace nn = erl2d::nn;
namespace simd = erl2d::nn::simd;

using erl2d::nn_test::randoms;

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }

// Counts coefficients whose bits differ.
std::size_t differ(const std::vector<float>& a, const std::vector<float>& b) {
  std::size_t n = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += bits(a[i]) != bits(b[i]);
  return n;
}

using erl2d::nn_test::runnable_isas;

// Runs f with each runnable path active, restoring the path in use afterwards.
template <class F>
void for_each_path(F&& f) {
  const nn::Isa before = nn::active_isa();
  for (const nn::Isa isa : runnable_isas()) {
    nn::set_active_isa(isa);
    f(isa);
  }
  nn::set_active_isa(before);
}

using Mat = nn::MatrixT<float>;

using erl2d::nn_test::random_matrix;

std::vector<float> flat(const Mat& m) { return std::vector<float>(m.data(), m.data() + m.size()); }

}  // namespace

TEST_CASE("the path is named, parsed and chosen by CPUID", "[nn][simd]") {
  for (const nn::Isa isa : nn::kAllIsas) CHECK(nn::parse_isa(nn::isa_name(isa)) == isa);
  CHECK_FALSE(nn::parse_isa("avx"));
  CHECK_FALSE(nn::parse_isa(""));
  CHECK(nn::isa_supported(nn::Isa::kSse2));
  // AVX-512F implies AVX2 here (a machine with 512 and not 256 would be odd; the code requires it).
  if (nn::isa_supported(nn::Isa::kAvx512)) CHECK(nn::isa_supported(nn::Isa::kAvx2));
  for (const nn::Isa isa : nn::kAllIsas) {
    REQUIRE(simd::kernel_table(isa) != nullptr);
    CHECK(simd::kernel_table(isa)->isa == isa);
  }
  for (const nn::Isa isa : nn::kAllIsas)
    if (!nn::isa_supported(isa)) CHECK_THROWS_AS(nn::set_active_isa(isa), erl2d::InputError);
  WARN("paths this machine runs: " << runnable_isas().size() << " (widest " << nn::isa_name(nn::widest_supported_isa())
                                   << ")");
}

TEST_CASE("affine kernel: every path equals the scalar reference bit for bit", "[nn][simd]") {
  Stream rng(21, Purpose::kTest, {1});
  std::size_t bad = 0, total = 0;
  // Rows cross every block (64 and 16 at AVX-512, 32 and 8 at AVX2, 16 and 4 at SSE2, scalar
  // tail); samples cross the sample blocks (4 and 2) and the lone-sample loop.
  for (int out : {1, 3, 4, 5, 7, 8, 9, 15, 16, 17, 23, 31, 32, 33, 47, 63, 64, 65, 79, 80, 97})
    for (int in : {1, 2, 7, 24, 64})
      for (int n : {1, 2, 3, 4, 5, 7, 9}) {
        const int ldx = in + 3, ldz = out + 1;
        const auto W = randoms(rng, static_cast<std::size_t>(out) * in);
        const auto b = randoms(rng, out);
        const auto X = randoms(rng, static_cast<std::size_t>(ldx) * n);
        std::vector<float> ref(static_cast<std::size_t>(ldz) * n, 0.0f);
        nn::affine_columns_scalar(W.data(), out, in, b.data(), X.data(), ldx, ref.data(), ldz, n);
        for_each_path([&](nn::Isa) {
          std::vector<float> z(ref.size(), 0.0f);
          nn::affine_columns(W.data(), out, in, b.data(), X.data(), ldx, z.data(), ldz, n);
          bad += differ(z, ref);
          total += z.size();
        });
      }
  INFO(bad << " of " << total << " coefficients differ");
  CHECK(bad == 0);
}

TEST_CASE("backward products: every path equals Eigen's GEMM bit for bit", "[nn][simd]") {
  Stream rng(22, Purpose::kTest, {2});
  std::size_t bad = 0, total = 0, shapes = 0;
  // m crosses Eigen's row classes (multiples of 8, one packet of 4, the last m % 4 rows) and the
  // kernels' blocks; n crosses Eigen's column blocks of 4; depth crosses the peel of 8 and of 4.
  const std::vector<int> ms{2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17, 24, 31, 33, 60, 64, 65, 70};
  const std::vector<int> ns{2, 3, 4, 5, 6, 7, 8, 9, 13, 24, 56, 64, 67};
  const std::vector<int> depths{1, 2, 3, 4, 5, 7, 8, 9, 11, 15, 16, 17, 24, 56, 63, 64, 65, 100};
  // Large shapes, where Eigen blocks the rows and columns into panels (wide hidden layers).
  const std::vector<std::array<int, 3>> large{{256, 200, 64}, {130, 300, 300}, {512, 64, 64}, {77, 515, 129}};
  for (std::size_t q = 0; q < ms.size() * ns.size() + large.size(); ++q) {
    const bool big = q >= ms.size() * ns.size();
    const std::size_t b = q - ms.size() * ns.size();
    const int m = big ? large[b][0] : ms[q % ms.size()], n = big ? large[b][1] : ns[q / ms.size()];
    const int depth = big ? large[b][2] : depths[q % depths.size()];
    if (!simd::eigen_gemm_path(m, n, depth)) continue;
    ++shapes;
    // Weight-gradient form: A = d (m x depth, contiguous rows), X read as a^T (depth x n) from
    // a (n x depth): Eigen's d * a^T.
    const Mat d = random_matrix(rng, m, depth), a = random_matrix(rng, n, depth);
    Mat ref(m, n);
    ref.noalias() = d * a.transpose();
    // Input-gradient form: W (depth x m), X = e (depth x n): Eigen's W^T * e, then through tanh.
    const Mat w = random_matrix(rng, depth, m), e = random_matrix(rng, depth, n), t = random_matrix(rng, m, n);
    const Mat wt = w.transpose();
    Mat ref2(m, n);
    ref2.noalias() = w.transpose() * e;
    Mat ref3 = ref2;
    ref3.array() *= (1.0f - t.array().square());
    for_each_path([&](nn::Isa) {
      const simd::KernelTable& k = simd::kernels();
      Mat z(m, n), z2(m, n), z3(m, n);
      k.product(simd::ProductArgs{d.data(), m, m, n, depth, a.data(), 1, n, z.data(), m});
      k.product(simd::ProductArgs{wt.data(), m, m, n, depth, e.data(), depth, 1, z2.data(), m});
      k.product(simd::ProductArgs{wt.data(), m, m, n, depth, e.data(), depth, 1, z3.data(), m, t.data(), m});
      bad += differ(flat(z), flat(ref)) + differ(flat(z2), flat(ref2)) + differ(flat(z3), flat(ref3));
      total += 3 * z.size();
    });
  }
  INFO(bad << " of " << total << " coefficients differ over " << shapes << " shapes");
  CHECK(shapes > 200);
  CHECK(bad == 0);
}

TEST_CASE("the Eigen GEMM order matters: a plain sequential sum differs for the odd row classes",
          "[nn][simd]") {
  // Guards the test above against a vacuous pass: rows past the last multiple of 8 are summed
  // by Eigen in split lanes, which a sequential sum does not reproduce for every coefficient.
  Stream rng(23, Purpose::kTest, {3});
  const int m = 7, n = 8, depth = 64;
  const Mat d = random_matrix(rng, m, depth), a = random_matrix(rng, n, depth);
  Mat ref(m, n);
  ref.noalias() = d * a.transpose();
  std::size_t differ_seq = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      float acc = 0.0f;
      for (int k = 0; k < depth; ++k) acc = acc + d(i, k) * a(j, k);
      differ_seq += bits(acc + 0.0f) != bits(ref(i, j));
    }
  CHECK(differ_seq > 0);
}

TEST_CASE("tanh kernel: every path equals rational_tanh, special values included", "[nn][simd]") {
  Stream rng(24, Purpose::kTest, {4});
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t bad = 0, total = 0;
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 33, 64, 65, 100, 257}) {
    std::vector<float> x = randoms(rng, n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = i % 11;
      if (c == 1) x[i] *= 8.0f;                 // beyond the clamp
      if (c == 2) x[i] *= 1e-4f;                // below kTiny
      if (c == 3) x[i] = (i & 1) ? -0.0f : 0.0f;
      if (c == 4) x[i] = (i & 1) ? -inf : inf;
      if (c == 5) x[i] = nan;
      if (c == 6) x[i] = 0.0004f;
    }
    std::vector<float> ref(n);
    for (std::size_t i = 0; i < n; ++i) ref[i] = nn::rational_tanh(x[i]);
    for_each_path([&](nn::Isa) {
      std::vector<float> z = x;
      nn::tanh_inplace(z.data(), n);
      bad += differ(z, ref);
      total += n;
    });
  }
  INFO(bad << " of " << total << " values differ");
  CHECK(bad == 0);
}

TEST_CASE("Adam kernel: every path equals the per-coefficient arithmetic", "[nn][simd]") {
  Stream rng(25, Purpose::kTest, {5});
  std::size_t bad = 0, total = 0;
  const nn::AdamStepScalars k{0.9, 1.0 - 0.9, 0.999, 1.0 - 0.999, -(3e-4 / (1.0 - 0.9 * 0.9)),
                              std::sqrt(1.0 - 0.999 * 0.999), 1e-5};
  const float b1 = static_cast<float>(k.beta1), omb1 = static_cast<float>(k.one_minus_beta1);
  const float b2 = static_cast<float>(k.beta2), omb2 = static_cast<float>(k.one_minus_beta2);
  const float neg = static_cast<float>(k.neg_step_size), bc2 = static_cast<float>(k.bias_correction2_sqrt);
  const float eps = static_cast<float>(k.eps);
  for (std::size_t n : {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 33, 64, 65, 513, 1601}) {
    const auto p0 = randoms(rng, n), g = randoms(rng, n), m0 = randoms(rng, n);
    std::vector<float> v0 = randoms(rng, n);
    for (float& x : v0) x = x * x;
    std::vector<float> rp = p0, rm = m0, rv = v0;
    for (std::size_t i = 0; i < n; ++i) {
      rm[i] = rm[i] * b1 + omb1 * g[i];
      rv[i] = rv[i] * b2 + (omb2 * g[i]) * g[i];
      const float denom = std::sqrt(rv[i]) / bc2 + eps;
      rp[i] = rp[i] + neg * (rm[i] / denom);
    }
    for_each_path([&](nn::Isa) {
      std::vector<float> p = p0, m = m0, v = v0;
      nn::adam_update(p, g, m, v, k);
      bad += differ(p, rp) + differ(m, rm) + differ(v, rv);
      total += 3 * n;
    });
  }
  INFO(bad << " of " << total << " values differ");
  CHECK(bad == 0);
}

TEST_CASE("a policy's forward, backward and gradients are the same bits on every path", "[nn][simd]") {
  // Odd widths (obs 13, act 6, hidden 37 and 20) reach every remainder of the kernels and every
  // Eigen row class; batches 64 and 9 (a short last minibatch).
  for (const int batch : {64, 9}) {
    Stream init(7, Purpose::kPolicyInit, {1});
    nn::PolicyDef def;
    def.hidden = {37, 20};
    nn::GaussianPolicy policy(13, 6, init, def);
    Stream data(8, Purpose::kTest, {static_cast<std::uint64_t>(batch)});
    const Mat obs = random_matrix(data, 13, batch), dmu = random_matrix(data, 6, batch);
    const Mat dv = random_matrix(data, 1, batch);
    std::vector<std::vector<float>> first;
    for_each_path([&](nn::Isa isa) {
      nn::PolicyWorkspace ws = policy.make_workspace(64);
      nn::PolicyGradients g = policy.zero_gradients();
      std::vector<std::vector<float>> got;
      got.push_back(flat(Mat(policy.mean_batch(obs, ws))));
      policy.actor_backward(dmu, ws, g);
      got.push_back(flat(Mat(policy.value_batch(obs, ws))));
      policy.critic_backward(dv, ws, g);
      nn::for_each_tensor([&got](auto t) { got.emplace_back(t.begin(), t.end()); }, g);
      nn::PolicyScratch s = policy.make_scratch();
      std::vector<float> mu(6);
      policy.mean(std::span<const float>(obs.col(batch - 1).data(), 13), mu, s);
      got.push_back(mu);
      if (first.empty()) {
        first = got;
        return;
      }
      REQUIRE(got.size() == first.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        INFO("path " << nn::isa_name(isa) << ", batch " << batch << ", output " << i);
        CHECK(differ(got[i], first[i]) == 0);
      }
    });
  }
}

#ifdef ERL2D_CLI  // the full test binary (tests/CMakeLists.txt), which knows where erl2d is
TEST_CASE("no FMA instruction anywhere in erl2d, and the wide kernels are in it", "[nn][simd][whole-run]") {
  // objdump's mnemonics for every fused multiply-add family (FMA3 vfmadd/vfmsub/vfnmadd/vfnmsub
  // and their addsub forms, FMA4's vfmaddps...): one would round once where the kernels round twice.
  const std::string dump = "objdump -d --no-show-raw-insn '" ERL2D_CLI "'";
  const auto fma = erl2d::test::run_shell(dump + " | grep -cE '\\svfn?m(add|sub)' || true");
  INFO(fma.output);
  CHECK(std::stoi(fma.output) == 0);
  // The AVX-512F and AVX2 bodies are linked (their registers appear in the code).
  const auto zmm = erl2d::test::run_shell(dump + " | grep -c '%zmm' || true");
  const auto ymm = erl2d::test::run_shell(dump + " | grep -c '%ymm' || true");
  CHECK(std::stoi(zmm.output) > 100);
  CHECK(std::stoi(ymm.output) > 100);
}
#endif
