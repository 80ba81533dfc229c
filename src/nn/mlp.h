#pragma once
// A dense MLP: tanh on every hidden layer, linear output. The architecture (layer widths) is
// immutable and separate from its parameters (MlpParams) and its buffers (MlpWorkspace,
// MlpScratch), like MuJoCo's mjModel/mjData: one Mlp serves any number of parameter sets.
//
// Layout: a batch is an (in x batch) column-major matrix, one sample per column (the memory of
// a row-major batch x in array). Explicitly instantiated for float (training) and double
// (finite-difference checks).
#include <span>
#include <vector>

#include "core/rng.h"
#include "nn/mlp_params.h"
#include "nn/mlp_workspace.h"
#include "nn/tensor.h"

namespace erl2d::nn {

template <class T>
class Mlp {
 public:
  // sizes = {in, hidden..., out}: at least two widths, each >= 1. Throws std::invalid_argument.
  explicit Mlp(std::vector<int> sizes);

  const std::vector<int>& sizes() const { return sizes_; }
  int in_dim() const { return sizes_.front(); }
  int out_dim() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }

  // All-zero parameters (also the shape of gradients and Adam moments).
  MlpParams<T> zero_params() const;
  // Orthogonal weights (torch.nn.init.orthogonal_) drawn from rng layer by layer, input side
  // first; hidden_gain for every layer but the last, output_gain for the last. Zero biases.
  void init_orthogonal(MlpParams<T>& p, Stream& rng, double hidden_gain, double output_gain) const;

  MlpWorkspace<T> make_workspace(int capacity = 64) const;
  MlpScratch<T> make_scratch() const;

  // Minibatch forward. x: in_dim x batch. Returns the output (out_dim x batch), a view into ws
  // that stays valid until ws is used again. Allocates only when batch > ws.capacity.
  Eigen::Ref<const MatrixT<T>> forward(const MlpParams<T>& p, const Eigen::Ref<const MatrixT<T>>& x,
                                       MlpWorkspace<T>& ws) const;
  // After forward(p, x, ws): dy = dLoss/doutput (out_dim x ws.batch). Overwrites g with
  // dLoss/dparameters (g shaped like p: zero_params()). When dx is given, also writes
  // dLoss/dx (in_dim x batch; resized, allocating only on a shape change).
  void backward(const MlpParams<T>& p, const Eigen::Ref<const MatrixT<T>>& dy, MlpWorkspace<T>& ws,
                MlpGradients<T>& g, MatrixT<T>* dx = nullptr) const;

  // One observation (in_dim values) to y (out_dim values); allocates nothing. Bit-identical to
  // the matching column of forward() for any batch (see affine_kernel.h).
  void forward_one(const MlpParams<T>& p, std::span<const T> x, std::span<T> y, MlpScratch<T>& s) const;

 private:
  void check(const MlpParams<T>& p) const;  // throws when p's shapes do not match sizes_
  std::vector<int> sizes_;                  // layer widths, input first
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace erl2d::nn
