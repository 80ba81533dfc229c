#pragma once
// What the rank tests share: average ranks with their tie term, and the Boost.Math policy under
// which a degenerate sample gives NaN (an answer, "undefined") instead of an exception.
#include <boost/math/policies/policy.hpp>
#include <span>
#include <vector>

namespace erl2d::report {

using QuietPolicy =
    boost::math::policies::policy<boost::math::policies::domain_error<boost::math::policies::ignore_error>,
                                  boost::math::policies::overflow_error<boost::math::policies::ignore_error>>;

// Average ranks (1-based) of `values` in their order; `tie_term` gets sum(t^3 - t) over the groups
// of t equal values (0 without ties), the term the normal approximations correct for.
std::vector<double> average_ranks(std::span<const double> values, double& tie_term);

}  // namespace erl2d::report
