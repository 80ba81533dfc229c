#include "core/json.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <vector>

#include "core/error.h"

namespace erl2d {
namespace {

// A character iterator that tells its owner how far nlohmann's lexer has read: the reader's
// only way to learn where a value stands (the SAX events carry no position).
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char** furthest) : p_(p), furthest_(furthest) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    *furthest_ = ++p_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char** furthest_;
};

std::string pointer_segment(std::string_view key) {
  std::string out = "/";
  for (const char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Builds the document from nlohmann's SAX events and records each value's line. When an event
// arrives the lexer has read its token's last character, or for a number one character more,
// so the line is that of the character before the last one read (counted incrementally).
class LocatingBuilder {
 public:
  LocatingBuilder(std::string_view text, const char** furthest, JsonDocument& doc)
      : begin_(text.data()), size_(text.size()), counted_(text.data()), furthest_(furthest), doc_(doc) {}

  bool null() { return value(nullptr); }
  bool boolean(bool v) { return value(v); }
  bool number_integer(Json::number_integer_t v) { return value(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(v); }
  bool number_float(Json::number_float_t v, const std::string&) { return value(v); }
  bool string(std::string& v) { return value(std::move(v)); }
  bool binary(Json::binary_t& v) { return value(Json::binary(std::move(v))); }

  bool start_object(std::size_t) {
    open(Json::object());
    return true;
  }
  bool start_array(std::size_t) {
    open(Json::array());
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(std::string& k) {
    const Json& object = *stack_.back();
    if (object.contains(k))
      throw InputError(located(doc_.file, line_now(), fmt::format("key \"{}\" appears twice", k)));
    key_ = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    // e.what() is "[json.exception.KIND.N] parse error at line L, column C: REASON" (or, for a
    // number out of range, "[json.exception.out_of_range.406] REASON"): keep REASON, the line is ours.
    std::string reason = e.what();
    if (reason.rfind("[json.exception.", 0) == 0 && reason.find("] ") != std::string::npos)
      reason = reason.substr(reason.find("] ") + 2);
    if (reason.rfind("parse error", 0) == 0 && reason.find(": ") != std::string::npos)
      reason = reason.substr(reason.find(": ") + 2);
    throw InputError(located(doc_.file, line_at(position), "malformed JSON: " + reason));
  }

 private:
  // The 1-based line of the character at offset `consumed - 1`.
  int line_at(std::size_t consumed) {
    consumed = std::min(consumed, size_);  // nlohmann counts the end of input as a character read
    const char* last = begin_ + (consumed > 0 ? consumed - 1 : 0);
    if (last < counted_) {  // a position before what was counted: count afresh
      counted_ = begin_;
      line_ = 1;
    }
    for (; counted_ < last; ++counted_)
      if (*counted_ == '\n') ++line_;
    return line_;
  }
  int line_now() { return line_at(static_cast<std::size_t>(*furthest_ - begin_)); }

  // Places v in the open container (or as the document) and records its line.
  Json* place(Json&& v) {
    const int line = line_now();
    if (stack_.empty()) {
      doc_.value = std::move(v);
      doc_.lines[""] = line;
      return &doc_.value;
    }
    Json& top = *stack_.back();
    std::string pointer = paths_.back();
    Json* placed;
    if (top.is_array()) {
      pointer += '/';
      pointer += std::to_string(top.size());
      top.push_back(std::move(v));
      placed = &top.back();
    } else {
      pointer += pointer_segment(key_);
      placed = &(top[key_] = std::move(v));
    }
    doc_.lines[pointer] = line;
    last_pointer_ = std::move(pointer);
    return placed;
  }

  template <class T>
  bool value(T&& v) {
    place(Json(std::forward<T>(v)));
    return true;
  }

  void open(Json&& container) {
    const bool top = stack_.empty();
    Json* placed = place(std::move(container));
    paths_.push_back(top ? std::string() : last_pointer_);
    stack_.push_back(placed);
  }

  bool close() {
    stack_.pop_back();
    paths_.pop_back();
    return true;
  }

  const char* begin_;
  std::size_t size_;
  const char* counted_;  // lines are counted up to here
  int line_ = 1;         // the line of *counted_
  const char** furthest_;
  JsonDocument& doc_;
  std::vector<Json*> stack_;          // open containers, innermost last
  std::vector<std::string> paths_;    // their JSON pointers
  std::string key_;                   // the key of the next value in the open object
  std::string last_pointer_;
};

// Writes v in the layout; `depth` is its nesting level (0 = the top).
void write(const Json& v, int depth, const JsonLayout& layout, std::string& out) {
  const bool object = v.is_object(), array = v.is_array();
  if ((!object && !array) || v.empty()) {
    out += v.dump(-1, ' ', false, Json::error_handler_t::replace);
    return;
  }
  bool expand = depth < layout.expanded_levels;
  bool children_compact = false;
  if (!expand && array && layout.object_lists_by_line && depth == layout.expanded_levels) {
    expand = true;
    children_compact = true;
    for (const Json& e : v) expand = expand && e.is_object();
  }
  const char* const open = object ? "{" : "[";
  const char* const close = object ? "}" : "]";
  out += open;
  const std::string inner(static_cast<std::size_t>(2 * (depth + 1)), ' ');
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    out += first ? "" : ",";
    if (expand) {
      out += '\n';
      out += inner;
    } else if (!first) {
      out += ' ';
    }
    first = false;
    if (object) {
      out += Json(it.key()).dump(-1, ' ', false, Json::error_handler_t::replace);
      out += ": ";
    }
    const JsonLayout compact{};
    if (!expand || children_compact) write(*it, 0, compact, out);
    else write(*it, depth + 1, layout, out);
  }
  if (expand) {
    out += '\n';
    out.append(static_cast<std::size_t>(2 * depth), ' ');
  }
  out += close;
}

}  // namespace

int JsonDocument::line(const std::string& pointer) const {
  const auto it = lines.find(pointer);
  return it == lines.end() ? 0 : it->second;
}

std::string JsonDocument::at(const std::string& pointer, const std::string& message) const {
  return located(file, line(pointer), message);
}

JsonDocument parse_json(std::string_view text, const std::string& file) {
  JsonDocument doc;
  doc.file = file;
  const char* furthest = text.data();
  LocatingBuilder builder(text, &furthest, doc);
  Json::sax_parse(CountingIterator(text.data(), &furthest), CountingIterator(text.data() + text.size(), &furthest),
                  &builder);
  return doc;
}

std::string json_text(const Json& v, const JsonLayout& layout) {
  std::string out;
  write(v, 0, layout, out);
  return out;
}

Json json_float(float v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest text that reads back to v
  double d = 0;
  std::from_chars(buf, r.ptr, d);
  return d;
}

}  // namespace erl2d
