#pragma once
// A 64-bit hash of a parameter set: every tensor's length and raw coefficient bits, in
// for_each_tensor order. Equal hashes mean (with overwhelming probability) equal bits.
#include <cstdint>

#include "core/hash.h"

namespace erl2d::nn {

template <class P>
std::uint64_t hash_params(const P& params) {
  Hasher h;
  for_each_tensor(
      [&h](auto t) {
        h.u64(t.size());
        h.bytes(t.data(), t.size_bytes());
      },
      params);
  return h.value();
}

}  // namespace erl2d::nn
