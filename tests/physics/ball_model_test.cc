#include "service/physics/ball_model.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

class BallModelTest : public ::testing::Test {
 protected:
  ServerParam sp_;
  BallModel ball_{sp_};
};

TEST_F(BallModelTest, AccelIsCappedAt2_7) {
  const Vector2D v = ball_.ApplyAccel(Vector2D(0, 0), Vector2D(3.0, 0));
  EXPECT_NEAR(v.x, 2.7, 1e-12);
  EXPECT_NEAR(v.y, 0.0, 1e-12);
}

TEST_F(BallModelTest, SpeedIsCappedOnlyInAcceleratedCycles) {
  const Vector2D capped = ball_.ApplyAccel(Vector2D(2.0, 0), Vector2D(2.0, 0));
  EXPECT_NEAR(capped.x, 3.0, 1e-12);
  // Without acceleration a too-fast ball keeps its speed.
  const Vector2D free = ball_.ApplyAccel(Vector2D(4.0, 0), Vector2D());
  EXPECT_EQ(free, Vector2D(4.0, 0));
  const BallKinematics b = ball_.Step({Vector2D(0, 0), Vector2D(4.0, 0)});
  EXPECT_NEAR(b.pos.x, 4.0, 1e-12);
  EXPECT_NEAR(b.vel.x, 4.0 * 0.94, 1e-12);
}

TEST_F(BallModelTest, StepMovesThenDecays) {
  const BallKinematics b = ball_.Step({Vector2D(1, 2), Vector2D(1, 0)}, Vector2D(0, 0.5));
  EXPECT_NEAR(b.pos.x, 2.0, 1e-12);
  EXPECT_NEAR(b.pos.y, 2.5, 1e-12);
  EXPECT_NEAR(b.vel.x, 0.94, 1e-12);
  EXPECT_NEAR(b.vel.y, 0.47, 1e-12);
}

TEST_F(BallModelTest, FuturePosIsGeometricSum) {
  EXPECT_NEAR(ball_.FuturePos(Vector2D(), Vector2D(1, 0), 1).x, 1.0, 1e-12);
  EXPECT_NEAR(ball_.FuturePos(Vector2D(), Vector2D(1, 0), 2).x, 1.94, 1e-12);
  EXPECT_NEAR(ball_.FuturePos(Vector2D(), Vector2D(1, 0), 3).x, 2.8236, 1e-12);
  EXPECT_NEAR(ball_.FutureVel(Vector2D(1, 0), 2).x, 0.8836, 1e-12);
  // Matches stepping.
  BallKinematics b{Vector2D(3, -1), Vector2D(2.0, 1.0)};
  for (int i = 0; i < 17; ++i) b = ball_.Step(b);
  const Vector2D p = ball_.FuturePos(Vector2D(3, -1), Vector2D(2.0, 1.0), 17);
  EXPECT_NEAR(b.pos.x, p.x, 1e-9);
  EXPECT_NEAR(b.pos.y, p.y, 1e-9);
}

TEST_F(BallModelTest, FullKickTravels45m) {
  EXPECT_NEAR(ball_.MaxTravelDistance(2.7), 45.0, 1e-9);
  EXPECT_NEAR(ball_.TravelDistance(2.7, 10000), 45.0, 1e-9);
  EXPECT_NEAR(ball_.TravelDistance(1.0, 2), 1.94, 1e-12);
}

TEST_F(BallModelTest, FirstSpeedAndCycles) {
  EXPECT_NEAR(ball_.FirstSpeedForDistance(1.94, 2), 1.0, 1e-12);
  EXPECT_EQ(ball_.CyclesToTravel(1.94, 1.0).value(), 2);
  EXPECT_EQ(ball_.CyclesToTravel(1.95, 1.0).value(), 3);
  EXPECT_EQ(ball_.CyclesToTravel(1.0, 1.0).value(), 1);
  EXPECT_EQ(ball_.CyclesToTravel(0.0, 1.0).value(), 0);
  EXPECT_FALSE(ball_.CyclesToTravel(16.7, 1.0).has_value());  // max 16.67
  EXPECT_NEAR(ball_.SpeedAfterTravel(1.94, 1.0).value(), 0.8836, 1e-12);
}

TEST_F(BallModelTest, TravelIsMonotone) {
  for (double speed = 0.1; speed <= 3.0; speed += 0.1) {
    double last = 0.0;
    for (int n = 1; n < 80; ++n) {
      const double d = ball_.TravelDistance(speed, n);
      EXPECT_GT(d, last);
      EXPECT_GE(d, ball_.TravelDistance(speed - 0.05, n));
      last = d;
      // Round trip: the speed for (d, n) is `speed`, and d takes n cycles.
      EXPECT_NEAR(ball_.FirstSpeedForDistance(d, n), speed, 1e-9);
      EXPECT_EQ(ball_.CyclesToTravel(d - 1e-9, speed).value(), n);
    }
  }
}

}  // namespace
}  // namespace ss2d
