# Determinism flags for every erl2d target.
#
# Why: glibc's libm and Eigen pick code paths by CPU feature, and the compiler may fuse a*b+c
# into an FMA when the ISA allows it. Either changes result bits between machines, and a chaotic
# simulation amplifies one changed bit into a different trajectory. So erl2d compiles for
# baseline x86-64 (SSE2), with contraction off and IEEE semantics, and refuses to configure when
# the flags ask for anything else. The aarch64 cross build (cmake/aarch64-linux-gnu.cmake) gets
# the same flags and gives the same bits (docs/building.md).
#
# The one exception, and its rule: nn's kernel files (src/nn/simd/kernels_avx2.cpp and
# kernels_avx512.cpp) are compiled with -mavx2 / -mavx512f, registered by erl2d_isa_kernel()
# below and chosen at run time by CPUID (src/nn/isa.h, docs/simd.md). That is safe because those
# files contain only vector bodies whose every lane performs the same IEEE mul/add/div/sqrt
# sequence as the SSE2 body (vectorised across outputs or samples, never across a sum), include
# no Eigen and no library code that could be compiled wide, keep -ffp-contract=off (so the
# compiler fuses nothing), and never get FMA (-mno-fma where the compiler allows it; the test
# "no FMA instruction anywhere in erl2d" scans the disassembly). Any ISA flag on any other
# target or source file is refused at the end of configuration (_erl2d_check_isa_flags).

set(ERL2D_DETERMINISM_FLAGS -ffp-contract=off -fno-fast-math -fno-unsafe-math-optimizations)

set(_erl2d_all_flags "${CMAKE_CXX_FLAGS}")
foreach(_cfg DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
  string(APPEND _erl2d_all_flags " ${CMAKE_CXX_FLAGS_${_cfg}}")
endforeach()
# Anything but baseline: -march other than x86-64, any -mavx*/-mfma*/-msse3+, fast-math family.
set(_erl2d_bad_patterns "-march=[^ ]*" "-mavx[^ ]*" "-mfma[^ ]*" "-msse3" "-mssse3" "-msse4[^ ]*"
    "-mf16c" "-ffast-math" "-Ofast" "-funsafe-math-optimizations" "-ffp-contract=fast" "-mfpmath=387")
string(REPLACE " " ";" _erl2d_flag_list "${_erl2d_all_flags}")
foreach(_flag ${_erl2d_flag_list})
  set(_bad "")
  foreach(_pattern ${_erl2d_bad_patterns})
    if(_flag MATCHES "^${_pattern}$" AND NOT _flag STREQUAL "-march=x86-64")
      set(_bad "${_flag}")
    endif()
  endforeach()
  if(_bad)
    message(FATAL_ERROR
      "erl2d: the compile flags contain '${_bad}' (CMAKE_CXX_FLAGS*: '${_erl2d_all_flags}').\n"
      "erl2d's results must be bit-identical on every x86-64 CPU. ISA extensions beyond baseline "
      "x86-64 let Eigen and the compiler use FMA/AVX, and fast-math lets the compiler reorder "
      "floating-point sums; both change result bits between machines. Remove the flag. "
      "Determinism flags are set in cmake/Determinism.cmake.")
  endif()
endforeach()

# The two architectures erl2d gives the same bits on (docs/building.md): x86-64 (the goldens' own)
# and aarch64 (cmake/aarch64-linux-gnu.cmake; NEON kernels with SSE2's arithmetic, Eigen kept scalar).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(ERL2D_ARCH x86_64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(ERL2D_ARCH aarch64)
else()
  message(FATAL_ERROR "erl2d: CMAKE_SYSTEM_PROCESSOR is '${CMAKE_SYSTEM_PROCESSOR}'; erl2d's bit-identical results are "
                      "defined for x86-64 and aarch64 only (nn's kernels have bodies for those two).")
endif()

# The flags a registered kernel file gets, per path. GCC's -mavx512f does not imply FMA and
# -mno-fma keeps it off; Clang's -mavx512f implies FMA and its -mno-fma would also turn
# AVX-512F off, so there the guarantee is -ffp-contract=off plus the disassembly test.
set(ERL2D_ISA_FLAGS_avx2 -mavx2 -mno-fma)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(ERL2D_ISA_FLAGS_avx512 -mavx512f -mno-fma)
else()
  set(ERL2D_ISA_FLAGS_avx512 -mavx512f)
endif()

# erl2d_isa_kernel(target source isa): compile one source of target with the flags of isa (avx2
# or avx512) and record it as an allowed exception. Only for files written to the rule above.
function(erl2d_isa_kernel target source isa)
  if(NOT DEFINED ERL2D_ISA_FLAGS_${isa})
    message(FATAL_ERROR "erl2d_isa_kernel: unknown path '${isa}' (avx2 or avx512)")
  endif()
  get_filename_component(_abs "${source}" ABSOLUTE)
  if(NOT _abs MATCHES "/src/nn/simd/kernels_[a-z0-9]+\\.cpp$")
    message(FATAL_ERROR "erl2d_isa_kernel: '${source}' is not one of nn's kernel files (src/nn/simd/kernels_*.cpp); "
                        "ISA flags are allowed nowhere else (cmake/Determinism.cmake)")
  endif()
  set_property(SOURCE "${_abs}" APPEND PROPERTY COMPILE_OPTIONS ${ERL2D_ISA_FLAGS_${isa}})
  # Never batched with other files (a unity build): its flags are its own.
  set_property(SOURCE "${_abs}" PROPERTY SKIP_UNITY_BUILD_INCLUSION ON)
  set_property(GLOBAL APPEND PROPERTY ERL2D_ISA_KERNEL_SOURCES "${_abs}")
endfunction()

# At the end of configuration: no target and no source file other than the registered kernel
# files carries an ISA or fast-math flag, whether set on the target, its interface, or the file.
function(_erl2d_check_isa_flags)
  get_property(_allowed GLOBAL PROPERTY ERL2D_ISA_KERNEL_SOURCES)
  set(_dirs "${CMAKE_SOURCE_DIR}")
  set(_targets "")
  while(_dirs)
    list(POP_FRONT _dirs _d)
    get_property(_t DIRECTORY "${_d}" PROPERTY BUILDSYSTEM_TARGETS)
    list(APPEND _targets ${_t})
    get_property(_sub DIRECTORY "${_d}" PROPERTY SUBDIRECTORIES)
    list(APPEND _dirs ${_sub})
    get_property(_dopts DIRECTORY "${_d}" PROPERTY COMPILE_OPTIONS)
    _erl2d_refuse_isa("directory ${_d}" "${_dopts}")
  endwhile()
  foreach(_t ${_targets})
    foreach(_prop COMPILE_OPTIONS INTERFACE_COMPILE_OPTIONS COMPILE_FLAGS)
      get_target_property(_v ${_t} ${_prop})
      if(_v)
        _erl2d_refuse_isa("target ${_t} (${_prop})" "${_v}")
      endif()
    endforeach()
    get_target_property(_type ${_t} TYPE)
    if(_type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    get_target_property(_srcs ${_t} SOURCES)
    get_target_property(_tdir ${_t} SOURCE_DIR)
    foreach(_s ${_srcs})
      if(_s MATCHES "^\\$<")
        continue()
      endif()
      get_filename_component(_abs "${_s}" ABSOLUTE BASE_DIR "${_tdir}")
      get_source_file_property(_o "${_abs}" TARGET_DIRECTORY ${_t} COMPILE_OPTIONS)
      get_source_file_property(_f "${_abs}" TARGET_DIRECTORY ${_t} COMPILE_FLAGS)
      set(_flags "")
      if(_o)
        list(APPEND _flags ${_o})
      endif()
      if(_f)
        string(REPLACE " " ";" _fl "${_f}")
        list(APPEND _flags ${_fl})
      endif()
      if(_abs IN_LIST _allowed)
        # A kernel file: its own ISA flag, but never FMA, -march or fast-math.
        foreach(_flag ${_flags})
          if(_flag MATCHES "^-mfma|^-march=|^-ffast-math$|^-Ofast$|^-ffp-contract=(fast|on)$")
            message(FATAL_ERROR "erl2d: kernel file ${_abs} has '${_flag}'; kernels get -mavx2/-mavx512f only "
                                "(cmake/Determinism.cmake)")
          endif()
        endforeach()
      else()
        _erl2d_refuse_isa("source ${_abs} of target ${_t}" "${_flags}")
      endif()
    endforeach()
  endforeach()
endfunction()

function(_erl2d_refuse_isa where flags)
  foreach(_flag ${flags})
    foreach(_pattern ${_erl2d_bad_patterns})
      if(_flag MATCHES "^${_pattern}$" AND NOT _flag STREQUAL "-march=x86-64")
        message(FATAL_ERROR
          "erl2d: ${where} has the flag '${_flag}'. ISA extensions beyond baseline x86-64 are allowed only "
          "in nn's registered kernel files (erl2d_isa_kernel in cmake/Determinism.cmake), and fast-math nowhere.")
      endif()
    endforeach()
  endforeach()
endfunction()

cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL _erl2d_check_isa_flags)

# ERL2D_WERROR: warnings are errors (CI's Release build, tools/run-tests with ERL2D_WERROR=ON),
# so the default build stays free of them. Off by default: a student's unused variable must
# not stop tools/grade.
option(ERL2D_WERROR "Treat compiler warnings as errors" OFF)

# erl2d_deterministic(target): apply the flags to one target (every erl2d target calls it).
# GCC 12's object-size warnings (-Warray-bounds, -Wstringop-overflow/-overread) misfire on
# std::string concatenation once enough is inlined (known GCC 12 false positives): whether they fire
# depends on the inlining context and even on the length of a path literal (ERL2D_SOURCE_DIR), so a
# unity batch or another checkout folder turned a clean build red. Off for GCC 12 and older only;
# the sanitizer pass checks the bounds those warnings guess at.
set(ERL2D_GCC_FALSE_POSITIVES "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(ERL2D_GCC_FALSE_POSITIVES -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
endif()

function(erl2d_deterministic target)
  target_compile_options(${target} PRIVATE ${ERL2D_DETERMINISM_FLAGS} -Wall -Wextra ${ERL2D_GCC_FALSE_POSITIVES}
                                           $<$<BOOL:${ERL2D_WERROR}>:-Werror>)
  # Eigen: no multithreading inside products, no CPU-dependent blocking (cache sizes are fixed in
  # code before the first product), no vectorisation wider than SSE2 (implied by baseline ISA).
  target_compile_definitions(${target} PRIVATE EIGEN_DONT_PARALLELIZE)
  # aarch64: Eigen's NEON code fuses (pmadd is vfmaq, its GEMM kernel vfmaq_laneq, whatever
  # -ffp-contract says) and blocks its GEMM for 32 registers (mr = 12, not SSE2's 8), so it would
  # give other bits than the x86-64 build. Scalar Eigen is only ever used where its result does
  # not depend on packets (copies, elementwise maps); every sum erl2d needs is erl2d's own code
  # in the SSE2 build's order (docs/simd.md).
  if(ERL2D_ARCH STREQUAL "aarch64")
    target_compile_definitions(${target} PRIVATE EIGEN_DONT_VECTORIZE)
  endif()
endfunction()
