#include "nn/orthogonal_init.h"

#include <Eigen/QR>

#include "nn/eigen_setup.h"

namespace erl2d::nn {

template <class T>
void orthogonal_init(MatrixT<T>& w, Stream& rng, double gain) {
  init_eigen();  // the blocked Householder QR uses GEMM: fixed blocking, as everywhere
  const Eigen::Index rows = w.rows(), cols = w.cols();
  if (rows == 0 || cols == 0) return;
  Eigen::MatrixXd a(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) a(i, j) = rng.normal();
  const bool wide = rows < cols;
  if (wide) a.transposeInPlace();  // now a.rows() >= a.cols()
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(a.rows(), a.cols());
  for (Eigen::Index c = 0; c < a.cols(); ++c)
    if (qr.matrixQR()(c, c) < 0.0) q.col(c) = -q.col(c);
  if (wide) q.transposeInPlace();
  w = (gain * q).cast<T>();
}

template void orthogonal_init<float>(MatrixT<float>&, Stream&, double);
template void orthogonal_init<double>(MatrixT<double>&, Stream&, double);

}  // namespace erl2d::nn
