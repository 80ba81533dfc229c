#include "evo/remove_segment.h"

#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "evo/body_sites.h"

namespace erl2d::evo {

namespace {

using morph::Body;
using morph::Morphology;

// Bodies in b's subtree (b included); the names of their hinges go to joints.
int subtree(const Body& b, std::set<std::string>& joints) {
  if (b.joint) joints.insert(b.joint->name);
  int n = 1;
  for (const Body& c : b.children) n += subtree(c, joints);
  return n;
}

std::size_t motors_left(const Morphology& m, const std::set<std::string>& removed_joints) {
  std::size_t n = 0;
  for (const morph::Motor& mo : m.motors)
    if (!removed_joints.contains(mo.joint)) ++n;
  return n;
}

std::optional<MutationResult> try_remove(const Morphology& parent, const BodySite& site) {
  if (site.path.empty()) return std::nullopt;  // the root is the body itself
  std::set<std::string> joints;
  const int bodies = subtree(*site.body, joints);
  const std::size_t left = motors_left(parent, joints);
  if (left == 0) return std::nullopt;  // a body without motors cannot learn anything
  const std::size_t motors = parent.motors.size() - left;

  MutationResult r{parent, fmt::format("remove {} ({} bod{}, {} motor{})", site.body->name, bodies,
                                       bodies == 1 ? "y" : "ies", motors, motors == 1 ? "" : "s")};
  std::vector<std::size_t> up(site.path.begin(), site.path.end() - 1);
  std::vector<Body>& siblings = body_at(r.child, up).children;
  siblings.erase(siblings.begin() + static_cast<std::ptrdiff_t>(site.path.back()));
  std::erase_if(r.child.motors, [&](const morph::Motor& mo) { return joints.contains(mo.joint); });
  return r;
}

}  // namespace

std::optional<MutationResult> remove_body(const Morphology& parent, const std::string& body_name) {
  for (const BodySite& s : body_sites(parent))
    if (s.body->name == body_name) return try_remove(parent, s);
  return std::nullopt;
}

std::optional<MutationResult> remove_segment(const Morphology& parent, Stream& rng) {
  std::vector<BodySite> candidates;
  for (const BodySite& s : body_sites(parent)) {
    if (s.path.empty()) continue;
    std::set<std::string> joints;
    subtree(*s.body, joints);
    if (motors_left(parent, joints) > 0) candidates.push_back(s);
  }
  if (candidates.empty()) return std::nullopt;
  return try_remove(parent, candidates[static_cast<std::size_t>(rng.below(candidates.size()))]);
}

}  // namespace erl2d::evo
