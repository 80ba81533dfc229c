#pragma once
// erl2d.run and erl2d.resume: the library's run (exp/run.h) called with keyword arguments, the
// GIL released while it runs; its events printed as the command prints them and passed to a
// Python callback when one is given. No command line is built or parsed.
#include <pybind11/pybind11.h>

namespace erl2d::python {

// Adds erl2d._erl2d._run and _resume.
void add_run(pybind11::module_& m);

}  // namespace erl2d::python
