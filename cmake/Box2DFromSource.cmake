# -DERL2D_BOX2D_FROM_SOURCE=ON: Box2D 2.4.1 built here, from Debian's source package, with
# erl2d's flags (docs/building.md).
#
# Why: a binary libbox2d carries its builder's flags, and where the target ISA has FMA (arm64,
# x86-64-v3, -march=native) GCC fuses a*b+c by default: Box2DFmaCheck.cmake refuses such a
# library. Built from source with -ffp-contract=off, no fast-math and the baseline ISA (the flags
# every erl2d target gets, checked by Determinism.cmake), Box2D performs the same multiply-then-add
# sequence as Debian's x86-64 binary on any machine, and the suite shows the bits are the same
# (tests/box2d/from_source_same_bits.sh).
#
# The source is never in the repository and CMake downloads nothing: `ERL2D_BOX2D_FROM_SOURCE=1
# tools/install-deps` runs `apt-get source box2d` (Debian's orig tarball with Debian's patches)
# into ~/.cache/erl2d/box2d-2.4.1, the default of ERL2D_BOX2D_SOURCE_DIR.
#
# The library is shared, named and built like Debian's (libbox2d.so.2.4.1, soname libbox2d.so.2,
# hidden visibility with B2_API exports), so that Box2D's libm calls stay imports that the
# executable's SLEEF definitions take (core/libm_interpose.h) and the Python module can route them
# (python/libm_route.h), exactly as with Debian's. Box2D's own CMakeLists builds it (add_subdirectory),
# so `cmake --install` installs it with its headers and package, beside erl2d.

if(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
  set(_erl2d_box2d_default "$ENV{XDG_CACHE_HOME}/erl2d/box2d-2.4.1")
else()
  set(_erl2d_box2d_default "$ENV{HOME}/.cache/erl2d/box2d-2.4.1")
endif()
set(ERL2D_BOX2D_SOURCE_DIR "${_erl2d_box2d_default}" CACHE PATH
    "Box2D 2.4.1 from Debian's source package (`apt-get source box2d`; ERL2D_BOX2D_FROM_SOURCE=1 tools/install-deps puts it in the default place)")

set(_erl2d_box2d_fetch "ERL2D_BOX2D_FROM_SOURCE=1 tools/install-deps (it adds a deb-src entry and runs `apt-get source box2d` into ~/.cache/erl2d), or point -DERL2D_BOX2D_SOURCE_DIR at such a folder")
if(NOT EXISTS "${ERL2D_BOX2D_SOURCE_DIR}/CMakeLists.txt" OR NOT EXISTS "${ERL2D_BOX2D_SOURCE_DIR}/include/box2d/box2d.h")
  message(FATAL_ERROR "erl2d: ERL2D_BOX2D_FROM_SOURCE=ON, but ERL2D_BOX2D_SOURCE_DIR (${ERL2D_BOX2D_SOURCE_DIR}) holds no "
                      "Box2D source. Fetch it: ${_erl2d_box2d_fetch}.")
endif()
file(STRINGS "${ERL2D_BOX2D_SOURCE_DIR}/CMakeLists.txt" _erl2d_box2d_project REGEX "^project\\(box2d VERSION [0-9.]+\\)")
if(NOT _erl2d_box2d_project MATCHES "VERSION 2\\.4\\.1\\)")
  message(FATAL_ERROR "erl2d: ${ERL2D_BOX2D_SOURCE_DIR} is not Box2D 2.4.1 ('${_erl2d_box2d_project}'); erl2d's goldens "
                      "were made with 2.4.1. Fetch it: ${_erl2d_box2d_fetch}.")
endif()
# The Debian revision, for the configure log ("unpacked by hand" when there is no debian/ folder).
set(ERL2D_BOX2D_SOURCE_VERSION "2.4.1 (no debian/changelog)")
if(EXISTS "${ERL2D_BOX2D_SOURCE_DIR}/debian/changelog")
  file(STRINGS "${ERL2D_BOX2D_SOURCE_DIR}/debian/changelog" _erl2d_box2d_changelog LIMIT_COUNT 1)
  string(REGEX REPLACE "^box2d \\(([^)]+)\\).*" "Debian \\1" ERL2D_BOX2D_SOURCE_VERSION "${_erl2d_box2d_changelog}")
endif()
# Never inside the repository unless git ignores it (a build folder): the source is Debian's, not erl2d's.
file(REAL_PATH "${ERL2D_BOX2D_SOURCE_DIR}" _erl2d_box2d_real)
file(REAL_PATH "${PROJECT_SOURCE_DIR}" _erl2d_repo_real)
string(FIND "${_erl2d_box2d_real}/" "${_erl2d_repo_real}/" _erl2d_box2d_inside)
if(_erl2d_box2d_inside EQUAL 0)
  execute_process(COMMAND git check-ignore -q "${_erl2d_box2d_real}" WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  RESULT_VARIABLE _erl2d_ignored OUTPUT_QUIET ERROR_QUIET)
  if(NOT _erl2d_ignored EQUAL 0)
    message(FATAL_ERROR "erl2d: ERL2D_BOX2D_SOURCE_DIR (${ERL2D_BOX2D_SOURCE_DIR}) is inside the repository and not "
                        "ignored by git: Box2D's source must not be added to erl2d. Keep it in ~/.cache/erl2d or a build folder.")
  endif()
endif()
message(STATUS "erl2d: Box2D from source: ${ERL2D_BOX2D_SOURCE_DIR} (${ERL2D_BOX2D_SOURCE_VERSION})")

# In a function, so that these settings reach Box2D's CMakeLists and nothing of erl2d's.
# CMP0077 NEW: Box2D's option() calls (it asks for CMake 3.8) keep the values set here.
function(_erl2d_add_box2d_from_source)
  set(CMAKE_POLICY_DEFAULT_CMP0077 NEW)
  set(BUILD_SHARED_LIBS ON)            # as Debian builds it (see above)
  set(BOX2D_BUILD_UNIT_TESTS OFF)
  set(BOX2D_BUILD_TESTBED OFF)         # the testbed needs GLFW, ImGui and OpenGL
  set(BOX2D_BUILD_DOCS OFF)
  add_subdirectory("${ERL2D_BOX2D_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/box2d")
endfunction()
_erl2d_add_box2d_from_source()

# erl2d's floating-point flags (CMAKE_CXX_FLAGS* reach it as they reach every target and are
# checked by Determinism.cmake). No warning flags: it is Debian's code, not erl2d's to fix.
target_compile_options(box2d PRIVATE ${ERL2D_DETERMINISM_FLAGS})
# Its headers are a system library's to erl2d, as /usr/include's are: -Werror judges erl2d only.
get_target_property(_erl2d_box2d_includes box2d INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET box2d PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_erl2d_box2d_includes}")
add_library(box2d::box2d ALIAS box2d)
set(box2d_VERSION 2.4.1)

# The library is checked after it is built, as Debian's is at configure time: a flag that slipped
# past Determinism.cmake cannot give erl2d an FMA Box2D. erl2d_sim waits for the check.
set(_erl2d_box2d_stamp "${CMAKE_BINARY_DIR}/box2d/fma-check.stamp")
add_custom_command(OUTPUT "${_erl2d_box2d_stamp}"
  COMMAND "${CMAKE_COMMAND}" "-DERL2D_FMA_SCAN_LIBRARY=$<TARGET_FILE:box2d>" "-DERL2D_OBJDUMP=${ERL2D_OBJDUMP}"
          "-DCMAKE_OBJDUMP=${CMAKE_OBJDUMP}" "-DERL2D_FMA_SCAN_STAMP=${_erl2d_box2d_stamp}"
          -P "${PROJECT_SOURCE_DIR}/cmake/Box2DFmaCheck.cmake"
  DEPENDS box2d "$<TARGET_FILE:box2d>" "${PROJECT_SOURCE_DIR}/cmake/Box2DFmaCheck.cmake"
  COMMENT "erl2d: checking the from-source Box2D for FMA instructions" VERBATIM)
add_custom_target(erl2d_box2d_fma_check ALL DEPENDS "${_erl2d_box2d_stamp}")

# The installed erl2d finds the installed libbox2d.so beside its own libraries (the Python module,
# installed elsewhere, sets its own: src/python/CMakeLists.txt).
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
