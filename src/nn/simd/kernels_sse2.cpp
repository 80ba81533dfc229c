// nn's float kernels at baseline x86-64 (SSE2).
#include "nn/simd/kernel_bodies.h"

namespace erl2d::nn::simd {

extern const KernelTable kKernels_sse2;
constinit const KernelTable kKernels_sse2 = make_table<V4>(Isa::kSse2);

}  // namespace erl2d::nn::simd
