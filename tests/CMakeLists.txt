# One Catch2 test binary; sources mirror src/ (tests/core for src/core, ...).
# Each test case becomes a ctest test through catch_discover_tests.
include(Catch)
file(GLOB_RECURSE ERL2D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
if(NOT ERL2D_SERVE)  # tests/serve needs the serve module and an erl2d with serve
  list(FILTER ERL2D_TEST_SOURCES EXCLUDE REGEX "/serve/test_[^/]*[.]cpp$")
endif()
if(NOT ERL2D_MPI)  # tests/mpi needs the mpi module (its message test) and an erl2d with --mpi
  list(FILTER ERL2D_TEST_SOURCES EXCLUDE REGEX "/mpi/test_[^/]*[.]cpp$")
endif()

# Child process of the "other machine" test (tests/core/test_other_machine.cpp).
add_executable(erl2d_math_probe core/math_probe.cpp)
target_link_libraries(erl2d_math_probe PRIVATE erl2d_core)
erl2d_deterministic(erl2d_math_probe)
# fuzz/fuzz_inputs.cpp: what the fuzzers do with one input; the regression test replays their finds.
add_executable(erl2d_tests main.cpp fuzz/fuzz_inputs.cpp ${ERL2D_TEST_SOURCES})
target_link_libraries(erl2d_tests PRIVATE erl2d_core erl2d_morph Catch2::Catch2)
target_include_directories(erl2d_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(_lib erl2d_draw erl2d_raster erl2d_evo erl2d_sim erl2d_env erl2d_exp erl2d_viz erl2d_rl erl2d_nn erl2d_report erl2d_io erl2d_golden erl2d_picture erl2d_serve erl2d_course erl2d_mpi)
  if(TARGET ${_lib})
    target_link_libraries(erl2d_tests PRIVATE ${_lib})
  endif()
endforeach()
target_compile_definitions(erl2d_tests PRIVATE
  ERL2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ERL2D_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  ERL2D_MATH_PROBE="$<TARGET_FILE:erl2d_math_probe>"
  ERL2D_CLI="$<TARGET_FILE:erl2d>")
add_dependencies(erl2d_tests erl2d_math_probe erl2d)
if(TARGET erl2d_serve)  # fuzz/fuzz_inputs.cpp then checks serve's request paths
  target_compile_definitions(erl2d_tests PRIVATE ERL2D_FUZZ_SERVE=1)
endif()
if(TARGET erl2d_mpi)  # fuzz/fuzz_inputs.cpp then checks MPI messages too
  target_compile_definitions(erl2d_tests PRIVATE ERL2D_FUZZ_MPI=1)
endif()
erl2d_deterministic(erl2d_tests)
# Catch2 v2 is one large header: parse it once for all the test files (a good part of the
# suite's build time in CI, which builds it twice: Release and sanitizers). The precompiled
# header belongs to a target of its own whose sources never change: one on erl2d_tests itself is
# rebuilt whenever a test file is added or removed (measured with CMake's Makefiles). Then only
# the new file compiles under Ninja (tools/build's generator); Makefiles still recompile every
# test object, since their flags file lists each source.
# An executable, like erl2d_tests, so the header is compiled with the same position-independence
# flags (-fPIE), which a precompiled header must share with its users.
# With Catch2, the outside and standard headers most test files include (directly or through
# erl2d's headers): fmt and Eigen come with their targets' definitions (FMT_SHARED;
# EIGEN_DONT_PARALLELIZE from erl2d_deterministic), so the header is valid for every test file
# (-Winvalid-pch: an unusable one is an error in the Release build, not a silent slowdown).
add_executable(erl2d_tests_pch pch_anchor.cpp)
target_link_libraries(erl2d_tests_pch PRIVATE Catch2::Catch2 fmt::fmt Eigen3::Eigen)
target_precompile_headers(erl2d_tests_pch PRIVATE <catch2/catch.hpp> <fmt/format.h> <Eigen/Core> <algorithm> <cmath>
                          <filesystem> <fstream> <map> <regex> <sstream> <string> <vector>)
erl2d_deterministic(erl2d_tests_pch)
target_precompile_headers(erl2d_tests REUSE_FROM erl2d_tests_pch)
# Under the sanitizers (tools/run-tests' second pass) the test files themselves compile at -O0:
# they hold Catch2's expansions and little of the work, which runs in erl2d's libraries and the
# erl2d executable (at -O1 there, as the sanitizer build's flags say), so the pass spends far less
# time compiling them (about 40% of its compile time at -O1) for the same checks. The header
# must be compiled the same way (__OPTIMIZE__ is part of its validity).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_compile_options(erl2d_tests_pch PRIVATE -O0)
  target_compile_options(erl2d_tests PRIVATE -O0)
endif()
# main.cpp defines CATCH_CONFIG_MAIN before its include, which a precompiled header would precede.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# The test files of one folder compile together, in batches of at most ERL2D_TEST_BATCH (CMake's
# unity build): each batch parses erl2d's headers once, which halves the suite's compile time, a
# third of CI's. A folder's files share its module's names and using-directives; files of different
# folders never share a batch, so one module's names never meet another's. Adding a file regroups
# only its own folder. Helpers two files need live in tests/support/ or the folder's *_support.h,
# once (two files' anonymous-namespace helpers of one name do not compile in one batch). main.cpp
# and fuzz/fuzz_inputs.cpp (shared with the fuzz targets) compile alone. ERL2D_TEST_BATCH=1 or
# ERL2D_UNITY_BUILD=OFF: one object per file.
set(ERL2D_TEST_BATCH 8 CACHE STRING "test files of one folder compiled together (1: each alone)")
if(ERL2D_UNITY_BUILD AND ERL2D_TEST_BATCH GREATER 1)
  set_target_properties(erl2d_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(_src IN LISTS ERL2D_TEST_SOURCES)  # sorted (GLOB's order): per folder, count its files
    get_filename_component(_folder "${_src}" DIRECTORY)
    get_filename_component(_folder "${_folder}" NAME)
    if(NOT DEFINED _count_${_folder})
      set(_count_${_folder} 0)
      set(_seen_${_folder} 0)
    endif()
    math(EXPR _count_${_folder} "${_count_${_folder}} + 1")
  endforeach()
  foreach(_src IN LISTS ERL2D_TEST_SOURCES)  # then deal them into even batches
    get_filename_component(_folder "${_src}" DIRECTORY)
    get_filename_component(_folder "${_folder}" NAME)
    math(EXPR _batches "(${_count_${_folder}} + ${ERL2D_TEST_BATCH} - 1) / ${ERL2D_TEST_BATCH}")
    math(EXPR _batch "${_seen_${_folder}} * ${_batches} / ${_count_${_folder}}")
    set_source_files_properties("${_src}" PROPERTIES UNITY_GROUP "${_folder}_${_batch}")
    math(EXPR _seen_${_folder} "${_seen_${_folder}} + 1")
  endforeach()
else()
  set_target_properties(erl2d_tests PROPERTIES UNITY_BUILD OFF)
endif()
# ERL2D_TEST_SPEC: a Catch2 test spec choosing the cases ctest runs (tools/run-tests' sanitizer
# build leaves out "~[slow]~[qemu]"); empty = all.
# --warn NoTests: a ctest whose name selects no test case fails instead of passing empty (a name
# with ';' reached ctest cut at it, a CMake list separator, and so ran nothing).
set(ERL2D_TEST_SPEC "" CACHE STRING "Catch2 test spec of the cases ctest runs (empty: all)")
# A spec of exclusions alone also matches Catch2's hidden ("[.]") cases, so "~[.]" is put before it:
# a hidden case (a tool such as the fuzz seed writer) never becomes a ctest test.
if(ERL2D_TEST_SPEC)
  catch_discover_tests(erl2d_tests TEST_SPEC "~[.]${ERL2D_TEST_SPEC}" EXTRA_ARGS --warn NoTests)
else()
  catch_discover_tests(erl2d_tests EXTRA_ARGS --warn NoTests)
endif()

# The build refuses non-baseline ISA and fast-math flags (a configure per case, a few seconds).
add_test(NAME configure_refuses_isa_and_fast_math_flags
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/configure_refuses_flags.sh ${PROJECT_SOURCE_DIR})

# The Box2D FMA check (cmake/Box2DFmaCheck.cmake): configuring against a Box2D that contains
# fused multiply-adds (x86-64 built with -mfma; Debian's arm64 library or an aarch64 sample) fails
# with the explanation; ERL2D_ALLOW_FMA_BOX2D marks the fingerprint; the scan is cached (~15 s).
add_test(NAME configure_refuses_a_box2d_with_fma
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/box2d/configure_refuses_fma_box2d.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(configure_refuses_a_box2d_with_fma PROPERTIES LABELS box2d SKIP_RETURN_CODE 3)
# A from-source Box2D (-DERL2D_BOX2D_FROM_SOURCE=ON) gives Debian's binary's bits: this build's erl2d
# with its own libbox2d and with Debian's (LD_LIBRARY_PATH): simulate hashes, layer goldens and the
# smoke trials, all equal to golden/ (tests/box2d/from_source_same_bits.sh). Skipped in other builds.
if(ERL2D_BOX2D_FROM_SOURCE)
  add_test(NAME box2d_from_source_gives_debians_bits
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/box2d/from_source_same_bits.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:erl2d>
                   /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
else()
  add_test(NAME box2d_from_source_gives_debians_bits
           COMMAND sh -c "echo 'note: this build links the Debian libbox2d; configure with -DERL2D_BOX2D_FROM_SOURCE=ON to compare: skipped'; exit 3")
endif()
set_tests_properties(box2d_from_source_gives_debians_bits PROPERTIES LABELS box2d SKIP_RETURN_CODE 3)

# The aarch64 cross build (cmake/aarch64-linux-gnu.cmake) under qemu-aarch64 against golden/: the
# layer goldens and both smoke configs with 1 and 2 threads (tools/cross-check --arch aarch64; a few
# minutes of emulation, so not in tools/run-tests' default run: ctest -L aarch64). Skipped, with
# the reason, without qemu-aarch64 or without that build (ERL2D_ARM64_BUILD, default build-arm64/).
set(ERL2D_ARM64_BUILD "${PROJECT_SOURCE_DIR}/build-arm64" CACHE PATH "The aarch64 cross build the aarch64 test runs")
add_test(NAME aarch64_under_qemu_gives_the_goldens
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/aarch64/qemu_goldens.sh ${PROJECT_SOURCE_DIR} ${ERL2D_ARM64_BUILD})
set_tests_properties(aarch64_under_qemu_gives_the_goldens PROPERTIES LABELS aarch64 SKIP_RETURN_CODE 3 TIMEOUT 3600)

# The course kit's instructor side (tests/course/: the stub graded below full marks, the
# wrong versions losing points, the solution's own tests). A student's kit
# (tools/make-student-kit) has no tests/course/, and builds and tests without it.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/course/CMakeLists.txt)
  add_subdirectory(course)
endif()
# erl2d serve's pages in headless Chromium beside a running run: they render, a new generation
# appears without a reload, a replay is shown bit-identical; screenshots in tests/serve-screenshots/.
if(ERL2D_SERVE)
  add_test(NAME serve_pages_in_chromium
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve/serve_in_chromium.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:erl2d> ${CMAKE_CURRENT_BINARY_DIR}/serve-screenshots)
  set_tests_properties(serve_pages_in_chromium PROPERTIES LABELS chromium SKIP_RETURN_CODE 3 TIMEOUT 240)
endif()
# The report's SVG figures (draw's SVG backend) in headless Chromium: non-blank, 900 x 540.
add_test(NAME report_figures_in_chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/screenshot_figures.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:erl2d>
                 ${CMAKE_CURRENT_BINARY_DIR}/report_figures)
set_tests_properties(report_figures_in_chromium PROPERTIES LABELS "report;chromium" SKIP_RETURN_CODE 3)

# MuJoCo as the outside check of the body format (tests/mujoco/mujoco_check.cpp): the baseline,
# the other bodies of morphologies/ (Gymnasium's Hopper, Walker2d, HalfCheetah) and every body of
# 1,000 seeded mutation sequences load and step in MuJoCo and agree with erl2d (and `erl2d check`)
# on bodies, joints, actuators and masses. Debian's libmujoco-dev (2.2.2); without it the test is skipped with a note.
# Found by header and library, not by Debian's mujocoConfig.cmake: that names
# /usr/include/libqhull_r/ as an include path, which exists only with libqhull-dev installed.
find_path(ERL2D_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(ERL2D_MUJOCO_LIBRARY mujoco)
if(ERL2D_MUJOCO_INCLUDE AND ERL2D_MUJOCO_LIBRARY)
  add_executable(erl2d_mujoco_check mujoco/mujoco_check.cpp)
  target_include_directories(erl2d_mujoco_check SYSTEM PRIVATE ${ERL2D_MUJOCO_INCLUDE})
  target_link_libraries(erl2d_mujoco_check PRIVATE erl2d_evo erl2d_sim erl2d_morph erl2d_core ${ERL2D_MUJOCO_LIBRARY})
  erl2d_deterministic(erl2d_mujoco_check)
  add_test(NAME mujoco_loads_every_body_erl2d_writes
           COMMAND erl2d_mujoco_check ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/morphologies $<TARGET_FILE:erl2d>
                   ${CMAKE_CURRENT_BINARY_DIR}/mujoco_check)
else()
  add_test(NAME mujoco_loads_every_body_erl2d_writes
           COMMAND sh -c "echo 'note: MuJoCo not found (Debian: apt-get install libmujoco-dev): skipped'; exit 3")
endif()
# COST: ctest starts it first (about 70 s, the longest test), beside the rest, instead of last.
set_tests_properties(mujoco_loads_every_body_erl2d_writes PROPERTIES LABELS mujoco SKIP_RETURN_CODE 3 COST 1000)

# Layering (docs/architecture.md's table) checked on every #include of src/, and shown to fail
# when an upward include, an include of an unlinked module or a library outside its module is added.
add_test(NAME check_layers_passes_and_fails_on_an_upward_include
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/check_layers)
set_tests_properties(check_layers_passes_and_fails_on_an_upward_include PROPERTIES LABELS layers)
add_test(NAME build_refuses_an_include_of_an_unlinked_module
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/build_refuses_unlinked_include.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(build_refuses_an_include_of_an_unlinked_module PROPERTIES LABELS layers)

# docs/results.md shows exactly what `erl2d report golden/thesis --trials LIST` prints for the
# trial list the page names (tools/results-page --check); its figures are the report's too.
add_test(NAME results_page_matches_report
         COMMAND ${PROJECT_SOURCE_DIR}/tools/results-page --check --erl2d $<TARGET_FILE:erl2d>)
# golden/thesis-rerun/ (the published thesis trials rerun with their gait measured) holds its
# originals' rows exactly, plus a gait row per episode.
add_test(NAME thesis_rerun_matches_thesis
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/thesis_rerun_matches.sh ${PROJECT_SOURCE_DIR})
# The published course-size reports (docs/results/robots/, docs/results/future-work/) equal
# `erl2d report` of their runs' goldens (golden/robots/, golden/future-work/).
add_test(NAME published_reports_match_their_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/published_reports_match.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:erl2d> ${CMAKE_CURRENT_BINARY_DIR}/published_reports)
set_tests_properties(published_reports_match_their_runs PROPERTIES LABELS report)

# The Slurm templates (tools/slurm/) against a real Slurm: tools/slurm/local-slurm-test starts
# munged, slurmctld and slurmd (Debian's slurm-wlm) on localhost in a temporary folder with free
# ports, runs the smoke array through array.sbatch, report.sbatch and submit, stops tasks mid-trial
# (scancel, the time-limit signal, scontrol requeue) and verifies every trial against
# golden/trial-smoke-erl.csv (about 20 s). Skipped, with the reason, where Slurm cannot start
# (no slurm-wlm or munge, not root). Only this test: ctest -L slurm.
add_test(NAME slurm_array_requeue_resume_report
         COMMAND ${PROJECT_SOURCE_DIR}/tools/slurm/local-slurm-test $<TARGET_FILE:erl2d>)
set_tests_properties(slurm_array_requeue_resume_report PROPERTIES LABELS slurm SKIP_RETURN_CODE 3 TIMEOUT 600)

# The installed erl2d (cmake/Install.cmake) in a temporary prefix, used from another folder: its
# erl2d, a find_package(erl2d CONFIG) consumer and a pkg-config consumer print the baseline hash
# of `erl2d simulate`; the installed smoke config runs and verifies (tests/install/install_test.sh,
# about 40 s). Not in sanitizer or fuzzing builds: the consumers are plain programs and would not
# link against instrumented libraries.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND NOT ERL2D_FUZZ)
  add_test(NAME install_prefix_consumers_print_the_cli_hash
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   $<TARGET_FILE:erl2d> ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install_prefix_consumers_print_the_cli_hash PROPERTIES LABELS install)
endif()

# The Python suite (tests/python, pytest; docs/python.md's examples run in it): the module of this
# build beside the erl2d of this build. About 25 s.
if(ERL2D_HAVE_PYTHON)
  add_test(NAME python_pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  # pip install from nothing in a fresh venv (a CMake build of minutes): ctest -L pip, outside
  # tools/run-tests' default run; tests/python/test_packaging.py is its fast path there.
  add_test(NAME pip_install_from_scratch
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_from_scratch.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:erl2d>)
  set_tests_properties(pip_install_from_scratch PROPERTIES LABELS pip TIMEOUT 1800)
  set_tests_properties(python_pytest PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ERL2D_CLI=$<TARGET_FILE:erl2d>;ERL2D_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
