# Cross-compiling erl2d for aarch64 (arm64) Linux with Debian's cross toolchain
# (docs/building.md, "ARM64"):
#
#   tools/install-deps --arm64 --box2d-source
#   cmake -S . -B build-arm64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
#         -DERL2D_BOX2D_FROM_SOURCE=ON -DERL2D_BUILD_TESTS=OFF -DERL2D_MPI=OFF -DERL2D_PYTHON=OFF -DERL2D_CAIRO=OFF -DERL2D_SERVE=OFF
#   nice cmake --build build-arm64 -j2 --target erl2d
#   qemu-aarch64 build-arm64/src/cli/erl2d golden golden
#
# Debian's multiarch layout: the compiler is g++-aarch64-linux-gnu, its C library is in
# /usr/aarch64-linux-gnu (libc6-dev-arm64-cross), and the arm64 -dev packages (libfmt-dev:arm64,
# libsleef-dev:arm64, ...) put their libraries, CMake packages and pkg-config files under
# /usr/lib/aarch64-linux-gnu beside the host's /usr/lib/x86_64-linux-gnu. Header-only packages
# (Eigen, cereal, CLI11, nlohmann-json, Boost.Math) are the host's own /usr/include. So the find
# root is / and CMAKE_LIBRARY_ARCHITECTURE picks the aarch64 folders.
#
# The determinism flags are the same as on x86-64 (cmake/Determinism.cmake): -ffp-contract=off
# matters more here than anywhere, since every aarch64 CPU has FMA and GCC fuses a*b+c by default.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Programs (python3, git, objdump finders) from the host; libraries, headers and CMake packages
# from the multiarch target folders only, never the host's x86-64 ones.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# cereal is header-only, but Debian's libcereal-dev keeps its CMake package in the host's arch
# folder and is not Multi-Arch (an arm64 one would replace the host's): the host's describes
# the same headers.
if(NOT DEFINED cereal_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/cereal/cerealConfig.cmake)
  set(cereal_DIR /usr/lib/x86_64-linux-gnu/cmake/cereal CACHE PATH "cereal's CMake package (header-only; the host's)")
endif()

# pkg-config (SLEEF): the arm64 .pc files, and the arch-independent ones.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

# Test programs and tools run under Debian's qemu-user; the arm64 libraries' loader and libc
# come from the multiarch libc6:arm64 (or -L /usr/aarch64-linux-gnu).
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)
