#pragma once
// Global gradient-norm clipping, as torch.nn.utils.clip_grad_norm_ (L2, one norm over all tensors).
#include <array>
#include <cmath>  // std::sqrt only (correctly rounded)
#include <span>
#include <utility>

namespace erl2d::nn {

// Adds the squares of t's coefficients (widened to double) into acc: coefficient i of the tensor
// goes to acc[i % 4]. A fixed order (index-determined lanes, not alignment), four lanes so the
// sum is not one long dependency chain.
void add_squares(std::span<const float> t, std::array<double, 4>& acc);
void add_squares(std::span<const double> t, std::array<double, 4>& acc);
// t[i] *= c.
void scale(std::span<float> t, double c);
void scale(std::span<double> t, double c);

// norm = sqrt of the sum of squares over every coefficient of every tensor, in for_each_tensor
// order, in double: ((lane0 + lane1) + (lane2 + lane3)) after all tensors. When
// max_norm / (norm + 1e-6) < 1 every gradient is multiplied by that factor (rounded once to the
// scalar type); otherwise nothing changes (torch multiplies by exactly 1). Returns norm, the
// norm before clipping. torch sums per-tensor float norms; this sums squares in double.
template <class P>
double clip_grad_norm(P& grads, double max_norm) {
  std::array<double, 4> acc{0.0, 0.0, 0.0, 0.0};
  for_each_tensor([&acc](auto t) { add_squares(t, acc); }, std::as_const(grads));
  const double norm = std::sqrt((acc[0] + acc[1]) + (acc[2] + acc[3]));
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0) for_each_tensor([coef](auto t) { scale(t, coef); }, grads);
  return norm;
}

}  // namespace erl2d::nn
