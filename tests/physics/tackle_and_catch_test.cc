#include "service/physics/tackle_and_catch.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

class TackleCatchTest : public ::testing::Test {
 protected:
  ServerParam sp_;
  PlayerType type_ = PlayerType{}.Derive(sp_);
};

TEST_F(TackleCatchTest, TackleProbability) {
  const Vector2D o;
  // fail = (1/2)^6.
  EXPECT_NEAR(TackleSuccessProbability(sp_, o, 0.0, Vector2D(1.0, 0)), 1.0 - 0.015625, 1e-12);
  // fail = (1/2)^6 + (0.625/1.25)^6.
  EXPECT_NEAR(TackleSuccessProbability(sp_, o, 0.0, Vector2D(1.0, 0.625)), 1.0 - 0.03125, 1e-12);
  // Foul exponent 10.
  EXPECT_NEAR(TackleSuccessProbability(sp_, o, 0.0, Vector2D(1.0, 0), true), 1.0 - 1.0 / 1024.0,
              1e-12);
  // Behind the body (tackle_back_dist 0) and out of reach.
  EXPECT_EQ(TackleSuccessProbability(sp_, o, 0.0, Vector2D(-0.5, 0)), 0.0);
  EXPECT_EQ(TackleSuccessProbability(sp_, o, 0.0, Vector2D(2.1, 0)), 0.0);
  EXPECT_EQ(TackleSuccessProbability(sp_, o, 0.0, Vector2D(0.5, 1.3)), 0.0);
  // In the body frame.
  EXPECT_NEAR(TackleSuccessProbability(sp_, Vector2D(3, 3), 90.0, Vector2D(3, 4)), 1.0 - 0.015625,
              1e-12);
}

TEST_F(TackleCatchTest, TackleAccel) {
  Vector2D a = TackleAccel(sp_, Vector2D(), 0.0, Vector2D(1.0, 0), 0.0);
  EXPECT_NEAR(a.x, 2.7, 1e-12);
  // dir 90: power 100 * (1 - 0.5); ball 90 deg off the body: * 0.75.
  a = TackleAccel(sp_, Vector2D(), 0.0, Vector2D(0, 1.0), 90.0);
  EXPECT_NEAR(a.x, 0.0, 1e-12);
  EXPECT_NEAR(a.y, 50.0 * 0.027 * 0.75, 1e-12);
}

TEST_F(TackleCatchTest, CatchDefaultType) {
  const Vector2D g;
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 0.0, Vector2D(1.0, 0)), 1.0);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 0.0, Vector2D(1.3, 0)), 0.0);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 0.0, Vector2D(1.0, 0.6)), 0.0);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 0.0, Vector2D(-0.3, 0)), 0.0);
  // Dir is relative to the body and clamped to +-90.
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 90.0, 0.0, Vector2D(0, 1.0)), 1.0);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 120.0, Vector2D(0, 1.0)), 1.0);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, type_, g, 0.0, 120.0, Vector2D(-0.8, 0.6)), 0.0);
  const BestCatch best = BestCatchDirection(sp_, type_, g, 0.0, Vector2D(1.0, 0.6));
  EXPECT_DOUBLE_EQ(best.probability, 1.0);
  EXPECT_NEAR(ReliableCatchDistance(sp_, type_), std::hypot(1.2, 0.5), 1e-12);
}

TEST_F(TackleCatchTest, CatchStretchedType) {
  PlayerType t = type_;
  t.catchable_area_l_stretch = 1.25;  // l_min 0.9, l_max 1.5
  const Vector2D g;
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, t, g, 0.0, 0.0, Vector2D(0.9, 0)), 1.0);
  EXPECT_NEAR(CatchProbability(sp_, t, g, 0.0, 0.0, Vector2D(1.2, 0)), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(CatchProbability(sp_, t, g, 0.0, 0.0, Vector2D(1.51, 0)), 0.0);
  // Aiming so the ball sits at the side edge shortens the forward offset.
  const BestCatch best = BestCatchDirection(sp_, t, g, 0.0, Vector2D(1.2, 0));
  EXPECT_GT(best.probability, 0.65);
  EXPECT_LT(best.probability, 0.7);
  EXPECT_NEAR(ReliableCatchDistance(sp_, t), std::hypot(0.9, 0.5), 1e-12);
  EXPECT_NEAR(MaxCatchDistance(sp_, t), std::hypot(1.5, 0.5), 1e-12);
}

}  // namespace
}  // namespace ss2d
