// nn's float kernels at avx2 width; cmake/Determinism.cmake gives this file alone its ISA flag.
#include "nn/simd/kernel_bodies.h"

namespace erl2d::nn::simd {

extern const KernelTable kKernels_avx2;
constinit const KernelTable kKernels_avx2 = make_table<V8>(Isa::kAvx2);

}  // namespace erl2d::nn::simd
