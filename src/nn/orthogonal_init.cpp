#include "nn/orthogonal_init.h"

#include <Eigen/QR>

#include "nn/eigen_setup.h"
#include "nn/sse2_double.h"

namespace erl2d::nn {

// The QR runs over Sse2Double (sse2_double.h): Eigen's HouseholderQR with the x86-64 SSE2 build's
// packet structure and packet arithmetic on every architecture, so the initial weights, and all
// that is trained from them, are the same bits on aarch64 as on x86-64 (where they equal Eigen's
// double, tests/nn/test_sse2_double.cpp). On aarch64 this file alone gets Eigen's vectorisation
// without NEON (src/nn/CMakeLists.txt); it instantiates Eigen for Sse2Double only.
template <class T>
void orthogonal_init(MatrixT<T>& w, Stream& rng, double gain) {
  using Matrix = Eigen::Matrix<Sse2Double, Eigen::Dynamic, Eigen::Dynamic>;
  init_eigen();  // the blocked Householder QR uses GEMM: fixed blocking, as everywhere
  const Eigen::Index rows = w.rows(), cols = w.cols();
  if (rows == 0 || cols == 0) return;
  const bool wide = rows < cols;
  // The tall orientation (a.rows() >= a.cols()); the normals row-major in w's shape, as torch.
  Matrix a(wide ? cols : rows, wide ? rows : cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) (wide ? a(j, i) : a(i, j)) = Sse2Double(rng.normal());
  const Eigen::HouseholderQR<Matrix> qr(a);
  Matrix q = qr.householderQ() * Matrix::Identity(a.rows(), a.cols());
  for (Eigen::Index c = 0; c < a.cols(); ++c)
    if (qr.matrixQR()(c, c).v < 0.0) q.col(c) = -q.col(c);
  // gain * q in double, rounded once to T (what (gain * q).cast<T>() computed).
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) w(i, j) = static_cast<T>(gain * (wide ? q(j, i) : q(i, j)).v);
}

template void orthogonal_init<float>(MatrixT<float>&, Stream&, double);
template void orthogonal_init<double>(MatrixT<double>&, Stream&, double);

}  // namespace erl2d::nn
