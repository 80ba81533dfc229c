#pragma once
// erl2d.Policy: a trained controller put to use from Python: loaded from a run (the controller at
// the end of a generation's evaluation, recomputed and checked bit for bit:
// picture/trained_controller.h) or from a policy file (io/policy_file.h); its mean action, or an
// action sampled from a stream the caller passes, computed by the learner's own C++ code.
#include <pybind11/pybind11.h>

namespace erl2d::python {

// Adds erl2d._erl2d._Policy and _ActionStream.
void add_policy(pybind11::module_& m);

}  // namespace erl2d::python
