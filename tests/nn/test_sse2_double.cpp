// nn/sse2_double.h: Eigen's Householder QR over Sse2Double gives, bit for bit, what Eigen's double
// gives in the x86-64 (SSE2) build, the bits the goldens pin, on shapes that take every path of
// the QR and of its Householder sequence (unblocked below 48 columns, blocked from 48 on, the
// sequence applied by blocks from 48 reflectors on); and a plain scalar evaluation would not, so
// the comparison cannot pass by accident. On aarch64 the layer goldens are this test's evidence
// (Eigen's double is not the x86-64 one there).
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>

#include <Eigen/QR>

#include "core/rng.h"
#include "nn/eigen_setup.h"
#include "nn/sse2_double.h"

#if defined(__x86_64__)
namespace {

using erl2d::nn::Sse2Double;
using Sse2Matrix = Eigen::Matrix<Sse2Double, Eigen::Dynamic, Eigen::Dynamic>;

template <class M>
M thin_q(const M& a) {
  const Eigen::HouseholderQR<M> qr(a);
  return qr.householderQ() * M::Identity(a.rows(), a.cols());
}

}  // namespace

TEST_CASE("Eigen's QR over Sse2Double gives Eigen's double bits (x86-64 SSE2)", "[nn][sse2_double]") {
  erl2d::nn::init_eigen();
  erl2d::Stream rng(31, erl2d::Purpose::kTest);
  int shapes = 0, scalar_order_differs = 0;
  for (int rows : {1, 2, 3, 5, 8, 17, 27, 47, 48, 49, 63, 64, 65, 97, 130}) {
    for (int cols : {1, 2, 4, 5, 17, 27, 47, 48, 49, 64, 65, 97, 130}) {
      if (cols > rows) continue;
      Eigen::MatrixXd a(rows, cols);
      for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = rng.normal();
      Sse2Matrix b(rows, cols);
      for (Eigen::Index i = 0; i < a.size(); ++i) b.data()[i] = a.data()[i];
      const Eigen::MatrixXd qa = thin_q(a);
      const Sse2Matrix qb = thin_q(b);
      bool same = true;
      for (Eigen::Index i = 0; i < qa.size(); ++i)
        same = same && std::bit_cast<std::uint64_t>(qa.data()[i]) == std::bit_cast<std::uint64_t>(qb.data()[i].v);
      INFO(rows << " x " << cols);
      CHECK(same);
      // The same QR by Eigen's scalar paths (lazy, coefficient-wise products): not these bits.
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
      Eigen::MatrixXd seq = Eigen::MatrixXd::Identity(rows, cols);
      for (Eigen::Index k = std::min(rows, cols) - 1; k >= 0; --k) {
        const Eigen::Index n = rows - k;
        Eigen::VectorXd v(n);
        v(0) = 1.0;
        v.tail(n - 1) = qr.matrixQR().col(k).tail(n - 1);
        for (Eigen::Index c = 0; c < cols; ++c) {
          double dot = 0;
          for (Eigen::Index i = 0; i < n; ++i) dot += v(i) * seq(k + i, c);
          for (Eigen::Index i = 0; i < n; ++i) seq(k + i, c) -= qr.hCoeffs()(k) * v(i) * dot;
        }
      }
      bool seq_same = true;
      for (Eigen::Index i = 0; i < qa.size(); ++i)
        seq_same = seq_same && std::bit_cast<std::uint64_t>(qa.data()[i]) == std::bit_cast<std::uint64_t>(seq.data()[i]);
      scalar_order_differs += !seq_same;
      ++shapes;
    }
  }
  CHECK(shapes > 80);
  CHECK(scalar_order_differs > shapes / 2);
}
#endif
