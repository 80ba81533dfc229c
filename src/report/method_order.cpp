#include "report/method_order.h"

namespace erl2d::report {
namespace {
int rank(const std::string& m) { return m == "erl" ? 0 : m == "rl-only" ? 1 : 2; }
}  // namespace

bool method_before(const std::string& a, const std::string& b) {
  if (rank(a) != rank(b)) return rank(a) < rank(b);
  return a < b;
}

}  // namespace erl2d::report
