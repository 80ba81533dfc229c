#pragma once
// The order methods appear in tables and legends: the thesis' two first, then the rest.
#include <string>

namespace erl2d::report {

// True when `a` comes before `b`: "erl", then "rl-only", then others byte-wise alphabetically.
bool method_before(const std::string& a, const std::string& b);

}  // namespace erl2d::report
