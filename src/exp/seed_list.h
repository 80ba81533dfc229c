#pragma once
// Trial seeds: a text file with one 64-bit seed per line in hex (16 digits, optional 0x),
// '#' starts a comment, blank lines are skipped. Trial k uses the k-th seed (0-based).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace erl2d::exp {

std::vector<std::uint64_t> read_seed_list(const std::string& path);
std::vector<std::uint64_t> parse_seed_list(std::string_view text, const std::string& source);

// Parses "--trials" text: "3", "0-19", "0,2,5-7"; every index must be < count.
// `option` names the setting in messages: "--trials" (the command line) or "trials=" (Python).
std::vector<int> parse_trial_set(const std::string& text, int count, const std::string& seeds_source,
                                 const std::string& option = "--trials");

}  // namespace erl2d::exp
