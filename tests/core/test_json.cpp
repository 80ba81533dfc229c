#include <catch2/catch.hpp>

#include <limits>

#include "core/error.h"
#include "core/json.h"

using erl2d::Json;
using erl2d::json_text;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string json_error(const std::string& text) {
  try {
    erl2d::parse_json(text, "f.json");
  } catch (const erl2d::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("parse_json keeps key order and the line of every value", "[core][json]") {
  const erl2d::JsonDocument d = erl2d::parse_json("{\"z\": 1,\n \"a\": [true,\n null],\n \"m\": {\"k\": \"v\"\n}}", "f.json");
  CHECK(json_text(d.value) == R"({"z": 1, "a": [true, null], "m": {"k": "v"}})");
  CHECK(d.line("") == 1);
  CHECK(d.line("/z") == 1);
  CHECK(d.line("/a") == 2);
  CHECK(d.line("/a/1") == 3);
  CHECK(d.line("/m/k") == 4);
  CHECK(d.line("/nothing") == 0);
  CHECK(d.at("/a/1", "bad") == "f.json:3: bad");
  CHECK(d.at("/nothing", "bad") == "f.json: bad");
  // A number is followed by the character the lexer reads past it: still the number's line.
  CHECK(erl2d::parse_json("{\"n\": 12\n}", "f.json").line("/n") == 1);
  CHECK(erl2d::parse_json("{\"a~/b\": 1}", "f.json").line("/a~0~1b") == 1);
}

TEST_CASE("parse_json names FILE:LINE for malformed text and repeated keys", "[core][json]") {
  CHECK(json_error("{\"a\": 1,\n\"a\": 2}") == "f.json:2: key \"a\" appears twice");
  CHECK(json_error("{\"a\": {\"b\": 1}, \"c\": {\"b\": 2}}").empty());  // the same key in two objects is fine
  CHECK_THAT(json_error("{\"a\": 1\n\n\"b\": 2}"), StartsWith("f.json:3: malformed JSON: syntax error while parsing object"));
  CHECK_THAT(json_error("{} x"), StartsWith("f.json:1: malformed JSON: ") && Contains("expected end of input"));
  CHECK_THAT(json_error("\n\n{\"a\": 1e999}"), StartsWith("f.json:3: malformed JSON: number overflow"));
  CHECK_THAT(json_error(""), StartsWith("f.json:1: malformed JSON: "));
}

TEST_CASE("json_text lays values out on one line, by key, or with a list of objects by line", "[core][json]") {
  const Json j = {{"a", 1}, {"l", Json::array({Json{{"x", 1}}, Json{{"y", 2}}})}, {"e", Json::array()},
                  {"s", "q\"\n\x01"}};
  CHECK(json_text(j) == R"({"a": 1, "l": [{"x": 1}, {"y": 2}], "e": [], "s": "q\"\n\u0001"})");
  CHECK(json_text(j, {.expanded_levels = 1}) ==
        "{\n  \"a\": 1,\n  \"l\": [{\"x\": 1}, {\"y\": 2}],\n  \"e\": [],\n  \"s\": \"q\\\"\\n\\u0001\"\n}");
  CHECK(json_text(j, {.expanded_levels = 1, .object_lists_by_line = true}) ==
        "{\n  \"a\": 1,\n  \"l\": [\n    {\"x\": 1},\n    {\"y\": 2}\n  ],\n  \"e\": [],\n  \"s\": \"q\\\"\\n\\u0001\"\n}");
  CHECK(json_text(Json("bad \xff utf-8")) == "\"bad \xef\xbf\xbd utf-8\"");  // replaced, not thrown
}

TEST_CASE("json_float prints a float's shortest form and reads back to it", "[core][json]") {
  CHECK(json_text(erl2d::json_float(22.33f)) == "22.33");
  CHECK(json_text(erl2d::json_float(0.1f)) == "0.1");
  CHECK(static_cast<float>(erl2d::json_float(0.1f).get<double>()) == 0.1f);
  CHECK(erl2d::json_float(std::numeric_limits<float>::quiet_NaN()).is_null());
  CHECK(json_text(Json(std::numeric_limits<double>::infinity())) == "null");
}
