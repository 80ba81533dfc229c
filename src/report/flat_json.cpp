#include "report/flat_json.h"

#include <fmt/format.h>

#include "core/error.h"

namespace erl2d::report {
namespace {

// A cursor over the text that knows its line, so every error can say FILE:LINE.
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file) : t_(text), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(located(file_, line_, what)); }
  bool at_end() const { return i_ >= t_.size(); }
  char peek() const { return at_end() ? '\0' : t_[i_]; }
  int line() const { return line_; }
  char next() {
    if (at_end()) fail("unexpected end of file");
    const char c = t_[i_++];
    if (c == '\n') ++line_;
    return c;
  }
  void skip_space() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) next();
  }
  void expect(char c, const std::string& where) {
    skip_space();
    if (peek() != c) fail(fmt::format("expected '{}' {}, found {}", c, where, describe()));
    next();
  }
  std::string describe() const { return at_end() ? "end of file" : fmt::format("'{}'", peek()); }

  // A JSON string after its opening quote; escapes decoded (\u to UTF-8).
  std::string string_body() {
    std::string out;
    for (;;) {
      const char c = next();
      if (c == '"') return out;
      if (c == '\n') fail("line break inside a string");
      if (static_cast<unsigned char>(c) < 0x20) fail("control character inside a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = next();
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u':
          append_utf8(out, hex4());
          break;
        default:
          fail(fmt::format("unknown escape '\\{}' in a string", e));
      }
    }
  }

  // A value that is not a string: number, true, false, null, or a nested object/array.
  JsonValue bare_value() {
    JsonValue v;
    v.line = line_;
    const char c = peek();
    if (c == '{' || c == '[') {
      v.kind = JsonValue::Kind::kNested;
      v.text = nested();
      return v;
    }
    const std::size_t begin = i_;
    while (!at_end() && peek() != ',' && peek() != '}' && peek() != ' ' && peek() != '\t' && peek() != '\n' &&
           peek() != '\r')
      next();
    v.text = std::string(t_.substr(begin, i_ - begin));
    if (v.text == "true" || v.text == "false") {
      v.kind = JsonValue::Kind::kBool;
    } else if (v.text == "null") {
      v.kind = JsonValue::Kind::kNull;
    } else if (is_json_number(v.text)) {
      v.kind = JsonValue::Kind::kNumber;
    } else {
      throw InputError(located(file_, v.line, fmt::format("'{}' is not a JSON value", v.text)));
    }
    return v;
  }

 private:
  unsigned hex4() {
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = next();
      v <<= 4;
      if (h >= '0' && h <= '9')
        v |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f')
        v |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        v |= static_cast<unsigned>(h - 'A' + 10);
      else
        fail("bad \\u escape (expected 4 hex digits)");
    }
    return v;
  }
  // Surrogate pairs are not joined: manifests hold ASCII, so a lone code unit is encoded as is.
  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  // -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  static bool is_json_number(std::string_view s) {
    std::size_t k = 0;
    auto digits = [&] {
      const std::size_t b = k;
      while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
      return k > b;
    };
    if (k < s.size() && s[k] == '-') ++k;
    if (k < s.size() && s[k] == '0')
      ++k;
    else if (!digits())
      return false;
    if (k < s.size() && s[k] == '.') {
      ++k;
      if (!digits()) return false;
    }
    if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
      ++k;
      if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
      if (!digits()) return false;
    }
    return k == s.size();
  }
  // The raw text of a nested object or array, brackets balanced, strings respected.
  std::string nested() {
    const std::size_t begin = i_;
    int depth = 0;
    do {
      const char c = next();
      if (c == '"')
        string_body();
      else if (c == '{' || c == '[')
        ++depth;
      else if (c == '}' || c == ']')
        --depth;
    } while (depth > 0);
    return std::string(t_.substr(begin, i_ - begin));
  }

  std::string_view t_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

std::map<std::string, JsonValue> parse_flat_json(std::string_view text, const std::string& file) {
  Scanner s(text, file);
  std::map<std::string, JsonValue> out;
  s.expect('{', "at the start (a manifest is one JSON object)");
  s.skip_space();
  if (s.peek() == '}') {
    s.next();
  } else {
    for (;;) {
      s.expect('"', "before a key");
      const int key_line = s.line();
      std::string key = s.string_body();
      s.expect(':', fmt::format("after key \"{}\"", key));
      s.skip_space();
      JsonValue v;
      if (s.peek() == '"') {
        v.line = s.line();
        s.next();
        v.kind = JsonValue::Kind::kString;
        v.text = s.string_body();
      } else {
        v = s.bare_value();
      }
      if (out.count(key)) throw InputError(located(file, key_line, fmt::format("key \"{}\" appears twice", key)));
      out.emplace(std::move(key), std::move(v));
      s.skip_space();
      if (s.peek() == ',') {
        s.next();
        continue;
      }
      s.expect('}', "or ',' after a value");
      break;
    }
  }
  s.skip_space();
  if (!s.at_end()) s.fail(fmt::format("unexpected {} after the object", s.describe()));
  return out;
}

}  // namespace erl2d::report
