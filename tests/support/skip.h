#pragma once
// Catch2 v2 has no SKIP: say why loudly and leave the test case (it then counts as passed).
#include <catch2/catch.hpp>

#define ERL2D_SKIP(reason)          \
  do {                              \
    WARN("SKIPPED: " << reason);    \
    return;                         \
  } while (0)
