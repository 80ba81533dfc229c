#pragma once
// Sse2Double: a double for Eigen whose vector "packets" are two doubles computed lane by lane in
// portable C++, exactly as Eigen 3.4's SSE2 Packet2d computes them: add, sub, mul, div per lane
// (each correctly rounded), pmadd as a multiply then an add (SSE2 has no FMA), the horizontal sum
// predux as lane 0 + lane 1 (_mm_add_sd(a, _mm_unpackhi_pd(a, a))).
//
// Why: orthogonal_init's Householder QR is Eigen's own algorithm (blocked above 48 columns, with
// triangular and general products), and the goldens pin the bits the x86-64 SSE2 build gives.
// Those bits follow from Eigen's packet structure: which sums run in two lanes, the GEMM's
// register blocking (mr = 4, nr = 4 for 2-lane packets and 16 registers), the order the lanes
// are reduced in. Instantiated over this type, Eigen takes the same packet paths on every
// architecture (the type's packet_traits say 2 lanes, as SSE2's say for double), and each packet
// operation gives SSE2's bits, so the QR is the x86-64 build's on aarch64 too, where Eigen's own
// NEON code would fuse multiply-adds and block for 32 registers, and its scalar code would sum in
// another order. tests/nn/test_sse2_double.cpp checks it equals Eigen's double, bit for bit, on
// hundreds of shapes on x86-64; the aarch64 build's layer goldens check it there.
//
// Only the operations Eigen's QR, its Householder sequence and the products they call need are
// vectorised (HasAdd, HasSub, HasMul, HasNegate, HasAbs2, HasDiv, HasConj: as packet_traits<double>
// has them on SSE2); the rest stay scalar, which on SSE2 would be elementwise anyway.
// On aarch64, Eigen's vectorisation is switched on (EIGEN_VECTORIZE) with no architecture packets
// (EIGEN_DONT_VECTORIZE keeps NEON out), 16-byte alignment and 16 registers, as SSE2 has
// (cmake/Determinism.cmake): float and double stay scalar there, this type is vectorised.
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace erl2d::nn {

struct Sse2Double {
  double v;  // the value; every operation is the double operation on it
  Sse2Double() = default;
  constexpr Sse2Double(double x) : v(x) {}  // NOLINT: implicit, as Eigen writes Scalar(0), Scalar(1)
  constexpr explicit Sse2Double(int x) : v(x) {}
  constexpr explicit Sse2Double(long x) : v(static_cast<double>(x)) {}
  explicit operator double() const { return v; }
  Sse2Double& operator+=(Sse2Double o) { v = v + o.v; return *this; }
  Sse2Double& operator-=(Sse2Double o) { v = v - o.v; return *this; }
  Sse2Double& operator*=(Sse2Double o) { v = v * o.v; return *this; }
  Sse2Double& operator/=(Sse2Double o) { v = v / o.v; return *this; }
};
inline Sse2Double operator+(Sse2Double a, Sse2Double b) { return Sse2Double(a.v + b.v); }
inline Sse2Double operator-(Sse2Double a, Sse2Double b) { return Sse2Double(a.v - b.v); }
inline Sse2Double operator*(Sse2Double a, Sse2Double b) { return Sse2Double(a.v * b.v); }
inline Sse2Double operator/(Sse2Double a, Sse2Double b) { return Sse2Double(a.v / b.v); }
inline Sse2Double operator-(Sse2Double a) { return Sse2Double(-a.v); }
inline bool operator<(Sse2Double a, Sse2Double b) { return a.v < b.v; }
inline bool operator>(Sse2Double a, Sse2Double b) { return a.v > b.v; }
inline bool operator<=(Sse2Double a, Sse2Double b) { return a.v <= b.v; }
inline bool operator>=(Sse2Double a, Sse2Double b) { return a.v >= b.v; }
inline bool operator==(Sse2Double a, Sse2Double b) { return a.v == b.v; }
inline bool operator!=(Sse2Double a, Sse2Double b) { return a.v != b.v; }
// Found by Eigen's numext through argument-dependent lookup. sqrt is the correctly rounded IEEE
// square root (an instruction on both architectures), not a libm series.
inline Sse2Double sqrt(Sse2Double a) { return Sse2Double(std::sqrt(a.v)); }
inline Sse2Double abs(Sse2Double a) { return Sse2Double(std::fabs(a.v)); }

// SSE2's __m128d, lane for lane.
struct Sse2Packet2d {
  Sse2Double lane[2];  // lane 0 is the low half, as in the register
};

}  // namespace erl2d::nn

namespace std {
template <>
class numeric_limits<erl2d::nn::Sse2Double> : public numeric_limits<double> {
 public:
  static constexpr erl2d::nn::Sse2Double min() noexcept { return numeric_limits<double>::min(); }
  static constexpr erl2d::nn::Sse2Double max() noexcept { return numeric_limits<double>::max(); }
  static constexpr erl2d::nn::Sse2Double lowest() noexcept { return numeric_limits<double>::lowest(); }
  static constexpr erl2d::nn::Sse2Double epsilon() noexcept { return numeric_limits<double>::epsilon(); }
  static constexpr erl2d::nn::Sse2Double infinity() noexcept { return numeric_limits<double>::infinity(); }
  static constexpr erl2d::nn::Sse2Double quiet_NaN() noexcept { return numeric_limits<double>::quiet_NaN(); }
};
}  // namespace std

namespace Eigen {
template <>
struct NumTraits<erl2d::nn::Sse2Double> : GenericNumTraits<double> {  // double's costs and flags
  typedef erl2d::nn::Sse2Double Real;
  typedef erl2d::nn::Sse2Double NonInteger;
  typedef erl2d::nn::Sse2Double Nested;
  typedef erl2d::nn::Sse2Double Literal;
  static inline Real epsilon() { return NumTraits<double>::epsilon(); }
  static inline Real dummy_precision() { return NumTraits<double>::dummy_precision(); }
  static inline Real highest() { return NumTraits<double>::highest(); }
  static inline Real lowest() { return NumTraits<double>::lowest(); }
  static inline Real infinity() { return NumTraits<double>::infinity(); }
  static inline Real quiet_NaN() { return NumTraits<double>::quiet_NaN(); }
};

namespace internal {
template <>
struct packet_traits<erl2d::nn::Sse2Double> : default_packet_traits {
  typedef erl2d::nn::Sse2Packet2d type;
  typedef erl2d::nn::Sse2Packet2d half;
  enum {
    Vectorizable = 1, AlignedOnScalar = 1, size = 2, HasHalfPacket = 0,
    HasAdd = 1, HasSub = 1, HasShift = 0, HasMul = 1, HasNegate = 1, HasAbs = 0, HasArg = 0, HasAbs2 = 1,
    HasAbsDiff = 0, HasMin = 0, HasMax = 0, HasConj = 1, HasSetLinear = 0, HasBlend = 0,
    HasCmp = 0, HasDiv = 1, HasSqrt = 0, HasRsqrt = 0, HasExp = 0, HasLog = 0, HasSin = 0, HasCos = 0,
    HasFloor = 0, HasCeil = 0, HasRint = 0, HasRound = 0
  };
};
template <>
struct unpacket_traits<erl2d::nn::Sse2Packet2d> {
  typedef erl2d::nn::Sse2Double type;
  typedef erl2d::nn::Sse2Packet2d half;
  enum { size = 2, alignment = Aligned16, vectorizable = true, masked_load_available = false, masked_store_available = false };
};

using Sse2D_ = erl2d::nn::Sse2Double;
using Sse2P_ = erl2d::nn::Sse2Packet2d;
template <> EIGEN_STRONG_INLINE Sse2P_ pset1<Sse2P_>(const Sse2D_& a) { return Sse2P_{{a, a}}; }
template <> EIGEN_STRONG_INLINE Sse2P_ pload<Sse2P_>(const Sse2D_* f) { return Sse2P_{{f[0], f[1]}}; }
template <> EIGEN_STRONG_INLINE Sse2P_ ploadu<Sse2P_>(const Sse2D_* f) { return Sse2P_{{f[0], f[1]}}; }
template <> EIGEN_STRONG_INLINE Sse2P_ ploaddup<Sse2P_>(const Sse2D_* f) { return Sse2P_{{f[0], f[0]}}; }
template <> EIGEN_STRONG_INLINE void pstore<Sse2D_>(Sse2D_* t, const Sse2P_& a) { t[0] = a.lane[0]; t[1] = a.lane[1]; }
template <> EIGEN_STRONG_INLINE void pstoreu<Sse2D_>(Sse2D_* t, const Sse2P_& a) { t[0] = a.lane[0]; t[1] = a.lane[1]; }
template <> EIGEN_STRONG_INLINE Sse2P_ padd<Sse2P_>(const Sse2P_& a, const Sse2P_& b) {
  return Sse2P_{{a.lane[0] + b.lane[0], a.lane[1] + b.lane[1]}};
}
template <> EIGEN_STRONG_INLINE Sse2P_ psub<Sse2P_>(const Sse2P_& a, const Sse2P_& b) {
  return Sse2P_{{a.lane[0] - b.lane[0], a.lane[1] - b.lane[1]}};
}
template <> EIGEN_STRONG_INLINE Sse2P_ pmul<Sse2P_>(const Sse2P_& a, const Sse2P_& b) {
  return Sse2P_{{a.lane[0] * b.lane[0], a.lane[1] * b.lane[1]}};
}
template <> EIGEN_STRONG_INLINE Sse2P_ pdiv<Sse2P_>(const Sse2P_& a, const Sse2P_& b) {
  return Sse2P_{{a.lane[0] / b.lane[0], a.lane[1] / b.lane[1]}};
}
template <> EIGEN_STRONG_INLINE Sse2P_ pnegate<Sse2P_>(const Sse2P_& a) { return Sse2P_{{-a.lane[0], -a.lane[1]}}; }
template <> EIGEN_STRONG_INLINE Sse2P_ pconj<Sse2P_>(const Sse2P_& a) { return a; }
// SSE2 has no FMA: Eigen's pmadd there is _mm_add_pd(_mm_mul_pd(a, b), c).
template <> EIGEN_STRONG_INLINE Sse2P_ pmadd<Sse2P_>(const Sse2P_& a, const Sse2P_& b, const Sse2P_& c) {
  return padd(pmul(a, b), c);
}
template <> EIGEN_STRONG_INLINE Sse2D_ pfirst<Sse2P_>(const Sse2P_& a) { return a.lane[0]; }
template <> EIGEN_STRONG_INLINE Sse2D_ predux<Sse2P_>(const Sse2P_& a) { return a.lane[0] + a.lane[1]; }
template <> EIGEN_STRONG_INLINE Sse2P_ preverse<Sse2P_>(const Sse2P_& a) { return Sse2P_{{a.lane[1], a.lane[0]}}; }
template <> EIGEN_STRONG_INLINE Sse2P_ pgather<Sse2D_, Sse2P_>(const Sse2D_* f, Index stride) { return Sse2P_{{f[0], f[stride]}}; }
template <> EIGEN_STRONG_INLINE void pscatter<Sse2D_, Sse2P_>(Sse2D_* t, const Sse2P_& a, Index stride) {
  t[0] = a.lane[0];
  t[stride] = a.lane[1];
}
EIGEN_STRONG_INLINE void ptranspose(PacketBlock<Sse2P_, 2>& k) {
  const Sse2D_ t = k.packet[0].lane[1];
  k.packet[0].lane[1] = k.packet[1].lane[0];
  k.packet[1].lane[0] = t;
}
}  // namespace internal
}  // namespace Eigen
