#include "nn/mlp.h"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "nn/affine_kernel.h"
#include "nn/batched_tanh.h"
#include "nn/eigen_setup.h"
#include "nn/gemv_order.h"
#include "nn/orthogonal_init.h"
#include "nn/simd/kernel_table.h"

namespace erl2d::nn {
namespace {

// Gives every buffer `cols` columns (contents are not kept: forward rewrites them).
template <class T>
void grow(std::vector<MatrixT<T>>& ms, int cols) {
  for (auto& m : ms) m.resize(m.rows(), cols);
}

}  // namespace

template <class T>
Mlp<T>::Mlp(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  init_eigen();
  if (sizes_.size() < 2) throw std::invalid_argument("nn::Mlp: need at least an input and an output width");
  for (int s : sizes_)
    if (s < 1) throw std::invalid_argument("nn::Mlp: every layer width must be >= 1, got " + std::to_string(s));
}

template <class T>
MlpParams<T> Mlp<T>::zero_params() const {
  MlpParams<T> p;
  p.layers.resize(sizes_.size() - 1);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    p.layers[l].weight = MatrixT<T>::Zero(sizes_[l + 1], sizes_[l]);
    p.layers[l].bias = VectorT<T>::Zero(sizes_[l + 1]);
  }
  return p;
}

template <class T>
void Mlp<T>::init_orthogonal(MlpParams<T>& p, Stream& rng, double hidden_gain, double output_gain) const {
  p = zero_params();
  const int n = num_layers();
  for (int l = 0; l < n; ++l) orthogonal_init(p.layers[l].weight, rng, l + 1 == n ? output_gain : hidden_gain);
}

template <class T>
MlpWorkspace<T> Mlp<T>::make_workspace(int capacity) const {
  init_eigen();
  if (capacity < 1) throw std::invalid_argument("nn::Mlp::make_workspace: capacity must be >= 1");
  MlpWorkspace<T> ws;
  ws.capacity = capacity;
  for (int s : sizes_) {
    ws.act.push_back(MatrixT<T>::Zero(s, capacity));
    ws.delta.push_back(MatrixT<T>::Zero(s, capacity));
  }
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) ws.wt.push_back(MatrixT<T>::Zero(sizes_[l], sizes_[l + 1]));
  return ws;
}

template <class T>
MlpScratch<T> Mlp<T>::make_scratch() const {
  init_eigen();
  MlpScratch<T> s;
  for (std::size_t l = 1; l + 1 < sizes_.size(); ++l) s.hidden.push_back(VectorT<T>::Zero(sizes_[l]));
  return s;
}

template <class T>
void Mlp<T>::check(const MlpParams<T>& p) const {
  bool ok = p.layers.size() + 1 == sizes_.size();
  for (std::size_t l = 0; ok && l < p.layers.size(); ++l)
    ok = p.layers[l].weight.rows() == sizes_[l + 1] && p.layers[l].weight.cols() == sizes_[l] &&
         p.layers[l].bias.size() == sizes_[l + 1];
  if (!ok) throw std::invalid_argument("nn::Mlp: parameters do not match the layer sizes");
}

template <class T>
Eigen::Ref<const MatrixT<T>> Mlp<T>::forward(const MlpParams<T>& p, const Eigen::Ref<const MatrixT<T>>& x,
                                             MlpWorkspace<T>& ws) const {
  check(p);
  if (x.rows() != in_dim() || x.cols() < 1) throw std::invalid_argument("nn::Mlp::forward: input must be in_dim x batch");
  if (ws.act.size() != sizes_.size() || ws.act[0].rows() != in_dim())
    throw std::invalid_argument("nn::Mlp::forward: workspace made for another MLP");
  const int batch = static_cast<int>(x.cols());
  if (batch > ws.capacity) {
    grow(ws.act, batch);
    grow(ws.delta, batch);
    ws.capacity = batch;
  }
  ws.batch = batch;
  ws.act[0].leftCols(batch) = x;
  const int n = num_layers();
  for (int l = 0; l < n; ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    T* z = ws.act[l + 1].data();
    affine_columns(p.layers[l].weight.data(), out, in, p.layers[l].bias.data(), ws.act[l].data(), in, z, out, batch);
    if (l + 1 < n) tanh_inplace(z, static_cast<std::size_t>(out) * batch);
  }
  return ws.act[n].leftCols(batch);
}

template <class T>
void Mlp<T>::backward(const MlpParams<T>& p, const Eigen::Ref<const MatrixT<T>>& dy, MlpWorkspace<T>& ws,
                      MlpGradients<T>& g, MatrixT<T>* dx) const {
  check(p);
  const int batch = ws.batch;
  const int n = num_layers();
  if (batch < 1 || ws.act.size() != sizes_.size())
    throw std::invalid_argument("nn::Mlp::backward: call forward with this workspace first");
  if (dy.rows() != out_dim() || dy.cols() != batch)
    throw std::invalid_argument("nn::Mlp::backward: dy must be out_dim x batch of the last forward");
  if (g.layers.size() != p.layers.size()) g = zero_params();
  ws.delta[n].leftCols(batch) = dy;
  for (int l = n - 1; l >= 0; --l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    const auto d = ws.delta[l + 1].leftCols(batch);  // dLoss/dz of this layer's output
    const auto a = ws.act[l].leftCols(batch);        // this layer's input
    const MatrixT<T>& W = p.layers[l].weight;
    // The products are Eigen's GEMMs: their summation order is a function of the shapes alone
    // once init_eigen() fixed the blocking, and all operands are owning, aligned storage. For
    // float, the dispatched kernel reproduces that order per coefficient at any vector width
    // (simd/kernel_table.h) wherever Eigen itself would use its GEMM, and gemv_order.h where Eigen
    // takes its GEMV (a head of width 1, a 1-sample minibatch); elsewhere (tiny layers whose
    // sizes sum below 20, depth above 512) Eigen runs, and only the x86-64 build has its bits.
    // Weight gradient, d * a^T (out x in, depth batch): row i of d, column j of a^T.
    if constexpr (std::is_same_v<T, float>) {
      if (simd::eigen_gemm_path(out, in, batch)) {
        g.layers[l].weight.resize(out, in);
        simd::kernels().product(simd::ProductArgs{d.data(), out, out, in, batch, a.data(), 1, in,
                                                  g.layers[l].weight.data(), out});
      } else if (gemv_row_path(out, in, batch)) {  // a head of width 1: Eigen's GEMV, its order
        g.layers[l].weight.resize(out, in);
        gemv_row_of_outer(a.data(), in, in, batch, d.data(), g.layers[l].weight.data());
      } else {
        g.layers[l].weight.noalias() = d * a.transpose();
      }
    } else {
      g.layers[l].weight.noalias() = d * a.transpose();
    }
    // Bias gradient: the sum over samples, in sample order (elementwise across rows).
    auto& gb = g.layers[l].bias;
    gb.setZero(out);
    for (int j = 0; j < batch; ++j) gb += d.col(j);
    if (l == 0 && dx == nullptr) break;
    auto prev = ws.delta[l].leftCols(batch);
    // Input gradient, W^T * d (in x batch, depth out), then through tanh: d tanh(z)/dz =
    // 1 - tanh(z)^2, from the stored output.
    bool done = false;
    if constexpr (std::is_same_v<T, float>) {
      if (simd::eigen_gemm_path(in, batch, out)) {
        // The kernel reads rows of W^T contiguously: W transposed into the workspace.
        if (ws.wt.size() != p.layers.size()) ws.wt.resize(p.layers.size());
        ws.wt[l] = W.transpose();
        simd::ProductArgs args{ws.wt[l].data(), in, in, batch, out, d.data(), out, 1, prev.data(), in};
        if (l > 0) {
          args.dtanh = a.data();
          args.lddtanh = in;
        }
        simd::kernels().product(args);
        done = true;
      } else if (gemv_column_path(in, batch, out)) {  // a 1-sample minibatch: Eigen's GEMV, its order
        gemv_transposed(W.data(), out, in, out, d.data(), prev.data());
        if (l > 0) prev.array() *= (T(1) - a.array().square());
        done = true;
      }
    }
    if (!done) {
      prev.noalias() = W.transpose() * d;
      if (l > 0) prev.array() *= (T(1) - a.array().square());
    }
  }
  if (dx != nullptr) *dx = ws.delta[0].leftCols(batch);
}

template <class T>
void Mlp<T>::forward_one(const MlpParams<T>& p, std::span<const T> x, std::span<T> y, MlpScratch<T>& s) const {
  check(p);
  const int n = num_layers();
  if (static_cast<int>(x.size()) != in_dim() || static_cast<int>(y.size()) != out_dim() ||
      static_cast<int>(s.hidden.size()) != n - 1)
    throw std::invalid_argument("nn::Mlp::forward_one: wrong input, output or scratch size");
  const T* in_ptr = x.data();
  for (int l = 0; l < n; ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    T* z = l + 1 < n ? s.hidden[l].data() : y.data();
    affine_columns(p.layers[l].weight.data(), out, in, p.layers[l].bias.data(), in_ptr, in, z, out, 1);
    if (l + 1 < n) tanh_inplace(z, static_cast<std::size_t>(out));
    in_ptr = z;
  }
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace erl2d::nn
