# `cmake --install BUILD --prefix P`: the erl2d executable (bin/), the libraries (lib/, static,
# position-independent), their headers (include/erl2d/M/ for module M: `#include "env/walker_env.h"`),
# a CMake package (lib/cmake/erl2d: `find_package(erl2d CONFIG)` gives erl2d::erl2d), a pkg-config
# file (lib/pkgconfig/erl2d.pc) and the data (share/erl2d/: morphologies, configs, seeds, golden).
# The configs name their morphology and seeds relative to their own folder, so the installed
# share/erl2d/configs run from any folder. tests/install/ installs into a temporary prefix and
# builds a consumer with both.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries a consumer links, from the top of the stack down (the order pkg-config lists them).
set(ERL2D_PUBLIC_MODULES course golden report exp io evo rl nn env viz draw sim morph runfolder core)
set(ERL2D_PUBLIC_TARGETS "")
foreach(_m ${ERL2D_PUBLIC_MODULES})
  list(APPEND ERL2D_PUBLIC_TARGETS erl2d_${_m})
  install(DIRECTORY src/${_m}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/erl2d/${_m}
          FILES_MATCHING PATTERN "*.h" PATTERN "*.def")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/core/build_info.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/erl2d/core)

# erl2d::erl2d: every library, the determinism flags for the consumer's own use of erl2d's
# headers (templates and inline code compile in the consumer), and the libm interposer (an
# object file, so Box2D's sinf/cosf/... bind to SLEEF in the consumer's executable too:
# core/libm_interpose.h).
add_library(erl2d_all INTERFACE)
set_target_properties(erl2d_all PROPERTIES EXPORT_NAME erl2d)
target_link_libraries(erl2d_all INTERFACE ${ERL2D_PUBLIC_TARGETS})
target_compile_options(erl2d_all INTERFACE ${ERL2D_DETERMINISM_FLAGS})
target_compile_definitions(erl2d_all INTERFACE EIGEN_DONT_PARALLELIZE)
add_library(erl2d::erl2d ALIAS erl2d_all)

install(TARGETS erl2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${ERL2D_PUBLIC_TARGETS} erl2d_libm_interpose erl2d_all EXPORT erl2dTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/erl2d)
install(EXPORT erl2dTargets NAMESPACE erl2d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/erl2d)
configure_package_config_file(cmake/erl2dConfig.cmake.in ${CMAKE_BINARY_DIR}/erl2dConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/erl2d PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/erl2dConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/erl2dConfig.cmake ${CMAKE_BINARY_DIR}/erl2dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/erl2d)

# pkg-config: the same libraries in link order, the interposer's object file first; the prefix is
# the .pc file's own (${pcfiledir}/../..), so the installed tree can move.
set(ERL2D_PC_LIBS "")
foreach(_m ${ERL2D_PUBLIC_MODULES})
  string(APPEND ERL2D_PC_LIBS " -lerl2d_${_m}")
endforeach()
# Where install(TARGETS ... OBJECTS DESTINATION lib/erl2d) puts the interposer's object file.
set(ERL2D_PC_INTERPOSER "objects-${CMAKE_BUILD_TYPE}/erl2d_libm_interpose/libm_interpose.cpp.o")
string(JOIN " " ERL2D_PC_CFLAGS ${ERL2D_DETERMINISM_FLAGS} -DEIGEN_DONT_PARALLELIZE)
configure_file(cmake/erl2d.pc.in ${CMAKE_BINARY_DIR}/erl2d.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/erl2d.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(DIRECTORY morphologies configs seeds golden DESTINATION ${CMAKE_INSTALL_DATADIR}/erl2d)
# The course's grading data (docs/course/rules/: the populations and the handout's rules in
# words), where erl2d.grade and `erl2d grade` look for them in share/erl2d.
install(DIRECTORY docs/course/rules DESTINATION ${CMAKE_INSTALL_DATADIR}/erl2d/docs/course)
