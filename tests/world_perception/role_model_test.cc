#include "service/world/perception/role_model.h"

#include <gtest/gtest.h>

#include <random>

namespace ss2d {
namespace {

// A formation player: his position follows the ball.
Vector2D Role7(const Vector2D& ball) { return {-10.0 + 0.5 * ball.x, 5.0 + 0.3 * ball.y}; }
Vector2D Role9(const Vector2D& ball) { return {20.0 + 0.2 * ball.x, -0.4 * std::fabs(ball.y)}; }

TEST(RoleModelTest, LearnsWhereEachPlayerStandsForTheBall) {
  RoleModel::Options options;
  options.min_samples = 100;
  RoleModel roles(options);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> bx(-50.0, 50.0), by(-32.0, 32.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const Vector2D ball(bx(rng), by(rng));
    roles.Add(7, ball, Role7(ball) + Vector2D(noise(rng), noise(rng)));
  }
  // Too few samples yet: no prediction.
  EXPECT_EQ(roles.samples(7), 60);
  EXPECT_FALSE(roles.Predict(7, {0.0, 0.0}).has_value());
  for (int i = 0; i < 540; ++i) {
    const Vector2D ball(bx(rng), by(rng));
    roles.Add(7, ball, Role7(ball) + Vector2D(noise(rng), noise(rng)));
    roles.Add(9, ball, Role9(ball) + Vector2D(noise(rng), noise(rng)));
  }
  for (const Vector2D ball : {Vector2D(0.0, 0.0), Vector2D(40.0, 20.0), Vector2D(-35.0, -25.0)}) {
    const std::optional<Vector2D> p7 = roles.Predict(7, ball);
    const std::optional<Vector2D> p9 = roles.Predict(9, ball);
    ASSERT_TRUE(p7.has_value());
    ASSERT_TRUE(p9.has_value());
    EXPECT_LT(p7->Dist(Role7(ball)), 0.7) << ball.x << " " << ball.y;
    EXPECT_LT(p9->Dist(Role9(ball)), 0.7) << ball.x << " " << ball.y;
  }
  // Nobody else was seen; numbers outside 1..11 are ignored.
  EXPECT_FALSE(roles.Predict(8, {0.0, 0.0}).has_value());
  roles.Add(0, {0.0, 0.0}, {1.0, 1.0});
  roles.Add(12, {0.0, 0.0}, {1.0, 1.0});
  EXPECT_EQ(roles.samples(0), 0);
  EXPECT_EQ(roles.samples(12), 0);
  EXPECT_FALSE(roles.Predict(12, {0.0, 0.0}).has_value());
  roles.Reset();
  EXPECT_FALSE(roles.Predict(7, {0.0, 0.0}).has_value());
  EXPECT_EQ(roles.samples(7), 0);
}

}  // namespace
}  // namespace ss2d
