#pragma once
// "Did you mean": the known word nearest a mistyped one, for messages about unknown names
// (subcommands, config keys).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace erl2d {

// Edit distance (insertions, deletions, substitutions) between two short words.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest `word` when it is close enough to be what was meant (an edit distance of
// at most 2, or a third of the word's length for a longer one); the first of equals; none otherwise.
std::optional<std::string> closest_word(std::string_view word, std::span<const std::string> candidates);

}  // namespace erl2d
