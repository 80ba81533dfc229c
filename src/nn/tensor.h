#pragma once
// The dense types every nn structure is made of: owning, column-major, contiguous Eigen storage.
//
// Owning storage comes from Eigen's aligned allocator (16-byte aligned at baseline SSE2), so a
// tensor's alignment never varies between runs and Eigen's alignment-dependent code paths
// (peeling in reductions) always take the same branch. Never hand nn a misaligned Map.
#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

namespace erl2d::nn {

template <class T>
using MatrixT = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
template <class T>
using VectorT = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// The coefficients of an Eigen matrix or vector as one flat span (column-major order).
template <class M>
auto flat(M& m) {
  using Scalar = std::remove_pointer_t<decltype(m.data())>;
  return std::span<Scalar>(m.data(), static_cast<std::size_t>(m.size()));
}

}  // namespace erl2d::nn
