#include "golden/rng_golden.h"

#include <fmt/format.h>

#include <vector>

#include "core/rng.h"
#include "golden/build_stamp.h"

namespace erl2d::golden {
namespace {

struct Key {
  std::uint64_t seed;                   // trial seed
  Purpose purpose;                      // what the stream is for
  std::vector<std::uint64_t> indices;   // generation, individual, episode ... (up to 3 here)
};

// The streams: seeds of every size, each purpose, 0 to 3 indices.
const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {0, Purpose::kTest, {}},
      {1, Purpose::kSimActions, {}},
      {7, Purpose::kEnvReset, {0}},
      {0x0123456789abcdefull, Purpose::kPolicyInit, {3}},
      {42, Purpose::kPolicySample, {1, 2}},
      {42, Purpose::kMinibatch, {1, 2, 3}},
      {0xffffffffffffffffull, Purpose::kMutation, {5, 9}},
      {0x9e3779b97f4a7c15ull, Purpose::kSelection, {0, 0, 0}},
  };
  return k;
}

Stream make(const Key& k) {
  switch (k.indices.size()) {
    case 0: return Stream(k.seed, k.purpose);
    case 1: return Stream(k.seed, k.purpose, {k.indices[0]});
    case 2: return Stream(k.seed, k.purpose, {k.indices[0], k.indices[1]});
    default: return Stream(k.seed, k.purpose, {k.indices[0], k.indices[1], k.indices[2]});
  }
}

// "seed=42;purpose=5;indices=1.2.3": one word, no commas.
std::string label(const Key& k) {
  std::string idx;
  for (std::uint64_t i : k.indices) {
    if (!idx.empty()) idx += '.';
    idx += std::to_string(i);
  }
  return fmt::format("seed={:x};purpose={};indices={}", k.seed, static_cast<std::uint32_t>(k.purpose),
                     idx.empty() ? "none" : idx);
}

constexpr int kDraws = 6;  // draws per stream and quantity

}  // namespace

GoldenFile make_rng_golden() {
  GoldenFile g;
  g.name = "rng";
  g.set_meta("what", "Philox streams (src/core/rng.h): each column of a row is the draw-th value of a fresh "
                     "stream of that key; below: n; split: the child split(index)");
  g.set_meta("command", "erl2d golden golden --write (tools/update-golden)");
  stamp_build(g);
  Section words{"words", {{"stream", Kind::kText, true}, {"draw", Kind::kInt, true}, {"next_u32", Kind::kInt},
                          {"next_u64", Kind::kHash}}, {}, {}};
  Section uniform{"uniform", {{"stream", Kind::kText, true}, {"draw", Kind::kInt, true},
                              {"uniform_float", Kind::kF32}, {"uniform_double", Kind::kF64},
                              {"uniform_m1_1", Kind::kF64}, {"normal", Kind::kF64}}, {}, {}};
  Section below{"below", {{"stream", Kind::kText, true}, {"n", Kind::kHash, true}, {"draw", Kind::kInt, true},
                          {"value", Kind::kHash}}, {}, {}};
  Section split{"split", {{"stream", Kind::kText, true}, {"index", Kind::kHash, true}, {"draw", Kind::kInt, true},
                          {"next_u32", Kind::kInt}, {"normal", Kind::kF64}}, {}, {}};
  for (const Key& k : keys()) {
    const std::string name = label(k);
    Stream w32 = make(k), w64 = make(k), uf = make(k), ud = make(k), um = make(k), nd = make(k);
    for (int d = 0; d < kDraws; ++d) {
      words.add({text_cell(name), int_cell(d), int_cell(w32.next_u32()), hash_cell(w64.next_u64())});
      uniform.add({text_cell(name), int_cell(d), f32_cell(uf.uniform_float()), f64_cell(ud.uniform_double()),
                   f64_cell(um.uniform(-1.0, 1.0)), f64_cell(nd.normal())});
    }
    for (std::uint64_t n : {1ull, 2ull, 10ull, 1000003ull, 0x8000000000000001ull}) {
      Stream b = make(k);
      for (int d = 0; d < 3; ++d) below.add({text_cell(name), hash_cell(n), int_cell(d), hash_cell(b.below(n))});
    }
    Stream parent = make(k);
    parent.next_u64();  // a child does not depend on how much its parent was used
    for (std::uint64_t i : {0ull, 1ull, 1ull << 40}) {
      Stream a = parent.split(i), b = parent.split(i);
      for (int d = 0; d < 3; ++d) split.add({text_cell(name), hash_cell(i), int_cell(d), int_cell(a.next_u32()), f64_cell(b.normal())});
    }
  }
  g.sections = {words, uniform, below, split};
  return g;
}

}  // namespace erl2d::golden
