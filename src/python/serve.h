#pragma once
// erl2d.serve: the page of erl2d serve (serve/server.h) started in the background of a Python
// session; the handle's stop() ends it. Its threads never call into Python.
#include <pybind11/pybind11.h>

namespace erl2d::python {

// Adds erl2d._erl2d._Server.
void add_serve(pybind11::module_& m);

}  // namespace erl2d::python
