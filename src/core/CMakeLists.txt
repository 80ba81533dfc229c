# core: deterministic math, RNG streams, hashing, floating-point environment, errors.
# Depends on nothing else of erl2d.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
string(JOIN " " ERL2D_FINGERPRINT_FLAGS ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} ${ERL2D_DETERMINISM_FLAGS})
# A Box2D with FMA instructions, allowed by ERL2D_ALLOW_FMA_BOX2D (cmake/Box2DFmaCheck.cmake), marks
# every manifest, snapshot and golden this build writes: its results are not the reproducible ones.
if(ERL2D_BOX2D_HAS_FMA)
  string(APPEND ERL2D_FINGERPRINT_FLAGS " box2d-fma")
endif()
configure_file(build_info.h.in ${CMAKE_BINARY_DIR}/generated/core/build_info.h @ONLY)
# The commit at build time (core/build_stamp.h): a target that runs at every build and rewrites
# the generated file only when the commit or the tree's cleanliness changed.
set(ERL2D_BUILD_STAMP_CPP ${CMAKE_BINARY_DIR}/generated/core/build_stamp.cpp)
add_custom_target(erl2d_build_stamp BYPRODUCTS ${ERL2D_BUILD_STAMP_CPP}
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ERL2D_BUILD_STAMP_CPP}
                          -P ${PROJECT_SOURCE_DIR}/cmake/BuildStamp.cmake
                  COMMENT "" VERBATIM)
set_source_files_properties(${ERL2D_BUILD_STAMP_CPP} PROPERTIES GENERATED ON SKIP_UNITY_BUILD_INCLUSION ON)

add_library(erl2d_core STATIC det_math.cpp rng.cpp normal_fill.cpp hash.cpp fp_env.cpp error.cpp file_io.cpp json.cpp xml_text.cpp closest_word.cpp utc_time.cpp
                              ${ERL2D_BUILD_STAMP_CPP})
add_dependencies(erl2d_core erl2d_build_stamp)
# Its own headers (core/...) come from cmake/Layering.cmake, like every module's; build_info.h here.
target_include_directories(erl2d_core PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
target_link_libraries(erl2d_core PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE PkgConfig::SLEEF)
erl2d_deterministic(erl2d_core)

# The interposer of Box2D's libm imports. An OBJECT library so its definitions always land in
# the executable itself (an archive member would only be pulled in by a reference).
add_library(erl2d_libm_interpose OBJECT libm_interpose.cpp)
target_include_directories(erl2d_libm_interpose PRIVATE ${CMAKE_BINARY_DIR}/include/core)  # core's headers only
target_link_libraries(erl2d_libm_interpose PUBLIC PkgConfig::SLEEF)
target_compile_options(erl2d_libm_interpose PRIVATE -fno-builtin)
# Its object is installed under its own name (cmake/Install.cmake, erl2d.pc), never as a batch.
set_source_files_properties(libm_interpose.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
erl2d_deterministic(erl2d_libm_interpose)
