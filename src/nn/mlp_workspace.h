#pragma once
// Buffers an Mlp reuses across calls, so that forward and backward allocate nothing.
#include <vector>

#include "nn/tensor.h"

namespace erl2d::nn {

// Minibatch buffers: the activations forward keeps for backward, and backward's deltas. Every
// buffer has `capacity` columns; a smaller batch uses the leading columns. Made by
// Mlp::make_workspace(); forward() grows it (allocating) only when a batch exceeds capacity.
template <class T>
struct MlpWorkspace {
  int batch = 0;                  // samples (columns) of the last forward
  int capacity = 0;               // columns allocated in every buffer
  std::vector<MatrixT<T>> act;    // act[l]: width sizes[l] x capacity; act[0] the input copy, act[l>0] layer l's output (after tanh when hidden)
  std::vector<MatrixT<T>> delta;  // delta[l]: dLoss/d(pre-activation of act[l]), same shape; delta[0] is dLoss/dinput
  std::vector<MatrixT<T>> wt;     // wt[l]: layer l's weight transposed (in x out), made by backward for its kernel
};

// Single-observation buffers: one vector per hidden layer, sized at construction (Mlp::make_scratch).
template <class T>
struct MlpScratch {
  std::vector<VectorT<T>> hidden;  // hidden[l]: output of hidden layer l+1 (width sizes[l+1])
};

}  // namespace erl2d::nn
