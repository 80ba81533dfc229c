#include "nn/eigen_setup.h"

#include <mutex>

#include <Eigen/Core>

namespace erl2d::nn {

void init_eigen() {
  // Why: Eigen's GEMM chooses its blocking (how it splits the depth k into panels, and so the
  // order in which partial sums are added) from the L1/L2/L3 sizes it reads via CPUID on first
  // use. Two CPUs with different caches would then sum in different orders and give different
  // bits once a dimension reaches about 48. Constants here (typical 32 KiB / 1 MiB / 8 MiB) make
  // the blocking a function of the matrix shapes alone. One thread: a parallel GEMM splits the
  // work by thread count (EIGEN_DONT_PARALLELIZE, set by erl2d_deterministic, already compiles
  // that out; this is the belt to its braces). std::call_once makes concurrent first calls safe
  // and later calls free.
  static std::once_flag once;
  std::call_once(once, [] {
    Eigen::setCpuCacheSizes(32 * 1024, 1024 * 1024, 8 * 1024 * 1024);
    Eigen::setNbThreads(1);
  });
}

}  // namespace erl2d::nn
