#pragma once
// Integer options read strictly in base 10. CLI11 2.1 reads "010" as octal 8 and "-1" as
// 2^64-1 for unsigned values; a seed or an episode count must mean what the user typed.
#include <CLI/CLI.hpp>

#include <charconv>
#include <limits>
#include <string>

namespace erl2d::cli {

template <class T>
CLI::Option* add_decimal_option(CLI::App& sub, const std::string& name, T& out, const std::string& help,
                                T lo = std::numeric_limits<T>::min(), T hi = std::numeric_limits<T>::max()) {
  return sub
      .add_option_function<std::string>(
          name,
          [&out, name, lo, hi](const std::string& text) {
            T v{};
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 10);
            const bool leading_zero = text.size() > 1 && text[0] == '0';
            if (ec != std::errc() || end != text.data() + text.size() || leading_zero || v < lo || v > hi)
              throw CLI::ValidationError(name, "'" + text + "' is not a decimal integer in [" + std::to_string(lo) +
                                                   ", " + std::to_string(hi) + "]");
            out = v;
          },
          help)
      ->type_name("INT")
      ->default_str(std::to_string(out));  // shown by --help: the value before parsing
}

}  // namespace erl2d::cli
