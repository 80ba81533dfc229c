#include "exp/seed_list.h"

#include <fmt/format.h>

#include <charconv>
#include <set>

#include "core/error.h"
#include "core/file_io.h"

namespace erl2d::exp {
namespace {

constexpr std::size_t kMaxSeedFileBytes = 1u << 20;  // a million trials' worth of seeds is plenty
constexpr std::size_t kMaxSeeds = 10000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(std::string_view text, const std::string& source) {
  std::vector<std::uint64_t> seeds;
  int line_no = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    std::string_view digits = line;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) digits.remove_prefix(2);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, 16);
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.size() > 16)
      throw InputError(located(source, line_no,
                               fmt::format("'{}' is not a 64-bit hex seed (up to 16 hex digits, optional 0x)", line)));
    if (seeds.size() >= kMaxSeeds)
      throw InputError(located(source, line_no, fmt::format("more than {} seeds, the fixed limit of a seed list; split the list", kMaxSeeds)));
    seeds.push_back(v);
  }
  if (seeds.empty()) throw InputError(source + ": no seeds in the file");
  return seeds;
}

std::vector<std::uint64_t> read_seed_list(const std::string& path) {
  return parse_seed_list(read_file(path, kMaxSeedFileBytes, "seed list", "the limit is fixed; split the list"), path);
}

std::vector<int> parse_trial_set(const std::string& text, int count, const std::string& seeds_source,
                                 const std::string& option) {
  // "--trials '0-99'" on the command line, "trials='0-99'" from Python (option "trials=").
  const std::string given =
      !option.empty() && option.back() == '=' ? fmt::format("{}'{}'", option, text) : fmt::format("{} '{}'", option, text);
  std::set<int> out;
  auto number = [&](std::string_view s) {
    int v = -1;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v < 0)
      throw InputError(fmt::format("{}: '{}' is not a trial index (use e.g. 0-19 or 0,3,5)", given, s));
    if (v >= count)
      throw InputError(fmt::format("{}: trial {} does not exist; {} has {} seeds (trials 0-{})", given, v, seeds_source,
                                   count, count - 1));
    return v;
  };
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const auto dash = item.find('-');
    if (dash == std::string_view::npos) {
      out.insert(number(item));
    } else {
      const int a = number(item.substr(0, dash)), b = number(item.substr(dash + 1));
      if (a > b) throw InputError(fmt::format("{}: range {} is backwards", given, item));
      for (int i = a; i <= b; ++i) out.insert(i);
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return {out.begin(), out.end()};
}

}  // namespace erl2d::exp
