# nn: MLP, Gaussian policy, Adam, gradient clipping, parameter visiting/hashing.
# Depends on core only. Float for training, double instantiations for finite-difference checks.
add_library(erl2d_nn STATIC
  eigen_setup.cpp batched_tanh.cpp affine_kernel.cpp orthogonal_init.cpp mlp.cpp
  diag_gaussian.cpp gaussian_policy.cpp adam.cpp grad_clip.cpp)
target_link_libraries(erl2d_nn PUBLIC erl2d_core Eigen3::Eigen PRIVATE PkgConfig::SLEEF)
erl2d_deterministic(erl2d_nn)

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
    erl2d_deterministic(erl2d_nn_tests)
  endif()
endif()
