#pragma once
// Orthogonal weight initialisation, as torch.nn.init.orthogonal_ but from an erl2d Stream.
#include "core/rng.h"
#include "nn/tensor.h"

namespace erl2d::nn {

// Overwrites w (its shape rows x cols is kept) with gain * Q, Q having orthonormal columns
// (rows >= cols) or orthonormal rows (rows < cols). Draws rows*cols standard normals from rng
// (Stream::normal, row-major order as torch fills its tensor), QR-decomposes the tall
// orientation in double (Eigen HouseholderQR), takes the thin Q, multiplies column c by the sign
// of R(c,c) (sign 0 taken as +1, where torch would zero the column), transposes back for wide
// shapes, scales by gain and rounds once to T.
template <class T>
void orthogonal_init(MatrixT<T>& w, Stream& rng, double gain);

extern template void orthogonal_init<float>(MatrixT<float>&, Stream&, double);
extern template void orthogonal_init<double>(MatrixT<double>&, Stream&, double);

}  // namespace erl2d::nn
