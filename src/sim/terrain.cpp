#include "sim/terrain.h"

#include <box2d/box2d.h>
#include <fmt/format.h>

#include <algorithm>

#include "core/det_math.h"
#include "core/rng.h"

namespace erl2d::sim {
namespace {

// Vertices are computed in double and stored once as float (the chain's and the pictures' values).
struct Profile {
  std::vector<float> x, y;
  void add(double px, double py) {
    x.push_back(static_cast<float>(px));
    y.push_back(static_cast<float>(py));
  }
};

}  // namespace

float Ground::height_at(float px) const {
  if (terrain == Terrain::kFlat || x.empty()) return 0.0f;
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), px) - x.begin());
  if (i == 0) return y.front();
  if (i == x.size()) return y.back();
  const float x0 = x[i - 1], x1 = x[i], y0 = y[i - 1], y1 = y[i];
  return y0 + (y1 - y0) * ((px - x0) / (x1 - x0));  // x1 > x0: upper_bound never picks a riser
}

Ground make_ground(const SimParams& p, std::uint64_t terrain_seed) {
  const double L = p.ground_half_length, s = p.terrain_start, len = p.terrain_length;
  Profile v;
  v.add(-L, 0.0);
  switch (p.terrain) {
    case Terrain::kFlat:
      break;
    case Terrain::kSlope: {
      const double a = static_cast<double>(p.slope_angle) * det::kPi / 180.0;
      const double top = len * (det::sin(a) / det::cos(a));
      v.add(s, 0.0);
      v.add(s + len, top);
      v.add(L, top);
      return Ground{p.terrain, std::move(v.x), std::move(v.y)};
    }
    case Terrain::kSteps: {
      const double h = p.step_height, d = p.step_spacing;
      const int n = static_cast<int>(len / d);
      v.add(s, 0.0);
      for (int k = 1; k <= n; ++k) {
        const double xk = s + k * d;
        v.add(xk, (k - 1) * h);
        v.add(xk, k * h);
      }
      v.add(L, n * h);
      return Ground{p.terrain, std::move(v.x), std::move(v.y)};
    }
    case Terrain::kRough: {
      constexpr int kSub = 2;  // samples per knot interval (every wavelength / 4)
      const double half = 0.5 * p.rough_wavelength, amp = p.rough_amplitude;
      const int knots = std::max(1, static_cast<int>(len / half));  // intervals
      Stream rng(terrain_seed, Purpose::kTerrain);
      double h0 = 0.0;
      v.add(s, 0.0);
      for (int k = 0; k < knots; ++k) {
        const double h1 = amp * (2.0 * rng.uniform_double() - 1.0);
        for (int j = 1; j <= kSub; ++j) {
          const double t = static_cast<double>(j) / kSub, e = t * t * (3.0 - 2.0 * t);
          v.add(s + (k + t) * half, h0 + (h1 - h0) * e);
        }
        h0 = h1;
      }
      v.add(L, h0);
      return Ground{p.terrain, std::move(v.x), std::move(v.y)};
    }
  }
  v.add(L, 0.0);
  return Ground{p.terrain, std::move(v.x), std::move(v.y)};
}

void build_terrain(b2World& world, const SimParams& p, const Ground& g) {
  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  b2FixtureDef fixture;
  fixture.friction = p.ground_friction;
  if (g.terrain == Terrain::kFlat) {  // the thesis' ground, exactly as it was always built
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(-p.ground_half_length, 0.0f), b2Vec2(p.ground_half_length, 0.0f));
    fixture.shape = &edge;
    ground->CreateFixture(&fixture);
    return;
  }
  // A chain collides on the right of each edge looking along it: from +x to -x, so up.
  const std::size_t n = g.x.size();
  std::vector<b2Vec2> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = b2Vec2(g.x[n - 1 - i], g.y[n - 1 - i]);
  const b2Vec2 prev = v[0] + (v[0] - v[1]), next = v[n - 1] + (v[n - 1] - v[n - 2]);
  b2ChainShape chain;
  chain.CreateChain(v.data(), static_cast<int32>(n), prev, next);
  fixture.shape = &chain;
  ground->CreateFixture(&fixture);
}

std::string describe_terrain(const SimParams& p) {
  switch (p.terrain) {
    case Terrain::kFlat:
      return "flat";
    case Terrain::kSlope:
      return fmt::format("slope {} deg from x = {} m over {} m", p.slope_angle, p.terrain_start, p.terrain_length);
    case Terrain::kSteps:
      return fmt::format("steps {} m every {} m from x = {} m over {} m", p.step_height, p.step_spacing, p.terrain_start,
                         p.terrain_length);
    case Terrain::kRough:
      return fmt::format("rough amplitude {} m wavelength {} m from x = {} m over {} m (from the trial seed)",
                         p.rough_amplitude, p.rough_wavelength, p.terrain_start, p.terrain_length);
  }
  return "?";
}

}  // namespace erl2d::sim
