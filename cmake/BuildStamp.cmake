# Script (cmake -P), run at every build: writes OUTPUT, the definitions of core/build_stamp.h, with
# the commit the sources are at and whether the tree differs from it. The file is rewritten only
# when its text changes, so an unchanged checkout rebuilds nothing and a new commit recompiles this
# one file and relinks.
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -P cmake/BuildStamp.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
set(dirty false)
if(NOT rc EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")  # not a git checkout (a source tarball, the student kit)
else()
  # Changed tracked files and untracked files outside .gitignore both make the binary something
  # the commit alone does not describe (CMake globs pick up new source files).
  execute_process(COMMAND git status --porcelain WORKING_DIRECTORY "${SOURCE_DIR}"
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(dirty true)
  endif()
endif()
set(text "// Written at build time by cmake/BuildStamp.cmake: what the sources were.
#include \"core/build_stamp.h\"

namespace erl2d::build {
const char* git_commit() { return \"${commit}\"; }
bool tree_dirty() { return ${dirty}; }
}  // namespace erl2d::build
")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
