#include "service/physics/kick_model.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

class KickModelTest : public ::testing::Test {
 protected:
  ServerParam sp_;
  PlayerType type_ = PlayerType{}.Derive(sp_);
  KickModel kick_{sp_, type_};
  static constexpr double kTouch = 0.385;  // player_size + ball_size
};

TEST_F(KickModelTest, KickRateByDistanceAndDirection) {
  EXPECT_NEAR(kick_.KickRate(Vector2D(), 0.0, Vector2D(kTouch, 0)), 0.027, 1e-12);
  // 90 deg off the body, gap 0.35 = km/2: 0.027 * (1 - 0.125 - 0.125).
  EXPECT_NEAR(kick_.KickRate(Vector2D(), 0.0, Vector2D(0, kTouch + 0.35)), 0.02025, 1e-12);
  // Behind at the edge of the kickable area: 0.027 * 0.5.
  EXPECT_NEAR(kick_.KickRate(Vector2D(), 0.0, Vector2D(-1.085, 0)), 0.0135, 1e-12);
  // The body direction counts, not the global direction.
  EXPECT_NEAR(kick_.KickRate(Vector2D(5, 5), 90.0, Vector2D(5, 5 + kTouch)), 0.027, 1e-12);
  EXPECT_EQ(kick_.KickRate(Vector2D(), 0.0, Vector2D(1.09, 0)), 0.0);
  EXPECT_TRUE(kick_.Kickable(Vector2D(), Vector2D(1.085, 0)));
  EXPECT_FALSE(kick_.Kickable(Vector2D(), Vector2D(1.0851, 0)));
}

TEST_F(KickModelTest, KickAccelAndVelocity) {
  KickGeometry g{Vector2D(), 0.0, Vector2D(kTouch, 0), Vector2D()};
  Vector2D a = kick_.KickAccel(g, {100.0, 0.0});
  EXPECT_NEAR(a.x, 2.7, 1e-12);
  a = kick_.KickAccel(g, {50.0, 90.0});
  EXPECT_NEAR(a.x, 0.0, 1e-12);
  EXPECT_NEAR(a.y, 1.35, 1e-12);
  a = kick_.KickAccel(g, {-50.0, 0.0});  // negative power kicks backwards
  EXPECT_NEAR(a.x, -1.35, 1e-12);
  // Velocity after the kick: speed cap 3.0.
  g.ball_vel = Vector2D(1.0, 0.0);
  EXPECT_NEAR(kick_.BallVelAfterKick(g, {100.0, 0.0}).x, 3.0, 1e-12);
  // Not kickable: nothing happens.
  g.ball_pos = Vector2D(2.0, 0);
  EXPECT_EQ(kick_.BallVelAfterKick(g, {100.0, 0.0}), Vector2D(1.0, 0.0));
}

TEST_F(KickModelTest, MaxKickNoise) {
  KickGeometry g{Vector2D(), 0.0, Vector2D(kTouch, 0), Vector2D()};
  // kick_rand * 1 * (0.5 + 0.5).
  EXPECT_NEAR(kick_.MaxKickNoise(g, {100.0, 0.0}), 0.1, 1e-12);
  g.ball_vel = Vector2D(2.82, 0);    // speed_rate = 0.5 + 0.5 * 2.82 / 2.82
  g.ball_pos = Vector2D(-1.085, 0);  // pos_rate = 0.5 + 0.25 * 2
  EXPECT_NEAR(kick_.MaxKickNoise(g, {50.0, 0.0}), 0.1 * 0.5 * 2.0, 1e-12);
}

TEST_F(KickModelTest, KickForVelocity) {
  KickGeometry g{Vector2D(), 90.0, Vector2D(0, kTouch), Vector2D()};
  std::optional<KickCommand> k = kick_.KickForVelocity(g, Vector2D(1.0, 0.0));
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->power, 1.0 / 0.027, 1e-9);
  EXPECT_NEAR(k->dir, -90.0, 1e-9);
  const Vector2D v = kick_.BallVelAfterKick(g, *k);
  EXPECT_NEAR(v.x, 1.0, 1e-9);
  EXPECT_NEAR(v.y, 0.0, 1e-9);
  EXPECT_FALSE(kick_.KickForVelocity(g, Vector2D(2.8, 0.0)).has_value());  // > 2.7 accel
  g.ball_vel = Vector2D(1.0, 0.0);
  EXPECT_FALSE(kick_.KickForVelocity(g, Vector2D(3.2, 0.0)).has_value());  // > speed max
}

TEST_F(KickModelTest, BestOneKick) {
  KickGeometry g{Vector2D(), 0.0, Vector2D(kTouch, 0), Vector2D()};
  OneKickResult r = kick_.BestOneKick(g, 30.0);
  ASSERT_TRUE(r.possible);
  EXPECT_NEAR(r.speed, 2.7, 1e-12);
  EXPECT_NEAR(r.command.power, 100.0, 1e-9);
  EXPECT_NEAR(r.command.dir, 30.0, 1e-9);
  // A moving ball along the direction: 1 + 2.7 capped at 3.0.
  g.ball_vel = Vector2D(1.0, 0);
  r = kick_.BestOneKick(g, 0.0);
  EXPECT_NEAR(r.speed, 3.0, 1e-12);
  EXPECT_NEAR(r.command.power, 2.0 / 0.027, 1e-9);
  // Sideways ball velocity 2: s = sqrt(2.7^2 - 2^2).
  g.ball_vel = Vector2D(0, 2.0);
  r = kick_.BestOneKick(g, 0.0);
  EXPECT_NEAR(r.speed, std::sqrt(2.7 * 2.7 - 4.0), 1e-12);
  const Vector2D v = kick_.BallVelAfterKick(g, r.command);
  EXPECT_NEAR(v.x, r.speed, 1e-9);
  EXPECT_NEAR(v.y, 0.0, 1e-9);
  // Sideways 2.8 > 2.7: impossible.
  g.ball_vel = Vector2D(0, 2.8);
  EXPECT_FALSE(kick_.BestOneKick(g, 0.0).possible);
}

}  // namespace
}  // namespace ss2d
