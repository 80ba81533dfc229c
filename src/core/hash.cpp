#include "core/hash.h"

#include <fmt/format.h>

namespace erl2d {

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

}  // namespace erl2d
