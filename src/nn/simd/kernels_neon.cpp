// nn's float kernels on aarch64: the SSE2 body's arithmetic, lane for lane, in NEON (vec.h's V4).
// Baseline aarch64 (Advanced SIMD is part of ARMv8-A), so this file needs no flag of its own.
#include "nn/simd/kernel_bodies.h"

namespace erl2d::nn::simd {

extern const KernelTable kKernels_neon;
constinit const KernelTable kKernels_neon = make_table<V4>(Isa::kNeon);

}  // namespace erl2d::nn::simd
