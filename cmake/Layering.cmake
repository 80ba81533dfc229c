# The module stack of docs/architecture.md, enforced by the build: a module's headers reach a
# compiler only through the module's CMake target. Each target erl2d_M puts
# BUILD/include/M/ on the include path of what links it (publicly: also of what links that),
# and BUILD/include/M/M is a link to src/M/, so `#include "M/x.h"` compiles exactly where
# erl2d_M is linked. src/ itself is on no include path. tools/check-layers (a ctest) compares the
# includes with the table itself.
function(erl2d_module_headers target module)
  set(root "${CMAKE_BINARY_DIR}/include/${module}")
  if(NOT IS_SYMLINK "${root}/${module}")
    file(MAKE_DIRECTORY "${root}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/src/${module}" "${root}/${module}" SYMBOLIC)
  endif()
  # Installed (cmake/Install.cmake), the headers of every module lie under include/erl2d/M/.
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${root}>" "$<INSTALL_INTERFACE:include/erl2d>")
endfunction()
