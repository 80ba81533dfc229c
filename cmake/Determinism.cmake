# Determinism flags for every erl2d target.
#
# Why: glibc's libm and Eigen pick code paths by CPU feature, and the compiler may fuse a*b+c
# into an FMA when the ISA allows it. Either changes result bits between machines, and a chaotic
# simulation amplifies one changed bit into a different trajectory. So erl2d compiles for
# baseline x86-64 (SSE2), with contraction off and IEEE semantics, and refuses to configure when
# the flags ask for anything else.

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

if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  message(WARNING "erl2d's cross-machine determinism is defined and tested for x86-64 only.")
endif()

# erl2d_deterministic(target): apply the flags to one target (every erl2d target calls it).
function(erl2d_deterministic target)
  target_compile_options(${target} PRIVATE ${ERL2D_DETERMINISM_FLAGS} -Wall -Wextra)
  # Eigen: no multithreading inside products, no CPU-dependent blocking (cache sizes are fixed in
  # code before the first product), no vectorisation wider than SSE2 (implied by baseline ISA).
  target_compile_definitions(${target} PRIVATE EIGEN_DONT_PARALLELIZE)
endfunction()
