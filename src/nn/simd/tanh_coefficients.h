#pragma once
// The rational tanh's constants (batched_tanh.h), shared by its scalar form and the kernels.
// Coefficients: the minimax fit Eigen 3.4 uses for float tanh (its non-FMA clamp).
namespace erl2d::nn::tanh_coef {

inline constexpr float kClamp = 7.90531110763549805f;  // |x| is clamped to this
inline constexpr float kTiny = 0.0004f;                // below this, tanh(x) = x
inline constexpr float kA1 = 4.89352455891786e-03f, kA3 = 6.37261928875436e-04f, kA5 = 1.48572235717979e-05f,
                       kA7 = 5.12229709037114e-08f, kA9 = -8.60467152213735e-11f, kA11 = 2.00018790482477e-13f,
                       kA13 = -2.76076847742355e-16f;
inline constexpr float kB0 = 4.89352518554385e-03f, kB2 = 2.26843463243900e-03f, kB4 = 1.18534705686654e-04f,
                       kB6 = 1.19825839466702e-06f;

}  // namespace erl2d::nn::tanh_coef
