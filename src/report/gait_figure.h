#pragma once
// report_gait: the best agent's gait per generation, per group with gait measures
// (gait_summary.h): its mean torso height (upper plot, axis from the data) and its upright
// fraction (lower plot, axis 0 to 1), each the mean over trials (solid) and mean ± 1 sample std
// (dotted edges of a light band), in the colours of the other figures. Drawing code on
// draw::Canvas (report/figure.h): SVG, PNG and PDF from the same code. 900 x 900 px.
#include "report/figure.h"
#include "report/gait_summary.h"

namespace erl2d::report {

// The figure; it keeps a copy of what it draws. Only for a summary with a measured group.
Figure gait_figure(const GaitSummary& gait);

}  // namespace erl2d::report
