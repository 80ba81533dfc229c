#pragma once
// erl2d.train's native part, in a file of its own: exp/evaluator.h and exp/scripted_run.h each
// declare an exp::StepObserver, so no file includes both.
#include <cstdint>
#include <string>

namespace erl2d::python {

// `erl2d train MORPH --episodes N --seed S --json [--config FILE]`'s JSON text. Ctrl-C between
// episodes raises KeyboardInterrupt.
std::string train_json(const std::string& morph, int episodes, std::uint64_t seed, const std::string& config);

}  // namespace erl2d::python
