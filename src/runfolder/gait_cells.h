#pragma once
// The gait measures of one episode as results files hold them (episodes.csv, and the last
// episode's in generations.csv; env/gait_meter.h computes them, docs/experiments.md defines
// them). Rows of files and snapshots written before erl2d measured gaits read as NaN and -1:
// not measured.
#include <limits>

#include "runfolder/column.h"

namespace erl2d::runfolder {

struct Gait {
  double torso_height = std::numeric_limits<double>::quiet_NaN();   // mean torso height above the ground, m
  double torso_contact = std::numeric_limits<double>::quiet_NaN();  // fraction of steps the torso touches the ground
  double upright = std::numeric_limits<double>::quiet_NaN();        // fraction of steps the torso is upright
  int falls = -1;                                                   // upright -> not upright, count
  int terminations = -1;                                            // episodes the health rule ended, count
};

// The gait columns, in file order, each added in row version `since`.
template <class G, class Visit>
void visit_gait_columns(G& g, int since, Visit&& v) {
  v(Column{.name = "torso_height", .since = since}, g.torso_height);
  v(Column{.name = "torso_contact", .since = since}, g.torso_contact);
  v(Column{.name = "upright", .since = since}, g.upright);
  v(Column{.name = "falls", .min = -1, .since = since}, g.falls);
  v(Column{.name = "terminations", .min = -1, .since = since}, g.terminations);
}

}  // namespace erl2d::runfolder
