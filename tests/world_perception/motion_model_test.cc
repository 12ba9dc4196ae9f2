#include "service/world/perception/motion_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace ss2d {
namespace {

// A player's run: 0.6 m a cycle toward where the ball is now, plus a fifth
// of the ball's own displacement since he was seen.
Vector2D TrueRun(const MotionModel::Sighting& from, const Vector2D& ball_now, int cycles) {
  const Vector2D to_ball = ball_now - from.pos;
  const double dist = to_ball.Length();
  const double run = std::min(dist, 0.6 * cycles);
  return from.pos + to_ball * (run / dist) + (ball_now - from.ball) * 0.2;
}

TEST(MotionModelTest, LearnsWhereAnUnseenPlayerRuns) {
  MotionModel::Options options;
  options.min_samples = 200;
  MotionModel model(options);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-50.0, 50.0), y(-32.0, 32.0), step(-6.0, 6.0);
  std::uniform_int_distribution<int> count(2, 10);
  std::normal_distribution<double> noise(0.0, 0.3);
  auto sample = [&](MotionModel::Sighting* from, Vector2D* ball_now, int* cycles) {
    from->pos = {x(rng), y(rng)};
    // Far from the ball (beyond Options::near_ball) so the run is straight.
    from->ball = from->pos + Vector2D::Polar(20.0 + 10.0 * std::fabs(noise(rng)), x(rng) * 7.2);
    *ball_now = from->ball + Vector2D(step(rng), step(rng));
    *cycles = count(rng);
  };
  MotionModel::Sighting from;
  Vector2D ball_now;
  int cycles = 0;
  for (int i = 0; i < 150; ++i) {
    sample(&from, &ball_now, &cycles);
    model.Add(0, from, ball_now, cycles,
              TrueRun(from, ball_now, cycles) + Vector2D(noise(rng), noise(rng)));
  }
  // Too few samples yet: no prediction.
  EXPECT_EQ(model.samples(), 150);
  EXPECT_FALSE(model.Predict(0, from, ball_now, 5).has_value());
  for (int i = 0; i < 1850; ++i) {
    sample(&from, &ball_now, &cycles);
    model.Add(0, from, ball_now, cycles,
              TrueRun(from, ball_now, cycles) + Vector2D(noise(rng), noise(rng)));
  }
  // A count of 0 is no re-sighting: ignored.
  model.Add(0, from, ball_now, 0, {0.0, 0.0});
  EXPECT_EQ(model.samples(), 2000);
  double fit_err = 0.0, still_err = 0.0;
  for (int i = 0; i < 200; ++i) {
    sample(&from, &ball_now, &cycles);
    const std::optional<Vector2D> p = model.Predict(0, from, ball_now, cycles);
    ASSERT_TRUE(p.has_value());
    const Vector2D truth = TrueRun(from, ball_now, cycles);
    fit_err += p->Dist(truth) / 200.0;
    still_err += from.pos.Dist(truth) / 200.0;
  }
  // The runs are 1.2-6 m (plus the ball's share): standing still is that far
  // off, the fit within half a metre.
  EXPECT_GT(still_err, 3.0);
  EXPECT_LT(fit_err, 0.5);
  model.Reset();
  EXPECT_EQ(model.samples(), 0);
  EXPECT_FALSE(model.Predict(0, from, ball_now, 5).has_value());
}

// Options::per_player: a back who closes at 0.3 m a cycle and a forward at
// 0.9 get their own fits; the team's fit is between the two, and serves a
// number with too few samples of his own.
TEST(MotionModelTest, EachPlayerRunsByHisOwnFitOnceItIsReady) {
  MotionModel::Options options;
  options.min_samples = 100;
  MotionModel model(options);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-30.0, 30.0), y(-20.0, 20.0);
  std::uniform_int_distribution<int> count(2, 10);
  auto run = [](const MotionModel::Sighting& from, const Vector2D& ball, int cycles, double speed) {
    return from.pos + (ball - from.pos).WithLength(speed * cycles);
  };
  auto sample = [&](MotionModel::Sighting* from, Vector2D* ball, int* cycles) {
    from->pos = {x(rng), y(rng)};
    *ball = from->pos + Vector2D::Polar(30.0, x(rng) * 12.0);
    from->ball = *ball;
    *cycles = count(rng);
  };
  MotionModel::Sighting from;
  Vector2D ball;
  int cycles = 0;
  for (int i = 0; i < 400; ++i) {
    sample(&from, &ball, &cycles);
    model.Add(2, from, ball, cycles, run(from, ball, cycles, 0.3));
    sample(&from, &ball, &cycles);
    model.Add(9, from, ball, cycles, run(from, ball, cycles, 0.9));
  }
  for (int i = 0; i < 50; ++i) {
    sample(&from, &ball, &cycles);
    model.Add(7, from, ball, cycles, run(from, ball, cycles, 0.6));
  }
  EXPECT_EQ(model.samples(), 850);
  EXPECT_EQ(model.samples(2), 400);
  EXPECT_EQ(model.samples(7), 50);
  EXPECT_EQ(model.samples(12), 0);
  sample(&from, &ball, &cycles);
  const std::optional<Vector2D> back = model.Predict(2, from, ball, 8);
  const std::optional<Vector2D> forward = model.Predict(9, from, ball, 8);
  const std::optional<Vector2D> seven = model.Predict(7, from, ball, 8);
  ASSERT_TRUE(back && forward && seven);
  EXPECT_LT(back->Dist(run(from, ball, 8, 0.3)), 0.3);
  EXPECT_LT(forward->Dist(run(from, ball, 8, 0.9)), 0.3);
  // #7 by the team's fit: between the back's run and the forward's.
  const double seven_run = seven->Dist(from.pos);
  EXPECT_GT(seven_run, 0.3 * 8 + 1.0);
  EXPECT_LT(seven_run, 0.9 * 8 - 1.0);
  EXPECT_EQ(*model.Predict(0, from, ball, 8), *seven);
  // Without per_player, everyone runs by the team's fit.
  options.per_player = false;
  MotionModel team(options);
  for (int i = 0; i < 400; ++i) {
    sample(&from, &ball, &cycles);
    team.Add(2, from, ball, cycles, run(from, ball, cycles, 0.3));
    sample(&from, &ball, &cycles);
    team.Add(9, from, ball, cycles, run(from, ball, cycles, 0.9));
  }
  EXPECT_EQ(team.samples(2), 0);
  sample(&from, &ball, &cycles);
  EXPECT_EQ(*team.Predict(2, from, ball, 8), *team.Predict(9, from, ball, 8));
}

}  // namespace
}  // namespace ss2d
