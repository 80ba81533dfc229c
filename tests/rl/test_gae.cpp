#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "rl/gae.h"

TEST_CASE("GAE matches a hand computation with a truncation bootstrap", "[rl][gae]") {
  // Three steps, gamma 0.9, lambda 0.5, episode cut by the time limit with V(s_3) = 2.
  const std::vector<float> r = {1.0f, 0.0f, 2.0f}, v = {0.5f, 1.0f, 1.5f};
  std::vector<float> adv(3), ret(3);
  erl2d::rl::compute_gae(r, v, 2.0f, 0.9, 0.5, adv, ret);
  // deltas: d2 = 2 + 0.9*2 - 1.5 = 2.3; d1 = 0 + 0.9*1.5 - 1 = 0.35; d0 = 1 + 0.9*1 - 0.5 = 1.4
  // A2 = 2.3; A1 = 0.35 + 0.45*2.3 = 1.385; A0 = 1.4 + 0.45*1.385 = 2.02325
  CHECK(adv[2] == Approx(2.3));
  CHECK(adv[1] == Approx(1.385));
  CHECK(adv[0] == Approx(2.02325));
  CHECK(ret[0] == Approx(2.52325));
  CHECK(ret[2] == Approx(3.8));
  // Without the bootstrap (V(s_3) = 0) the last advantage loses gamma * V(s_3).
  erl2d::rl::compute_gae(r, v, 0.0f, 0.9, 0.5, adv, ret);
  CHECK(adv[2] == Approx(0.5));
}

TEST_CASE("GAE with lambda 1 gives discounted returns minus values", "[rl][gae]") {
  const std::vector<float> r = {1, 2, 3, 4}, v = {0.1f, 0.2f, 0.3f, 0.4f};
  std::vector<float> adv(4), ret(4);
  erl2d::rl::compute_gae(r, v, 5.0f, 0.5, 1.0, adv, ret);
  const double g3 = 4 + 0.5 * 5, g2 = 3 + 0.5 * g3, g1 = 2 + 0.5 * g2, g0 = 1 + 0.5 * g1;
  CHECK(ret[0] == Approx(g0));
  CHECK(ret[1] == Approx(g1));
  CHECK(ret[3] == Approx(g3));
  CHECK(adv[0] == Approx(g0 - 0.1));
}

TEST_CASE("GAE stops at a terminal step and leaves the rest as without terminals", "[rl][gae]") {
  // Four steps, the second terminal (an episode ended by the health rule), the rollout cut after the fourth.
  const std::vector<float> r = {1.0f, 0.5f, 2.0f, 1.0f}, v = {0.5f, 1.0f, 1.5f, 0.25f};
  const std::vector<std::uint8_t> terminal = {0, 1, 0, 0};
  std::vector<float> adv(4), ret(4);
  erl2d::rl::compute_gae(r, v, 3.0f, 0.9, 0.5, adv, ret, terminal);
  // The second episode (steps 2, 3) as its own truncated rollout: d3 = 1 + 0.9*3 - 0.25 = 3.45,
  // d2 = 2 + 0.9*0.25 - 1.5 = 0.725, A3 = 3.45, A2 = 0.725 + 0.45*3.45 = 2.2775.
  CHECK(adv[3] == Approx(3.45));
  CHECK(adv[2] == Approx(2.2775));
  // The terminal step: no bootstrap, nothing of step 2 reaches back: A1 = 0.5 - 1 = -0.5.
  CHECK(adv[1] == Approx(-0.5));
  CHECK(ret[1] == Approx(0.5));  // the reward itself
  // Step 0 sees the terminal step's value: d0 = 1 + 0.9*1 - 0.5 = 1.4, A0 = 1.4 + 0.45*(-0.5) = 1.175.
  CHECK(adv[0] == Approx(1.175));
  // All-zero flags give exactly the bits of no flags.
  std::vector<float> adv_none(4), ret_none(4), adv_zero(4), ret_zero(4);
  erl2d::rl::compute_gae(r, v, 3.0f, 0.9, 0.5, adv_none, ret_none);
  erl2d::rl::compute_gae(r, v, 3.0f, 0.9, 0.5, adv_zero, ret_zero, std::vector<std::uint8_t>(4, 0));
  CHECK(adv_none == adv_zero);
  CHECK(ret_none == ret_zero);
  CHECK(adv_none != adv);
}
