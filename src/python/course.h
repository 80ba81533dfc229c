#pragma once
// The Python track of the course (docs/course/python.md): a Python function as an evo::Selection
// (erl2d.run's selection_override, erl2d.grade) and the course's grading with it, which is
// the course module's (course/grade.h), not Python's.
#include <pybind11/pybind11.h>

namespace erl2d::python {

// Adds erl2d._erl2d.Individual, SelectionStream, _SelectionOverride and _grade_course.
void add_course(pybind11::module_& m);

}  // namespace erl2d::python
