#pragma once
// The thesis' Figure 2.3: per method the mean over trials of the best agent's value per
// generation (solid), mean ± 1 sample std (dotted edges of a light band). Drawing code on
// draw::Canvas (report/figure.h): SVG here, PNG and PDF through raster.
#include <string>

#include "report/aggregate.h"
#include "report/figure.h"

namespace erl2d::report {

enum class Quantity {
  kLastReturn,  // the best agent's last-episode cumulative reward (Figure 2.3 itself)
  kFitness,     // the best agent's fitness, final torso x in metres (its companion figure)
};

// The figure (report_return or report_fitness); it keeps a copy of what it draws.
Figure curve_figure(const Summary& summary, Quantity quantity);

// Pure drawing: the same summary gives the same bytes (fixed-precision fmt formatting).
std::string curve_svg(const Summary& summary, Quantity quantity);

}  // namespace erl2d::report
