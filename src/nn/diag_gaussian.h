#pragma once
// The diagonal Gaussian action distribution N(mu, diag(exp(log_std))^2): sampling, log-density,
// entropy, and the log-density's gradients (PPO's backward).
//
// Per dimension i, with sigma_i = det::exp(log_std_i), var_i = sigma_i * sigma_i, d_i = a_i - mu_i:
//   log_prob = sum_i [ -(d_i * d_i) / (2 var_i) - log_std_i - 0.5 log(2 pi) ]   (torch's order)
//   entropy  = sum_i [ 0.5 + 0.5 log(2 pi) + log_std_i ]
//   dlog_prob/dmu_i      = d_i / var_i
//   dlog_prob/dlog_std_i = d_i * d_i / var_i - 1      (dentropy/dlog_std_i = 1)
// Sums run over i = 0, 1, ... in order, in the scalar type. log sigma is log_std itself, not
// log(exp(log_std)). Batch forms apply the per-sample arithmetic to each column, so their
// results equal the single-sample ones bit for bit.
#include <span>

#include "core/rng.h"
#include "nn/tensor.h"

namespace erl2d::nn {

inline constexpr double kHalfLog2Pi = 0.91893853320467274178032973640562;  // 0.5 * log(2 pi)

float gaussian_log_prob(std::span<const float> mu, std::span<const float> log_std, std::span<const float> action);
double gaussian_log_prob(std::span<const double> mu, std::span<const double> log_std, std::span<const double> action);

float gaussian_entropy(std::span<const float> log_std);
double gaussian_entropy(std::span<const double> log_std);

// Writes dlog_prob/dmu into d_mu and dlog_prob/dlog_std into d_log_std (both act_dim long).
void gaussian_log_prob_grad(std::span<const float> mu, std::span<const float> log_std, std::span<const float> action,
                            std::span<float> d_mu, std::span<float> d_log_std);
void gaussian_log_prob_grad(std::span<const double> mu, std::span<const double> log_std,
                            std::span<const double> action, std::span<double> d_mu, std::span<double> d_log_std);

// action_i = mu_i + sigma_i * n_i in float, n_i = (float)rng.normal() drawn for i = 0, 1, ...
void gaussian_sample(std::span<const float> mu, std::span<const float> log_std, Stream& rng, std::span<float> action);
// gaussian_sample, then returns gaussian_log_prob(mu, log_std, action) (the same bits), taking
// each exp(log_std) once (a rollout step).
float gaussian_sample_log_prob(std::span<const float> mu, std::span<const float> log_std, Stream& rng,
                               std::span<float> action);

// Batch: one sample per column of mu and actions (act_dim x batch). log_prob[j] of column j.
void gaussian_log_prob_columns(const Eigen::Ref<const MatrixT<float>>& mu, std::span<const float> log_std,
                               const Eigen::Ref<const MatrixT<float>>& actions, std::span<float> log_prob);
// Backward of the batch log-density for upstream dLoss/dlog_prob[j] = d_log_prob[j]:
// d_mu(:, j) = d_log_prob[j] * dlog_prob_j/dmu (d_mu resized to act_dim x batch, allocating only on a
// shape change); d_log_std (act_dim) = sum over j, in order, of d_log_prob[j] * dlog_prob_j/dlog_std.
void gaussian_log_prob_backward_columns(const Eigen::Ref<const MatrixT<float>>& mu, std::span<const float> log_std,
                                        const Eigen::Ref<const MatrixT<float>>& actions,
                                        std::span<const float> d_log_prob, MatrixT<float>& d_mu,
                                        std::span<float> d_log_std);

}  // namespace erl2d::nn
