# python: the erl2d Python module (docs/python.md). The native part `erl2d._erl2d` (pybind11)
# links the same static libraries as the erl2d executable, with the same flags, plus the CLI's
# objects (cli/entry.h: python3 -m erl2d; cli/run_display.h: erl2d.run's progress lines); the package's Python files
# (erl2d/) lie beside it in BUILD/python/erl2d, so PYTHONPATH=BUILD/python imports the build.
# On top of the stack: nothing includes it.
pybind11_add_module(erl2d_python MODULE NO_EXTRAS module.cpp walker.cpp policy.cpp run.cpp train.cpp course.cpp serve.cpp libm_route.cpp)
set_target_properties(erl2d_python PROPERTIES OUTPUT_NAME _erl2d
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/erl2d)
target_link_libraries(erl2d_python PRIVATE erl2d_cli_objects)
target_compile_definitions(erl2d_python PRIVATE ERL2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ERL2D_SERVE)
  target_compile_definitions(erl2d_python PRIVATE ERL2D_HAVE_SERVE=1)
endif()
# The module's own references to sinf, cosf, ... bind to the interposer's definitions in it
# (python/libm_route.h), not to libm's, which python3 loaded first.
target_link_options(erl2d_python PRIVATE -Wl,-Bsymbolic-functions)
erl2d_deterministic(erl2d_python)
erl2d_module_headers(erl2d_python python)

file(GLOB ERL2D_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/erl2d/*.py)
foreach(_f ${ERL2D_PY_FILES})
  get_filename_component(_n "${_f}" NAME)
  configure_file("${_f}" "${CMAKE_BINARY_DIR}/python/erl2d/${_n}" COPYONLY)
endforeach()

if(ERL2D_BOX2D_FROM_SOURCE)  # the installed module finds the libbox2d.so installed in PREFIX/lib
  file(RELATIVE_PATH _to_lib "/prefix/${ERL2D_PYTHON_INSTALL_DIR}/erl2d" "/prefix/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(erl2d_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
endif()
install(TARGETS erl2d_python LIBRARY DESTINATION ${ERL2D_PYTHON_INSTALL_DIR}/erl2d)
install(FILES ${ERL2D_PY_FILES} DESTINATION ${ERL2D_PYTHON_INSTALL_DIR}/erl2d)
