#include "sim/terrain.h"

#include <box2d/box2d.h>

namespace erl2d::sim {

void build_terrain(b2World& world, const SimParams& p) {
  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  switch (p.terrain) {
    case Terrain::kFlat: {
      b2EdgeShape edge;
      edge.SetTwoSided(b2Vec2(-p.ground_half_length, 0.0f), b2Vec2(p.ground_half_length, 0.0f));
      b2FixtureDef fixture;
      fixture.shape = &edge;
      fixture.friction = p.ground_friction;
      ground->CreateFixture(&fixture);
      break;
    }
  }
}

}  // namespace erl2d::sim
