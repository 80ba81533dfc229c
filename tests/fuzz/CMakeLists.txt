# libFuzzer targets, one per reader (cmake -DERL2D_FUZZ=ON with clang; tools/fuzz builds and
# runs them). What each target checks is in fuzz_inputs.h; the seed corpora are in corpus/.
add_library(erl2d_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(erl2d_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(erl2d_fuzz_inputs PUBLIC erl2d_exp erl2d_io erl2d_morph erl2d_core)
erl2d_deterministic(erl2d_fuzz_inputs)
add_custom_target(erl2d_fuzzers)
foreach(_target morphology config seed_list snapshot)
  add_executable(fuzz_${_target} fuzz_${_target}.cpp)
  target_link_libraries(fuzz_${_target} PRIVATE erl2d_fuzz_inputs)
  target_link_options(fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  erl2d_deterministic(fuzz_${_target})
  add_dependencies(erl2d_fuzzers fuzz_${_target})
endforeach()
