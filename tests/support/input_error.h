#pragma once
// The message of the erl2d::InputError a call throws, for tests of bad input.
#include <string>

#include "core/error.h"

namespace erl2d::test {

// What f throws as an InputError ("" when it throws none; other exceptions propagate).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace erl2d::test
