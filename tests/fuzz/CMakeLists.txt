# libFuzzer targets, one per reader of outside bytes (cmake -DERL2D_FUZZ=ON with clang; tools/fuzz
# builds and runs them). targets.txt names them; what each checks is in fuzz_inputs.h, its seed
# corpus is corpus/NAME/ and its dictionary NAME.dict where there is one.
add_library(erl2d_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(erl2d_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(erl2d_fuzz_inputs PUBLIC erl2d_course erl2d_golden erl2d_exp erl2d_io erl2d_runfolder erl2d_morph
                      erl2d_core)
if(TARGET erl2d_mpi)
  target_link_libraries(erl2d_fuzz_inputs PUBLIC erl2d_mpi)
  target_compile_definitions(erl2d_fuzz_inputs PRIVATE ERL2D_FUZZ_MPI=1)
endif()
erl2d_deterministic(erl2d_fuzz_inputs)
add_custom_target(erl2d_fuzzers)
file(STRINGS targets.txt ERL2D_FUZZ_TARGETS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
foreach(_target ${ERL2D_FUZZ_TARGETS})
  add_executable(fuzz_${_target} fuzz_target.cpp)
  target_compile_definitions(fuzz_${_target} PRIVATE ERL2D_FUZZ_TARGET=${_target})
  target_link_libraries(fuzz_${_target} PRIVATE erl2d_fuzz_inputs)
  target_link_options(fuzz_${_target} PRIVATE -fsanitize=fuzzer)
  erl2d_deterministic(fuzz_${_target})
  add_dependencies(erl2d_fuzzers fuzz_${_target})
endforeach()
