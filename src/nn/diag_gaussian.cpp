#include "nn/diag_gaussian.h"

#include <stdexcept>

#include "core/det_math.h"

namespace erl2d::nn {
namespace {

constexpr int kMaxInline = 256;  // widest action supported: per-dimension variances live on the stack

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

// The log-density of one sample given var_i = sigma_i^2 (the shared per-dimension arithmetic).
template <class T>
T log_prob_with_var(const T* mu, const T* log_std, const T* var, const T* a, int n) {
  const T half_log_2pi = static_cast<T>(kHalfLog2Pi);
  T sum = T(0);
  for (int i = 0; i < n; ++i) {
    const T d = a[i] - mu[i];
    sum += -(d * d) / (T(2) * var[i]) - log_std[i] - half_log_2pi;
  }
  return sum;
}

template <class T>
void variances(const T* log_std, int n, T* var) {
  for (int i = 0; i < n; ++i) {
    const T s = det::exp(log_std[i]);
    var[i] = s * s;
  }
}

template <class T>
T log_prob_impl(std::span<const T> mu, std::span<const T> log_std, std::span<const T> a) {
  const int n = static_cast<int>(mu.size());
  require(log_std.size() == mu.size() && a.size() == mu.size(), "nn::gaussian_log_prob: sizes differ");
  require(n <= kMaxInline, "nn::gaussian_log_prob: action width above 256");
  T var[kMaxInline];
  variances(log_std.data(), n, var);
  return log_prob_with_var(mu.data(), log_std.data(), var, a.data(), n);
}

template <class T>
T entropy_impl(std::span<const T> log_std) {
  const T c = static_cast<T>(0.5 + kHalfLog2Pi);
  T sum = T(0);
  for (T ls : log_std) sum += c + ls;
  return sum;
}

template <class T>
void grad_impl(std::span<const T> mu, std::span<const T> log_std, std::span<const T> a, std::span<T> d_mu,
               std::span<T> d_log_std) {
  const std::size_t n = mu.size();
  require(log_std.size() == n && a.size() == n && d_mu.size() == n && d_log_std.size() == n,
          "nn::gaussian_log_prob_grad: sizes differ");
  for (std::size_t i = 0; i < n; ++i) {
    const T s = det::exp(log_std[i]);
    const T var = s * s;
    const T d = a[i] - mu[i];
    d_mu[i] = d / var;
    d_log_std[i] = d * d / var - T(1);
  }
}

}  // namespace

float gaussian_log_prob(std::span<const float> mu, std::span<const float> log_std, std::span<const float> action) {
  return log_prob_impl(mu, log_std, action);
}
double gaussian_log_prob(std::span<const double> mu, std::span<const double> log_std, std::span<const double> action) {
  return log_prob_impl(mu, log_std, action);
}

float gaussian_entropy(std::span<const float> log_std) { return entropy_impl(log_std); }
double gaussian_entropy(std::span<const double> log_std) { return entropy_impl(log_std); }

void gaussian_log_prob_grad(std::span<const float> mu, std::span<const float> log_std, std::span<const float> action,
                            std::span<float> d_mu, std::span<float> d_log_std) {
  grad_impl(mu, log_std, action, d_mu, d_log_std);
}
void gaussian_log_prob_grad(std::span<const double> mu, std::span<const double> log_std,
                            std::span<const double> action, std::span<double> d_mu, std::span<double> d_log_std) {
  grad_impl(mu, log_std, action, d_mu, d_log_std);
}

void gaussian_sample(std::span<const float> mu, std::span<const float> log_std, Stream& rng, std::span<float> action) {
  const std::size_t n = mu.size();
  require(log_std.size() == n && action.size() == n, "nn::gaussian_sample: sizes differ");
  for (std::size_t i = 0; i < n; ++i) {
    const float noise = static_cast<float>(rng.normal());
    action[i] = mu[i] + det::exp(log_std[i]) * noise;
  }
}

float gaussian_sample_log_prob(std::span<const float> mu, std::span<const float> log_std, Stream& rng,
                               std::span<float> action) {
  const int n = static_cast<int>(mu.size());
  require(log_std.size() == mu.size() && action.size() == mu.size(), "nn::gaussian_sample_log_prob: sizes differ");
  require(n <= kMaxInline, "nn::gaussian_sample_log_prob: action width above 256");
  float var[kMaxInline];
  for (int i = 0; i < n; ++i) {
    const float sigma = det::exp(log_std[i]);
    const float noise = static_cast<float>(rng.normal());
    action[i] = mu[i] + sigma * noise;  // as gaussian_sample
    var[i] = sigma * sigma;             // as variances()
  }
  return log_prob_with_var(mu.data(), log_std.data(), var, action.data(), n);
}

void gaussian_log_prob_columns(const Eigen::Ref<const MatrixT<float>>& mu, std::span<const float> log_std,
                               const Eigen::Ref<const MatrixT<float>>& actions, std::span<float> log_prob) {
  const int n = static_cast<int>(mu.rows());
  const Eigen::Index batch = mu.cols();
  require(static_cast<int>(log_std.size()) == n && actions.rows() == n && actions.cols() == batch &&
              static_cast<Eigen::Index>(log_prob.size()) == batch,
          "nn::gaussian_log_prob_columns: sizes differ");
  require(n <= kMaxInline, "nn::gaussian_log_prob_columns: action width above 256");
  float var[kMaxInline];
  variances(log_std.data(), n, var);
  for (Eigen::Index j = 0; j < batch; ++j)
    log_prob[j] = log_prob_with_var(mu.col(j).data(), log_std.data(), var, actions.col(j).data(), n);
}

void gaussian_log_prob_backward_columns(const Eigen::Ref<const MatrixT<float>>& mu, std::span<const float> log_std,
                                        const Eigen::Ref<const MatrixT<float>>& actions,
                                        std::span<const float> d_log_prob, MatrixT<float>& d_mu,
                                        std::span<float> d_log_std) {
  const int n = static_cast<int>(mu.rows());
  const Eigen::Index batch = mu.cols();
  require(static_cast<int>(log_std.size()) == n && actions.rows() == n && actions.cols() == batch &&
              static_cast<Eigen::Index>(d_log_prob.size()) == batch && static_cast<int>(d_log_std.size()) == n,
          "nn::gaussian_log_prob_backward_columns: sizes differ");
  require(n <= kMaxInline, "nn::gaussian_log_prob_backward_columns: action width above 256");
  float var[kMaxInline];
  variances(log_std.data(), n, var);
  d_mu.resize(n, batch);
  for (int i = 0; i < n; ++i) d_log_std[i] = 0.0f;
  for (Eigen::Index j = 0; j < batch; ++j) {
    const float up = d_log_prob[j];
    for (int i = 0; i < n; ++i) {
      const float d = actions(i, j) - mu(i, j);
      d_mu(i, j) = up * (d / var[i]);
      d_log_std[i] += up * (d * d / var[i] - 1.0f);
    }
  }
}

}  // namespace erl2d::nn
