#include "nn/isa.h"

#include <fmt/format.h>

#if defined(__x86_64__)
#include <cpuid.h>
#endif

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <mutex>

#include "core/error.h"
#include "nn/simd/kernel_table.h"

namespace erl2d::nn {
namespace simd {
#if defined(__x86_64__)
extern const KernelTable kKernels_sse2;
extern const KernelTable kKernels_avx2;
extern const KernelTable kKernels_avx512;
#else
extern const KernelTable kKernels_neon;
#endif
}  // namespace simd

namespace {

#if defined(__x86_64__)
// XCR0, the state components the OS saves on a context switch (XGETBV with ECX = 0). Written as
// its opcode's mnemonic in asm so that this file needs no -mxsave.
std::uint64_t xcr0() {
  std::uint32_t lo = 0, hi = 0;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

struct CpuFeatures {
  bool avx2 = false;     // AVX and AVX2 instructions, and the OS saves XMM and YMM state
  bool avx512f = false;  // also AVX-512F, and the OS saves opmask, ZMM_Hi256 and Hi16_ZMM state
};

CpuFeatures detect() {
  CpuFeatures f;
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return f;
  const bool osxsave = (c >> 27) & 1u, avx = (c >> 28) & 1u;
  if (!osxsave || !avx) return f;
  const std::uint64_t x = xcr0();
  const bool ymm_state = (x & 0x6) == 0x6;     // bits 1 (SSE) and 2 (AVX)
  const bool zmm_state = (x & 0xE6) == 0xE6;   // and bits 5-7 (opmask, ZMM_Hi256, Hi16_ZMM)
  if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return f;
  f.avx2 = ymm_state && ((b >> 5) & 1u);
  f.avx512f = f.avx2 && zmm_state && ((b >> 16) & 1u);
  return f;
}

const CpuFeatures& features() {
  static const CpuFeatures f = detect();
  return f;
}
#endif

#if defined(__x86_64__)
constexpr const char* kIsaChoices = "sse2, avx2 or avx512";
#else
constexpr const char* kIsaChoices = "neon (this aarch64 build has no other path)";
#endif

std::atomic<const simd::KernelTable*> g_active{nullptr};
std::once_flag g_chosen;

const simd::KernelTable& choose() {
  std::call_once(g_chosen, [] {
    Isa isa = widest_supported_isa();
    if (const char* env = std::getenv("ERL2D_ISA"); env != nullptr && *env != '\0') {
      const std::optional<Isa> asked = parse_isa(env);
      if (!asked) throw InputError(fmt::format("ERL2D_ISA={}: not a vector path; use {}", env, kIsaChoices));
      if (!isa_supported(*asked))
        throw InputError(fmt::format("ERL2D_ISA={}: this CPU or OS cannot run the {} path (the widest it supports is {})",
                                     env, env, isa_name(widest_supported_isa())));
      isa = *asked;
    }
    const simd::KernelTable* t = simd::kernel_table(isa);
    g_active.store(t, std::memory_order_release);
  });
  return *g_active.load(std::memory_order_acquire);
}

}  // namespace

const char* isa_name(Isa isa) {
  switch (isa) {
    case Isa::kSse2: return "sse2";
    case Isa::kAvx2: return "avx2";
    case Isa::kAvx512: return "avx512";
    case Isa::kNeon: return "neon";
  }
  return "?";
}

std::optional<Isa> parse_isa(std::string_view name) {
  for (const Isa isa : kAllIsas)
    if (name == isa_name(isa)) return isa;
  return std::nullopt;
}

#if defined(__x86_64__)
bool isa_supported(Isa isa) {
  switch (isa) {
    case Isa::kSse2: return true;
    case Isa::kAvx2: return features().avx2;
    case Isa::kAvx512: return features().avx512f;
    case Isa::kNeon: return false;
  }
  return false;
}

Isa widest_supported_isa() {
  return isa_supported(Isa::kAvx512) ? Isa::kAvx512 : isa_supported(Isa::kAvx2) ? Isa::kAvx2 : Isa::kSse2;
}
#else
// Advanced SIMD (NEON) is part of every ARMv8-A CPU.
bool isa_supported(Isa isa) { return isa == Isa::kNeon; }
Isa widest_supported_isa() { return Isa::kNeon; }
#endif

Isa active_isa() { return simd::kernels().isa; }

void set_active_isa(Isa isa) {
  choose();  // a bad ERL2D_ISA still reports first
  if (!isa_supported(isa))
    throw InputError(fmt::format("the {} path needs a CPU and OS this machine does not have", isa_name(isa)));
  g_active.store(simd::kernel_table(isa), std::memory_order_release);
}

namespace simd {

const KernelTable* kernel_table(Isa isa) {
#if defined(__x86_64__)
  switch (isa) {
    case Isa::kSse2: return &kKernels_sse2;
    case Isa::kAvx2: return &kKernels_avx2;
    case Isa::kAvx512: return &kKernels_avx512;
    case Isa::kNeon: return nullptr;
  }
  return nullptr;
#else
  return isa == Isa::kNeon ? &kKernels_neon : nullptr;
#endif
}

const KernelTable& kernels() {
  const KernelTable* t = g_active.load(std::memory_order_acquire);
  return t != nullptr ? *t : choose();
}

}  // namespace simd
}  // namespace erl2d::nn
