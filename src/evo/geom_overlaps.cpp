#include "evo/geom_overlaps.h"

#include <algorithm>

#include "evo/body_sites.h"
#include "evo/segment_geometry.h"

namespace erl2d::evo {

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const morph::Morphology& m) {
  std::vector<Capsule> caps;
  std::vector<std::size_t> owner;  // body index of each geom
  const std::vector<BodySite> sites = body_sites(m);
  for (std::size_t b = 0; b < sites.size(); ++b)
    for (const morph::Geom& g : sites[b].body->geoms) {
      caps.push_back(geom_capsule(g, sites[b].origin, m.degrees));
      owner.push_back(b);
    }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < caps.size(); ++i)
    for (std::size_t j = i + 1; j < caps.size(); ++j)
      if (owner[i] != owner[j] && capsules_overlap(caps[i], caps[j])) out.emplace_back(i, j);
  return out;
}

bool overlaps_anew(const std::vector<std::pair<std::size_t, std::size_t>>& before, const morph::Morphology& child) {
  for (const auto& p : overlapping_pairs(child))
    if (!std::binary_search(before.begin(), before.end(), p)) return true;
  return false;
}

}  // namespace erl2d::evo
