# The FMA check of the Box2D library erl2d links (docs/building.md).
#
# Why: erl2d's goldens were made with a Box2D whose every a*b+c is a multiply and an add, each
# rounded. A fused multiply-add rounds once, so a Box2D that contains FMA instructions computes
# different bits from the first contact on, and a chaotic simulation turns that into a different
# trajectory: every golden and every other machine's result would differ, with no error. Whether
# a given libbox2d has them is not erl2d's choice: GCC fuses a*b+c by default wherever the target
# ISA has FMA (Debian's arm64 libbox2d.so.2.4.1 holds 1,679 of them; so would any x86-64-v3 or
# -march=native build), and Debian's x86-64 build has none only because baseline x86-64 lacks FMA.
# So the library is disassembled and refused when it holds any.
#
# Two ways in:
#   erl2d_check_box2d_fma(TARGET)   at configure time, for an imported Box2D (Debian's); the result
#                                   is cached, keyed by the library's real path, size and mtime
#                                   and the disassembler, so a reconfigure does not scan again.
#   cmake -DERL2D_FMA_SCAN_LIBRARY=FILE [-DERL2D_OBJDUMP=TOOL] [-DERL2D_ALLOW_FMA_BOX2D=ON]
#         -P cmake/Box2DFmaCheck.cmake
#                                   script mode: scan one file and fail when it holds FMA (the
#                                   build step after the from-source Box2D, cmake/Box2DFromSource.cmake).
#
# -DERL2D_ALLOW_FMA_BOX2D=ON configures anyway, with a warning, and marks the build: "box2d-fma"
# joins the build fingerprint every manifest, snapshot and golden records (core's build_info.h),
# so results of such a build are never taken for reproducible ones. It exists to measure how far
# such a build diverges (docs/goldens.md), not to run experiments.

if(NOT CMAKE_SCRIPT_MODE_FILE)
  set(ERL2D_OBJDUMP "" CACHE FILEPATH "The disassembler of the Box2D FMA check (empty: the toolchain's or the first that reads the library)")
endif()

# Mnemonics of every fused multiply-add family, as objdump (GNU or LLVM) prints them:
#   x86-64  FMA3 vfmadd/vfmsub/vfnmadd/vfnmsub{132,213,231}{ps,pd,ss,sd,ph,sh}, vfmaddsub*/vfmsubadd*;
#           FMA4 vfmaddps, vfnmsubsd, ...; AVX512_4FMAPS v4fmaddps, v4fnmaddss; AVX512-FP16's complex
#           vfmaddcph/vfcmaddcsh.
#   aarch64 scalar fmadd/fmsub/fnmadd/fnmsub; vector and by-element fmla/fmls (also SVE's fnmla,
#           fnmls, fmad, fmsb, fnmad, fnmsb); widening fmlal/fmlsl(2), bfmlalb/t; complex fcmla.
# No x86 mnemonic starts with "f" like these (x87 has no fused forms) and no aarch64 one with "v",
# so one pattern serves both.
set(ERL2D_FMA_MNEMONIC_REGEX
    "v4?fn?m(add|sub)[a-z0-9]*|vfc?maddc[a-z]*|fn?m(add|sub)|fn?ml[as]|fn?m(ad|sb)|fml[as]l2?|bfml[as]l[bt]|fcmla")

# _erl2d_fma_scan(LIBRARY COUNT_VAR SUMMARY_VAR TOOL_VAR ERROR_VAR): disassembles LIBRARY with the
# first disassembler that reads its architecture and counts FMA-family instructions. SUMMARY is
# "N mnemonic, ..." (most frequent first); ERROR is set, and COUNT is -1, when no tool could read it.
function(_erl2d_fma_scan library count_var summary_var tool_var error_var)
  # Candidates: ERL2D_OBJDUMP alone when given; else the toolchain's objdump (a cross toolchain's
  # reads its target), the host's, then the ones that read another architecture.
  if(ERL2D_OBJDUMP)
    set(_candidates "${ERL2D_OBJDUMP}")
  else()
    set(_candidates "")
    if(CMAKE_OBJDUMP)
      list(APPEND _candidates "${CMAKE_OBJDUMP}")
    endif()
    foreach(_name objdump aarch64-linux-gnu-objdump x86_64-linux-gnu-objdump llvm-objdump)
      find_program(_erl2d_objdump_${_name} NAMES ${_name})
      if(_erl2d_objdump_${_name})
        list(APPEND _candidates "${_erl2d_objdump_${_name}}")
      endif()
    endforeach()
    list(REMOVE_DUPLICATES _candidates)
  endif()
  set(_tried "")
  foreach(_tool ${_candidates})
    execute_process(COMMAND "${_tool}" -d --no-show-raw-insn "${library}"
                    RESULT_VARIABLE _rc OUTPUT_VARIABLE _dis ERROR_VARIABLE _err)
    # GNU objdump exits 1 ("can't disassemble for architecture UNKNOWN!") for a foreign one.
    if(NOT _rc EQUAL 0 OR NOT _dis MATCHES "\n[ \t]*[0-9a-f]+:[ \t]*\t")
      string(STRIP "${_err}" _err)
      string(REGEX REPLACE "\n.*" "" _err "${_err}")
      list(APPEND _tried "${_tool} (${_err})")
      continue()
    endif()
    # One match per instruction line: address, tab, mnemonic, then a tab, space or line end.
    string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]*\t(${ERL2D_FMA_MNEMONIC_REGEX})[ \t\n]" _hits "${_dis}")
    list(LENGTH _hits _count)
    set(_mnemonics "")
    foreach(_h ${_hits})
      string(REGEX REPLACE "^\n[ \t]*[0-9a-f]+:[ \t]*\t([a-z0-9]+).*$" "\\1" _m "${_h}")
      list(APPEND _mnemonics "${_m}")
    endforeach()
    set(_summary "")
    if(_mnemonics)
      set(_unique ${_mnemonics})
      list(REMOVE_DUPLICATES _unique)
      set(_entries "")
      foreach(_m ${_unique})
        set(_left ${_mnemonics})
        list(FILTER _left INCLUDE REGEX "^${_m}$")
        list(LENGTH _left _n)
        # Zero-padded so that a descending text sort orders by count.
        string(LENGTH "${_n}" _len)
        math(EXPR _padlen "8 - ${_len}")
        string(SUBSTRING "00000000" 0 ${_padlen} _pad)
        list(APPEND _entries "${_pad}${_n} ${_m}")
      endforeach()
      list(SORT _entries ORDER DESCENDING)
      foreach(_e ${_entries})
        string(REGEX REPLACE "^0+" "" _e "${_e}")
        list(APPEND _summary "${_e}")
      endforeach()
      string(JOIN ", " _summary ${_summary})
    endif()
    set(${count_var} ${_count} PARENT_SCOPE)
    set(${summary_var} "${_summary}" PARENT_SCOPE)
    set(${tool_var} "${_tool}" PARENT_SCOPE)
    set(${error_var} "" PARENT_SCOPE)
    return()
  endforeach()
  if(NOT _tried)
    set(_tried "none found: objdump, aarch64-linux-gnu-objdump, x86_64-linux-gnu-objdump, llvm-objdump")
  endif()
  string(JOIN "; " _tried ${_tried})
  set(${count_var} -1 PARENT_SCOPE)
  set(${summary_var} "" PARENT_SCOPE)
  set(${tool_var} "" PARENT_SCOPE)
  string(CONCAT _error "no disassembler could read it (tried: ${_tried}). Install binutils for its "
                "architecture (Debian: binutils for x86-64, binutils-aarch64-linux-gnu for arm64) or "
                "name one with -DERL2D_OBJDUMP=...")
  set(${error_var} "${_error}" PARENT_SCOPE)
endfunction()

# _erl2d_fma_verdict(LIBRARY COUNT SUMMARY TOOL ERROR): refuses (FATAL_ERROR) or, with
# ERL2D_ALLOW_FMA_BOX2D, warns and sets ERL2D_BOX2D_HAS_FMA in the caller's caller.
function(_erl2d_fma_verdict library count summary tool error)
  if(count EQUAL 0)
    return()
  endif()
  if(count LESS 0)
    set(_what "erl2d: cannot check the Box2D library ${library} for fused multiply-add instructions: ${error}")
  else()
    string(CONCAT _what "erl2d: the Box2D library ${library} contains ${count} fused multiply-add (FMA) "
                        "instructions (${summary}; disassembled with ${tool}).")
  endif()
  set(_why
    "An FMA computes a*b+c with one rounding where a multiply followed by an add rounds twice, so this Box2D "
    "computes other bits than the one erl2d's goldens were made with, from the first contact on, and a chaotic "
    "simulation turns them into a different trajectory: every simulated and trained result would differ from "
    "golden/ and from every other machine, and nothing would report it. (Compilers fuse a*b+c by default where "
    "the target has FMA: Debian's arm64 build, x86-64-v3 or -march=native builds.)\n"
    "Build Box2D 2.4.1 from Debian's source package with erl2d's flags instead:\n"
    "    ERL2D_BOX2D_FROM_SOURCE=1 tools/install-deps\n"
    "    cmake ... -DERL2D_BOX2D_FROM_SOURCE=ON\n"
    "(docs/building.md). -DERL2D_ALLOW_FMA_BOX2D=ON configures anyway and marks the build non-reproducible.")
  if(ERL2D_ALLOW_FMA_BOX2D)
    message(WARNING "${_what}\nERL2D_ALLOW_FMA_BOX2D=ON: configuring anyway. This build's results are NOT "
                    "reproducible; its build fingerprint says box2d-fma.")
    set(ERL2D_BOX2D_HAS_FMA ON PARENT_SCOPE)
  else()
    string(JOIN "" _why_text ${_why})
    message(FATAL_ERROR "${_what}\n${_why_text}")
  endif()
endfunction()

# erl2d_check_box2d_fma(TARGET): the configure-time check of an imported Box2D target. Sets
# ERL2D_BOX2D_HAS_FMA (ON only when allowed through ERL2D_ALLOW_FMA_BOX2D) in the caller's scope.
function(erl2d_check_box2d_fma target)
  set(ERL2D_BOX2D_HAS_FMA OFF PARENT_SCOPE)
  # The file the link uses: the build type's location (honouring MAP_IMPORTED_CONFIG_*), else the
  # default one (Debian's box2dConfig names only the configuration "None").
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
  set(_lib "")
  if(_bt)
    get_target_property(_lib ${target} LOCATION_${_bt})
  endif()
  if(NOT _lib)
    get_target_property(_lib ${target} LOCATION)
  endif()
  if(NOT _lib OR NOT EXISTS "${_lib}")
    message(FATAL_ERROR "erl2d: cannot find the file of the Box2D target ${target} ('${_lib}') to check it for FMA "
                        "instructions (cmake/Box2DFmaCheck.cmake)")
  endif()
  file(REAL_PATH "${_lib}" _real)
  file(SIZE "${_real}" _size)
  file(TIMESTAMP "${_real}" _mtime "%s" UTC)
  set(_key "${_real};${_size};${_mtime};${ERL2D_OBJDUMP};${CMAKE_OBJDUMP};${ERL2D_FMA_MNEMONIC_REGEX}")
  if(DEFINED CACHE{ERL2D_BOX2D_FMA_SCAN_KEY} AND "$CACHE{ERL2D_BOX2D_FMA_SCAN_KEY}" STREQUAL "${_key}")
    set(_count "${ERL2D_BOX2D_FMA_SCAN_COUNT}")
    set(_summary "${ERL2D_BOX2D_FMA_SCAN_SUMMARY}")
    set(_tool "${ERL2D_BOX2D_FMA_SCAN_TOOL}")
    set(_error "")
    set(_tool "${_tool}, result cached")
  else()
    _erl2d_fma_scan("${_real}" _count _summary _tool _error)
    if(_count GREATER_EQUAL 0)  # an unreadable library is not cached: installing a tool must take effect
      set(ERL2D_BOX2D_FMA_SCAN_KEY "${_key}" CACHE INTERNAL "library;size;mtime;tools of the last Box2D FMA scan")
      set(ERL2D_BOX2D_FMA_SCAN_COUNT "${_count}" CACHE INTERNAL "FMA-family instructions found")
      set(ERL2D_BOX2D_FMA_SCAN_SUMMARY "${_summary}" CACHE INTERNAL "FMA-family instructions by mnemonic")
      set(ERL2D_BOX2D_FMA_SCAN_TOOL "${_tool}" CACHE INTERNAL "the disassembler of the scan")
    endif()
  endif()
  if(_count EQUAL 0)
    message(STATUS "erl2d: Box2D ${_real}: no FMA instructions (disassembled with ${_tool})")
  endif()
  _erl2d_fma_verdict("${_real}" "${_count}" "${_summary}" "${_tool}" "${_error}")
  set(ERL2D_BOX2D_HAS_FMA ${ERL2D_BOX2D_HAS_FMA} PARENT_SCOPE)
endfunction()

# Script mode: scan ERL2D_FMA_SCAN_LIBRARY, fail when it holds FMA; ERL2D_FMA_SCAN_STAMP (optional)
# is written on success, for the build step's output.
if(CMAKE_SCRIPT_MODE_FILE AND DEFINED ERL2D_FMA_SCAN_LIBRARY)
  _erl2d_fma_scan("${ERL2D_FMA_SCAN_LIBRARY}" _count _summary _tool _error)
  if(_count EQUAL 0)
    message(STATUS "erl2d: Box2D ${ERL2D_FMA_SCAN_LIBRARY}: no FMA instructions (disassembled with ${_tool})")
  endif()
  _erl2d_fma_verdict("${ERL2D_FMA_SCAN_LIBRARY}" "${_count}" "${_summary}" "${_tool}" "${_error}")
  if(DEFINED ERL2D_FMA_SCAN_STAMP)
    file(WRITE "${ERL2D_FMA_SCAN_STAMP}" "${_count}\n")
  endif()
endif()
