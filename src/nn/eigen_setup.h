#pragma once
// One-time global Eigen settings that make its products give the same bits on every CPU.

namespace erl2d::nn {

// Fixes Eigen's cache-size parameters to constants and its thread count to 1. Idempotent and
// thread-safe; every nn constructor calls it, and a program that runs Eigen products outside nn
// should call it first thing in main().
void init_eigen();

}  // namespace erl2d::nn
