#pragma once
// erl2d.train's native part: PPO episodes on one body, as `erl2d train --json` computes them.
#include <cstdint>
#include <string>

namespace erl2d::python {

// `erl2d train MORPH --episodes N --seed S --json [--config FILE]`'s JSON text. Ctrl-C between
// episodes raises KeyboardInterrupt.
std::string train_json(const std::string& morph, int episodes, std::uint64_t seed, const std::string& config);

}  // namespace erl2d::python
