#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>

#include "nn/adam.h"
#include "nn/mlp.h"

using erl2d::nn::AdamDef;
using erl2d::nn::MlpParams;

namespace {

// One layer 1 -> 5: a 5-coefficient weight (four SSE2 lanes and a scalar tail) and a 5-bias.
template <class T>
MlpParams<T> filled(T value) {
  MlpParams<T> p = erl2d::nn::Mlp<T>({1, 5}).zero_params();
  p.layers[0].weight.setConstant(value);
  p.layers[0].bias.setConstant(value);
  return p;
}

}  // namespace

TEST_CASE("Adam matches a hand-computed two-step example", "[nn][adam]") {
  // lr 0.1, beta1 0.9, beta2 0.999, eps 1e-5; p0 = 1, g1 = 0.5, g2 = -0.25.
  // t=1: m = 0.05, v = 0.00025; m_hat = 0.05/0.1 = 0.5, v_hat = 0.00025/0.001 = 0.25;
  //      p1 = 1 - 0.1 * 0.5 / (0.5 + 1e-5) = 0.90000199996...
  // t=2: m = 0.045 - 0.025 = 0.02, v = 0.00024975 + 0.0000625 = 0.00031225;
  //      m_hat = 0.02/0.19 = 0.1052631579, v_hat = 0.00031225/0.001999 = 0.1562031016, sqrt = 0.3952253807;
  //      p2 = p1 - 0.1 * 0.1052631579 / (0.3952253807 + 1e-5) = 0.87336896986...
  const AdamDef def{0.1, 0.9, 0.999, 1e-5};
  for (int precision = 0; precision < 2; ++precision) {
    auto run = [&](auto one) {
      using T = decltype(one);
      MlpParams<T> p = filled<T>(1);
      auto state = erl2d::nn::make_adam_state(p);
      erl2d::nn::adam_step(state, def, p, filled<T>(T(0.5)));
      const double tol = sizeof(T) == 4 ? 1e-6 : 1e-13;
      for (int k = 0; k < 5; ++k) {
        CHECK(p.layers[0].weight(k) == Approx(0.9000019999600007).epsilon(tol));
        CHECK(state.m.layers[0].weight(k) == Approx(0.05).epsilon(tol));
        CHECK(state.v.layers[0].weight(k) == Approx(0.00025).epsilon(tol));
      }
      erl2d::nn::adam_step(state, def, p, filled<T>(T(-0.25)));
      for (int k = 0; k < 5; ++k) {
        CHECK(p.layers[0].weight(k) == Approx(0.873368969863388).epsilon(tol));
        CHECK(p.layers[0].bias(k) == Approx(0.873368969863388).epsilon(tol));
        CHECK(state.m.layers[0].weight(k) == Approx(0.02).epsilon(tol));
        CHECK(state.v.layers[0].weight(k) == Approx(0.00031225).epsilon(tol));
      }
      CHECK(state.step == 2);
      CHECK(state.beta1_power == 0.9 * 0.9);
      CHECK(state.beta2_power == 0.999 * 0.999);
      return p;
    };
    if (precision == 0) {
      const MlpParams<float> p = run(0.0f);
      // SSE2 lanes (coefficients 0-3) and the scalar tail (4) give the same bits.
      for (int k = 1; k < 5; ++k)
        CHECK(std::bit_cast<std::uint32_t>(p.layers[0].weight(k)) == std::bit_cast<std::uint32_t>(p.layers[0].weight(0)));
    } else {
      run(0.0);
    }
  }
}

TEST_CASE("Adam defaults are the PPO reference's", "[nn][adam]") {
  const AdamDef def;
  CHECK(def.lr == 3e-4);
  CHECK(def.beta1 == 0.9);
  CHECK(def.beta2 == 0.999);
  CHECK(def.eps == 1e-5);
}
