# nn: MLP, Gaussian policy, Adam, gradient clipping, parameter visiting/hashing.
# Depends on core only. Float for training, double instantiations for finite-difference checks.
# The vector bodies of the float kernels: on x86-64 one file per width, chosen at run time
# (nn/isa.h); on aarch64 one NEON body with the SSE2 body's arithmetic (docs/simd.md).
if(ERL2D_ARCH STREQUAL "aarch64")
  set(_erl2d_nn_kernels simd/kernels_neon.cpp)
else()
  set(_erl2d_nn_kernels simd/kernels_sse2.cpp simd/kernels_avx2.cpp simd/kernels_avx512.cpp)
endif()
add_library(erl2d_nn STATIC
  eigen_setup.cpp batched_tanh.cpp affine_kernel.cpp gemv_order.cpp orthogonal_init.cpp mlp.cpp
  diag_gaussian.cpp gaussian_policy.cpp adam.cpp grad_clip.cpp isa.cpp
  ${_erl2d_nn_kernels})
target_link_libraries(erl2d_nn PUBLIC erl2d_core Eigen3::Eigen PRIVATE PkgConfig::SLEEF)
erl2d_deterministic(erl2d_nn)
# aarch64: orthogonal_init.cpp's QR runs Eigen over Sse2Double (sse2_double.h), whose 2-lane
# packets need Eigen's vectorisation on (EIGEN_VECTORIZE; Determinism.cmake's EIGEN_DONT_VECTORIZE
# still keeps Eigen's NEON headers out, so no float or double is vectorised) with SSE2's 16-byte
# alignment and 16 registers (GEMM register blocking mr = nr = 4, as on x86-64). That file
# instantiates Eigen for Sse2Double only, so no template is compiled two ways.
if(ERL2D_ARCH STREQUAL "aarch64")
  set_property(SOURCE orthogonal_init.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               EIGEN_VECTORIZE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_ARCH_DEFAULT_NUMBER_OF_REGISTERS=16)
endif()
# The only files of erl2d compiled beyond baseline x86-64; cmake/Determinism.cmake states the rule.
if(ERL2D_ARCH STREQUAL "x86_64")
  erl2d_isa_kernel(erl2d_nn simd/kernels_avx2.cpp avx2)
  erl2d_isa_kernel(erl2d_nn simd/kernels_avx512.cpp avx512)
endif()

# Microbenchmark (not a test): update samples/s and inference steps/s.
add_executable(erl2d_nn_bench nn_bench.cpp)
target_link_libraries(erl2d_nn_bench PRIVATE erl2d_nn)
erl2d_deterministic(erl2d_nn_bench)

# The nn tests alone (`make erl2d_nn_tests`), for when the full test binary cannot link because
# another module is mid-edit. Not built by default: the same sources are also globbed into
# erl2d_tests by tests/CMakeLists.txt, which is what ctest runs.
if(ERL2D_BUILD_TESTS)
  find_package(Catch2 2 QUIET)
  if(TARGET Catch2::Catch2)
    file(GLOB ERL2D_NN_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/nn/test_*.cpp)
    add_executable(erl2d_nn_tests EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/tests/main.cpp ${ERL2D_NN_TEST_SOURCES})
    target_link_libraries(erl2d_nn_tests PRIVATE erl2d_nn Catch2::Catch2)
    target_include_directories(erl2d_nn_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    erl2d_deterministic(erl2d_nn_tests)
  endif()
endif()
