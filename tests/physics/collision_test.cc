#include "service/physics/collision.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

CollisionObject Player(double x, double y, double vx = 0.0) {
  CollisionObject o;
  o.pos = Vector2D(x, y);
  o.vel = Vector2D(vx, 0.0);
  o.size = 0.3;
  return o;
}

CollisionObject Ball(double x, double y, double vx = 0.0) {
  CollisionObject o = Player(x, y, vx);
  o.size = 0.085;
  o.is_ball = true;
  return o;
}

TEST(CollisionTest, PlayersArePushedApartSymmetrically) {
  std::vector<CollisionObject> objs = {Player(0, 0, 1.0), Player(0.4, 0, -0.5)};
  EXPECT_TRUE(ResolveCollisions(objs, true));
  EXPECT_NEAR(objs[0].pos.x, -0.1, 1e-9);
  EXPECT_NEAR(objs[1].pos.x, 0.5, 1e-9);
  EXPECT_NEAR(objs[0].vel.x, -0.1, 1e-12);
  EXPECT_NEAR(objs[1].vel.x, 0.05, 1e-12);
  EXPECT_TRUE(objs[0].collided && objs[1].collided);
}

TEST(CollisionTest, BallAndPlayerInPlayOn) {
  std::vector<CollisionObject> objs = {Ball(0.2, 0, 2.0), Player(0, 0)};
  EXPECT_TRUE(ResolveCollisions(objs, true));
  EXPECT_NEAR(objs[0].pos.x, 0.1 + 0.1925, 1e-9);
  EXPECT_NEAR(objs[1].pos.x, 0.1 - 0.1925, 1e-9);
  EXPECT_NEAR(objs[0].vel.x, -0.2, 1e-12);
}

TEST(CollisionTest, OutsidePlayOnOnlyThePlayerMoves) {
  std::vector<CollisionObject> objs = {Ball(0, 0), Player(-0.02, 0.01, 0.2)};
  EXPECT_TRUE(ResolveCollisions(objs, false));
  EXPECT_NEAR(objs[0].pos.x, 0.0, 1e-12);
  EXPECT_NEAR(objs[1].pos.Length(), 0.385, 1e-9);
  EXPECT_NEAR(objs[1].pos.Angle(), Vector2D(-0.02, 0.01).Angle(), 1e-9);
  EXPECT_NEAR(objs[1].vel.x, -0.02, 1e-12);
}

TEST(CollisionTest, NoOverlapNoChange) {
  std::vector<CollisionObject> objs = {Ball(1.0, 0, 1.0), Player(0, 0, 0.5)};
  EXPECT_FALSE(ResolveCollisions(objs, true));
  EXPECT_EQ(objs[0].pos, Vector2D(1.0, 0));
  EXPECT_EQ(objs[0].vel, Vector2D(1.0, 0));
  EXPECT_FALSE(objs[1].collided);
}

TEST(CollisionTest, ChainResolves) {
  std::vector<CollisionObject> objs = {Player(0, 0), Player(0.5, 0), Player(1.0, 0.05),
                                       Ball(0.25, 0.1)};
  ResolveCollisions(objs, true);
  for (size_t i = 0; i < objs.size(); ++i) {
    for (size_t j = i + 1; j < objs.size(); ++j) {
      EXPECT_GE(objs[i].pos.Dist(objs[j].pos), objs[i].size + objs[j].size - 0.05) << i << "-" << j;
    }
  }
}

}  // namespace
}  // namespace ss2d
