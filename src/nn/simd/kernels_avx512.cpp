// nn's float kernels at avx512 width; cmake/Determinism.cmake gives this file alone its ISA flag.
// GCC 12's _mm512_sqrt_ps/_min_ps/_max_ps pass _mm512_undefined_ps() as the unused merge
// source, which -Wmaybe-uninitialized reports at every use.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "nn/simd/kernel_bodies.h"

namespace erl2d::nn::simd {

extern const KernelTable kKernels_avx512;
constinit const KernelTable kKernels_avx512 = make_table<V16>(Isa::kAvx512);

}  // namespace erl2d::nn::simd
