#pragma once
// Deterministic transcendental functions: the same bits on every x86-64 CPU.
//
// glibc's libm selects FMA/AVX2 code paths by CPU, so sin/exp/log differ between machines.
// These wrap SLEEF's "cinz ... purec" scalar functions, which use no FMA and no CPU dispatch
// (max error 1.0 ulp). Every simulated or trained path calls these, never <cmath>'s.

namespace erl2d::det {

float sin(float x);
float cos(float x);
void sincos(float x, float* s, float* c);
float atan2(float y, float x);
float exp(float x);
float log(float x);
float tanh(float x);

double sin(double x);
double cos(double x);
void sincos(double x, double* s, double* c);
double atan2(double y, double x);
double exp(double x);
double log(double x);
double tanh(double x);

inline constexpr double kPi = 3.141592653589793238462643383279502884;

}  // namespace erl2d::det
