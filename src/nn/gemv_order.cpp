#include "nn/gemv_order.h"

#include <algorithm>

namespace erl2d::nn {

void gemv_row_of_outer(const float* a, std::ptrdiff_t lda, int in, int batch, const float* d, float* g) {
  // Eigen's block_cols heuristic (GeneralMatrixVector.h): the matrix here is a (in x batch).
  const int block = batch < 128 ? batch : (static_cast<std::size_t>(lda) * sizeof(float) < 32000 ? 16 : 4);
  for (int j = 0; j < in; ++j) g[j] = 0.0f;
  constexpr int kChunk = 64;  // outputs per pass: the block's partial sums stay in a local array
  for (int j0 = 0; j0 < in; j0 += kChunk) {
    const int jn = std::min(in - j0, kChunk);
    for (int k2 = 0; k2 < batch; k2 += block) {
      const int kend = std::min(k2 + block, batch);
      float c[kChunk];
      for (int j = 0; j < jn; ++j) c[j] = 0.0f;
      for (int k = k2; k < kend; ++k) {
        const float* col = a + static_cast<std::ptrdiff_t>(k) * lda + j0;
        const float dk = d[k];
        for (int j = 0; j < jn; ++j) c[j] = c[j] + col[j] * dk;
      }
      for (int j = 0; j < jn; ++j) g[j0 + j] = g[j0 + j] + c[j];
    }
  }
}

void gemv_transposed(const float* w, std::ptrdiff_t ldw, int in, int out, const float* x, float* z) {
  const int end4 = out & ~3;
  for (int i = 0; i < in; ++i) {
    const float* row = w + static_cast<std::ptrdiff_t>(i) * ldw;
    float c[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    int j = 0;
    for (; j < end4; j += 4)
      for (int q = 0; q < 4; ++q) c[q] = c[q] + row[j + q] * x[j + q];
    float acc = (c[0] + c[2]) + (c[1] + c[3]);
    for (; j < out; ++j) acc = acc + row[j] * x[j];
    z[i] = 0.0f + acc;
  }
}

}  // namespace erl2d::nn
