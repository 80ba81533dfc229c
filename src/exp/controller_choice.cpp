#include "exp/controller_choice.h"

#include <cmath>
#include <stdexcept>

namespace erl2d::exp {

int best_controller(std::span<const double> fitness) {
  if (fitness.empty()) throw std::invalid_argument("best_controller: no controller");
  int best = 0;
  for (int k = 1; k < static_cast<int>(fitness.size()); ++k) {
    const double f = fitness[k], b = fitness[best];
    if (std::isnan(f)) continue;                // a failed controller never wins over anything
    if (std::isnan(b) || f > b) best = k;       // strictly higher: ties stay with the lower index
  }
  return best;
}

}  // namespace erl2d::exp
