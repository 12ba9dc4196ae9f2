#include "service/physics/kick_planner.h"

#include <gtest/gtest.h>

#include <random>

namespace ss2d {
namespace {

class KickPlannerTest : public ::testing::Test {
 protected:
  // Replays `plan` through the models; checks every intermediate ball
  // position is held (kickable, clear of the body and the opponents) and
  // returns the ball velocity right after the last kick.
  Vector2D Simulate(const KickPlanRequest& req, const KickPlan& plan) {
    const KickModel kick(sp_, type_);
    const PlayerModel body(sp_, type_);
    BodyKinematics self = req.self;
    BallKinematics ball = req.ball;
    Vector2D vel;
    for (size_t i = 0; i < plan.kicks.size(); ++i) {
      const KickGeometry g{self.pos, self.body, ball.pos, ball.vel};
      EXPECT_TRUE(kick.Kickable(self.pos, ball.pos)) << "kick " << i;
      EXPECT_LE(std::fabs(plan.kicks[i].power), 100.0 + 1e-9);
      EXPECT_LE(std::fabs(plan.kicks[i].dir), 180.0 + 1e-9);
      vel = kick.BallVelAfterKick(g, plan.kicks[i]);
      ball = kick.ball().Step(ball, kick.KickAccel(g, plan.kicks[i]));
      self = body.Step(self);
      if (i + 1 < plan.kicks.size()) {
        EXPECT_NEAR(ball.pos.x, plan.ball_path[i].x, 1e-9);
        EXPECT_NEAR(ball.pos.y, plan.ball_path[i].y, 1e-9);
        const double d = self.pos.Dist(ball.pos);
        EXPECT_LT(d, type_.kickable_area) << "ball lost after kick " << i;
        EXPECT_GT(d, type_.player_size + sp_.ball_size) << "ball hits the body after kick " << i;
        for (const Vector2D& o : req.opponents) EXPECT_GT(o.Dist(ball.pos), 1.3);
      }
    }
    return vel;
  }

  ServerParam sp_;
  PlayerType type_ = PlayerType{}.Derive(sp_);
  KickPlanner planner_{sp_, type_};
};

TEST_F(KickPlannerTest, OneKickWhenPossible) {
  KickPlanRequest req;
  req.self = {Vector2D(0, 0), Vector2D(), 0.0};
  req.ball = {Vector2D(0.5, 0.0), Vector2D()};
  req.target_vel = Vector2D(2.0, 0.5);
  const KickPlan plan = planner_.Plan(req);
  ASSERT_TRUE(plan.reachable);
  ASSERT_EQ(plan.kicks.size(), 1u);
  const Vector2D v = Simulate(req, plan);
  EXPECT_NEAR(v.x, 2.0, 1e-9);
  EXPECT_NEAR(v.y, 0.5, 1e-9);
}

TEST_F(KickPlannerTest, FullSpeedNeedsSeveralKicks) {
  KickPlanRequest req;
  req.self = {Vector2D(0, 0), Vector2D(), 0.0};
  req.ball = {Vector2D(0.5, 0.0), Vector2D()};
  req.target_vel = Vector2D(3.0, 0.0);  // one kick gives at most ~2.6 here
  const KickPlan plan = planner_.Plan(req);
  ASSERT_TRUE(plan.reachable);
  EXPECT_GE(plan.kicks.size(), 2u);
  const Vector2D v = Simulate(req, plan);
  EXPECT_NEAR((v - req.target_vel).Length(), plan.error, 1e-9);
  EXPECT_LE(plan.error, 0.01);
}

TEST_F(KickPlannerTest, KickBehindTheBody) {
  KickPlanRequest req;
  req.self = {Vector2D(10, 5), Vector2D(0.2, 0.1), 45.0};
  req.ball = {Vector2D(10.6, 5.5), Vector2D(0.1, 0.0)};
  req.target_vel = Vector2D::Polar(2.5, -135.0);
  const KickPlan plan = planner_.Plan(req);
  ASSERT_TRUE(plan.reachable);
  Simulate(req, plan);
}

TEST_F(KickPlannerTest, ReportsImpossible) {
  KickPlanRequest req;
  req.self = {Vector2D(0, 0), Vector2D(), 0.0};
  req.ball = {Vector2D(0.5, 0.0), Vector2D()};
  req.target_vel = Vector2D(3.5, 0.0);  // above ball_speed_max
  KickPlan plan = planner_.Plan(req);
  EXPECT_FALSE(plan.reachable);
  EXPECT_GT(plan.error, 0.4);
  req.ball.pos = Vector2D(2.0, 0.0);  // not kickable
  req.target_vel = Vector2D(1.0, 0.0);
  plan = planner_.Plan(req);
  EXPECT_FALSE(plan.reachable);
  EXPECT_TRUE(plan.kicks.empty());
}

TEST_F(KickPlannerTest, KeepsAwayFromOpponents) {
  KickPlanRequest req;
  req.self = {Vector2D(0, 0), Vector2D(), 0.0};
  req.ball = {Vector2D(0.5, 0.0), Vector2D()};
  req.target_vel = Vector2D(-2.8, 0.0);
  const KickPlan free_plan = planner_.Plan(req);
  ASSERT_TRUE(free_plan.reachable);
  ASSERT_GE(free_plan.ball_path.size(), 1u);
  // Put an opponent on the first intermediate point of the free plan.
  req.opponents = {free_plan.ball_path[0] * 2.0};
  const KickPlan plan = planner_.Plan(req);
  ASSERT_TRUE(plan.reachable);
  Simulate(req, plan);
}

TEST_F(KickPlannerTest, RandomPlansReachTargetOrReportImpossible) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reachable = 0;
  for (int i = 0; i < 200; ++i) {
    KickPlanRequest req;
    req.self = {Vector2D(u(rng) * 40, u(rng) * 30), Vector2D(u(rng), u(rng)) * 0.3, u(rng) * 180};
    const double r = 0.45 + 0.6 * (u(rng) + 1.0) / 2.0;
    req.ball = {req.self.pos + Vector2D::Polar(r, u(rng) * 180), Vector2D(u(rng), u(rng)) * 0.5};
    req.target_vel = Vector2D::Polar(0.5 + 2.5 * (u(rng) + 1.0) / 2.0, u(rng) * 180);
    const KickPlan plan = planner_.Plan(req);
    ASSERT_FALSE(plan.kicks.empty());
    ASSERT_LE(plan.kicks.size(), 3u);
    const Vector2D v = Simulate(req, plan);
    EXPECT_NEAR((v - req.target_vel).Length(), plan.error, 1e-9);
    EXPECT_EQ(plan.reachable, plan.error <= 0.01);
    reachable += plan.reachable ? 1 : 0;
  }
  // Most random targets are reachable in three kicks.
  EXPECT_GE(reachable, 195);  // 99.6% on 2000 such cases
}

}  // namespace
}  // namespace ss2d
