// Box2D's own sinf/cosf calls (inside libbox2d.so) arrive at erl2d's deterministic versions.
#include <catch2/catch.hpp>
#include <box2d/box2d.h>
#include <sleef.h>

#include "core/libm_interpose.h"

TEST_CASE("libbox2d's libm imports are routed to the deterministic functions", "[sim][libm]") {
  erl2d::det::ensure_libm_interposed();
  b2World world(b2Vec2(0.0f, -9.81f));
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  b2Body* body = world.CreateBody(&bd);
  const std::uint64_t before = erl2d::det::routed_libm_calls();
  const float angle = 0.7318f;
  body->SetTransform(b2Vec2(1.0f, 2.0f), angle);  // b2Rot::Set inside libbox2d calls sinf/cosf
  const std::uint64_t after = erl2d::det::routed_libm_calls();
  INFO("routed calls during SetTransform: " << (after - before));
  CHECK(after > before);
  const b2Rot& q = body->GetTransform().q;
  // GCC fuses b2Rot::Set's sinf and cosf into one sincosf call inside libbox2d.
  const Sleef_float_2 sc = Sleef_cinz_sincosf1_u10purec(angle);
  CHECK(q.s == sc.x);
  CHECK(q.c == sc.y);
  body->SetAngularVelocity(3.0f);
  const std::uint64_t before_step = erl2d::det::routed_libm_calls();
  world.Step(1.0f / 60.0f, 8, 3);
  CHECK(erl2d::det::routed_libm_calls() > before_step);
}
