#pragma once
// erl2d.train's native part: PPO episodes on one body, as `erl2d train --json` computes them.
#include <cstdint>
#include <string>

namespace erl2d::python {

// `erl2d train MORPH --episodes N --seed S --json [--config FILE]`'s JSON text. Ctrl-C between
// episodes raises KeyboardInterrupt.
// out_dir non-empty: also train.csv and policy.bin there, as erl2d train --out (cli/train_output.h).
std::string train_json(const std::string& morph, int episodes, std::uint64_t seed, const std::string& config,
                       const std::string& out_dir);

}  // namespace erl2d::python
