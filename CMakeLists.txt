cmake_minimum_required(VERSION 3.22)
project(erl2d VERSION 0.1.0 LANGUAGES CXX)

# erl2d promises bit-identical results on every x86-64 machine. The flags that guarantee it are
# set and checked in cmake/Determinism.cmake; read it before changing any compile option.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every library position-independent: the Python module (src/python) is a shared object built from
# the same static libraries, and installed consumers may link them into their own shared objects.
# Code generation only; the floating-point semantics are cmake/Determinism.cmake's either way.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(cmake/Determinism.cmake)
include(cmake/Layering.cmake)

# Box2D 2.4.1: Debian's libbox2d (libbox2d-dev), checked for fused multiply-adds before anything
# links it (cmake/Box2DFmaCheck.cmake: an FMA rounds once where the goldens' multiply-then-add
# rounds twice), or built here from Debian's source package with erl2d's flags
# (cmake/Box2DFromSource.cmake). docs/building.md.
option(ERL2D_BOX2D_FROM_SOURCE "Build Box2D 2.4.1 from Debian's source package (ERL2D_BOX2D_SOURCE_DIR) with erl2d's flags" OFF)
option(ERL2D_ALLOW_FMA_BOX2D "Configure against a Box2D that contains FMA instructions; the build is marked non-reproducible" OFF)
include(cmake/Box2DFmaCheck.cmake)
if(ERL2D_BOX2D_FROM_SOURCE)
  include(cmake/Box2DFromSource.cmake)
else()
  find_package(box2d 2.4.1 EXACT REQUIRED)
  erl2d_check_box2d_fma(box2d::box2d)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # Debian nlohmann-json3-dev: every JSON read and written (core/json.h)
# Boost.Math (header-only, libboost-math-dev): the t and normal distributions of erl2d report's
# statistical tests. Only report uses it; it is on no simulated or trained path.
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
# Cairo (libcairo2-dev; tools/install-deps): the PNG and PDF figures of erl2d report and the frames
# of erl2d replay's videos (src/raster, the only user). Drawing only: on no simulated or trained path.
# -DERL2D_CAIRO=OFF builds without it (the aarch64 cross build: libcairo2-dev:arm64 would pull a
# hundred arm64 packages, and upgrade host ones to match); PNG, PDF and video are then an error.
option(ERL2D_CAIRO "Build the PNG, PDF and video output with Cairo (libcairo2-dev)" ON)
if(ERL2D_CAIRO)
  pkg_check_modules(CAIRO IMPORTED_TARGET cairo cairo-pdf)
  if(NOT CAIRO_FOUND)
    message(FATAL_ERROR "erl2d: Cairo not found: run tools/install-deps (libcairo2-dev), or configure with "
                        "-DERL2D_CAIRO=OFF for an erl2d without PNG, PDF and video output")
  endif()
endif()
# cpp-httplib (libcpp-httplib-dev; tools/install-deps): erl2d serve's HTTP server (src/serve, the
# only user). On no simulated or trained path. -DERL2D_SERVE=OFF builds an erl2d without serve
# (the aarch64 cross build), whose serve is then a clear error.
option(ERL2D_SERVE "Build erl2d serve, the page over run folders (libcpp-httplib-dev)" ON)
if(ERL2D_SERVE)
  pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
  if(NOT HTTPLIB_FOUND)
    message(FATAL_ERROR "erl2d: cpp-httplib not found: run tools/install-deps (libcpp-httplib-dev), or configure "
                        "with -DERL2D_SERVE=OFF for an erl2d without serve")
  endif()
endif()
# OpenMPI (libopenmpi-dev, openmpi-bin; tools/install-deps): `erl2d run/resume --mpi` evaluates on
# the ranks of an MPI job (src/mpi). Built by default; -DERL2D_MPI=OFF builds an erl2d whose
# --mpi is a clear error. Only the C API is used (MPI_CXX_SKIP_MPICXX: no deprecated C++ bindings).
option(ERL2D_MPI "Build the MPI evaluation backend (src/mpi; erl2d run --mpi)" ON)
if(ERL2D_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "erl2d: OpenMPI not found: run tools/install-deps (libopenmpi-dev, openmpi-bin), or "
                        "configure with -DERL2D_MPI=OFF for an erl2d without --mpi")
  endif()
endif()

# The Python module (src/python, docs/python.md): pybind11 (pybind11-dev) and the Python headers
# (python3-dev) of Debian's /usr/bin/python3. Built by default when they are found (tools/install-deps
# installs them); -DERL2D_PYTHON=OFF leaves it out, ON makes their absence an error.
set(ERL2D_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found), ON or OFF")
set(ERL2D_HAVE_PYTHON OFF)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize" OR ERL2D_FUZZ)
  # An instrumented module cannot load into an uninstrumented python3 (the sanitizer runtime must come first).
  message(STATUS "erl2d: no Python module in a sanitizer or fuzzing build")
elseif(NOT ERL2D_PYTHON STREQUAL "OFF")
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, whose python3-numpy the tests use (not a pyenv first on PATH)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(ERL2D_HAVE_PYTHON ON)
    set(ERL2D_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
        "Where `cmake --install` puts the package erl2d, relative to the prefix (PYTHONPATH=PREFIX/this)")
    message(STATUS "erl2d: Python module for ${Python_EXECUTABLE} ${Python_VERSION} (pybind11 ${pybind11_VERSION})")
  elseif(ERL2D_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "erl2d: ERL2D_PYTHON=ON but pybind11 or the Python headers were not found: run "
                        "tools/install-deps (pybind11-dev, python3-dev)")
  else()
    message(STATUS "erl2d: no Python module (pybind11-dev and python3-dev not found; tools/install-deps)")
  endif()
endif()

option(ERL2D_BUILD_TESTS "Build the test suite" ON)
# Fuzzing (tools/fuzz): every target gets libFuzzer's coverage instrumentation and ASan+UBSan,
# and tests/fuzz adds one fuzzer per reader. Clang only (libFuzzer is part of clang).
option(ERL2D_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; instruments everything)" OFF)
if(ERL2D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "erl2d: ERL2D_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

# erl2d's own sources compile in batches of up to 8 files per target (CMake's unity build): a
# batch parses the outside and erl2d headers its files share once (CLI11 alone cost each of the
# command line's 22 files about 5 s), which more than halves the build, and CI builds twice. The
# bits are the same: the determinism flags make every operation IEEE's whatever the compiler
# inlines (tools/cross-check compares builds). Names in a file's anonymous namespace must be unique
# within its module, which a batch shows at once. Kernel files with their own ISA flags never join a
# batch (cmake/Determinism.cmake); tests/ batch per folder. ERL2D_UNITY_BUILD=OFF: one object per
# file (the quicker rebuild after editing one file).
# ERL2D_UNITY_BATCH=0 builds each target as one batch, the strictest check of those names.
option(ERL2D_UNITY_BUILD "Compile erl2d's sources in batches (CMake's unity build)" ON)
set(CMAKE_UNITY_BUILD ${ERL2D_UNITY_BUILD})
set(ERL2D_UNITY_BATCH 8 CACHE STRING "files per batch (0: a target's files all in one, the strictest check of names)")
set(CMAKE_UNITY_BUILD_BATCH_SIZE ${ERL2D_UNITY_BATCH})

add_subdirectory(src/core)
add_subdirectory(src/draw)
add_subdirectory(src/raster)
add_subdirectory(src/runfolder)
add_subdirectory(src/nn)
add_subdirectory(src/morph)
add_subdirectory(src/evo)
add_subdirectory(src/sim)
add_subdirectory(src/env)
add_subdirectory(src/rl)
add_subdirectory(src/viz)
add_subdirectory(src/io)
add_subdirectory(src/exp)
add_subdirectory(src/report)
add_subdirectory(src/golden)
add_subdirectory(src/picture)
if(ERL2D_SERVE)
  add_subdirectory(src/serve)
endif()
add_subdirectory(src/course)
if(ERL2D_MPI)
  add_subdirectory(src/mpi)
endif()
add_subdirectory(src/cli)
if(TARGET erl2d_box2d_fma_check)  # the from-source Box2D is checked before anything links it
  add_dependencies(erl2d_sim erl2d_box2d_fma_check)
endif()
# Each module's headers on the include path of what links it, and nowhere else (cmake/Layering.cmake).
foreach(_module core draw raster runfolder nn morph evo sim env rl viz io exp report golden picture course)
  erl2d_module_headers(erl2d_${_module} ${_module})
endforeach()
if(ERL2D_MPI)
  erl2d_module_headers(erl2d_mpi mpi)
endif()
if(ERL2D_SERVE)
  erl2d_module_headers(erl2d_serve serve)
endif()
erl2d_module_headers(erl2d_cli_objects cli)
if(ERL2D_HAVE_PYTHON)
  add_subdirectory(src/python)
endif()
include(cmake/Install.cmake)

if(ERL2D_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERL2D_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
