#include "service/physics/intercept_table.h"

#include <gtest/gtest.h>

#include <random>

#include "service/physics/player_model.h"

namespace ss2d {
namespace {

class InterceptTest : public ::testing::Test {
 protected:
  InterceptTest() {
    params_.types.push_back(PlayerType{}.Derive(params_.server));
    estimator_ = std::make_unique<InterceptEstimator>(params_);
  }

  InterceptResult At(Vector2D pos, double body, Vector2D ball, Vector2D ball_vel = Vector2D(),
                     Vector2D vel = Vector2D()) {
    InterceptPlayer p;
    p.body = {pos, vel, body};
    return estimator_->Estimate(p, {ball, ball_vel});
  }

  MatchParams params_;
  std::unique_ptr<InterceptEstimator> estimator_;
};

TEST_F(InterceptTest, KickableNowIsZero) {
  EXPECT_EQ(At(Vector2D(), 0.0, Vector2D(1.0, 0.2)).cycles, 0);
}

TEST_F(InterceptTest, StillBallAhead) {
  // Dash distances from rest: 0.6, 1.44, 2.376, 3.3504, 4.34016; need
  // 5 - 1.085 = 3.915.
  const InterceptResult r = At(Vector2D(), 0.0, Vector2D(5, 0));
  EXPECT_EQ(r.cycles, 5);
  EXPECT_EQ(r.turn_cycles, 0);
  EXPECT_EQ(r.dash_cycles, 5);
  EXPECT_FALSE(r.back_dash);
}

TEST_F(InterceptTest, SidewaysBallCostsATurn) {
  const InterceptResult r = At(Vector2D(), 90.0, Vector2D(5, 0));
  EXPECT_EQ(r.cycles, 6);
  EXPECT_EQ(r.turn_cycles, 1);
  EXPECT_EQ(r.dash_cycles, 5);
}

TEST_F(InterceptTest, SlightlyOffBodyLineNeedsNoTurn) {
  // The ball passes within the kickable area of the body line.
  const InterceptResult r = At(Vector2D(), 0.0, Vector2D(5, 0.8));
  EXPECT_EQ(r.turn_cycles, 0);
  EXPECT_EQ(r.cycles, 5);
}

TEST_F(InterceptTest, MovingTurnIsSlower) {
  // At speed 1.0 one turn gives only 30 deg (1 + 5 * 1): a 90 deg turn
  // takes two cycles (30 + 60).
  const InterceptResult still = At(Vector2D(), 90.0, Vector2D(0, 12));
  const InterceptResult moving = At(Vector2D(), 0.0, Vector2D(0, 12), Vector2D(), Vector2D(1.0, 0));
  EXPECT_EQ(still.turn_cycles, 0);
  EXPECT_GE(moving.turn_cycles, 1);
  EXPECT_GT(moving.cycles, still.cycles);
}

TEST_F(InterceptTest, ShortBackDash) {
  // Back dash: 0.42, 1.008 >= 2 - 1.085; turning and dashing takes 3.
  const InterceptResult r = At(Vector2D(), 0.0, Vector2D(-2, 0));
  EXPECT_EQ(r.cycles, 2);
  EXPECT_TRUE(r.back_dash);
  EXPECT_EQ(r.turn_cycles, 0);
}

TEST_F(InterceptTest, OncomingBall) {
  // Ball x = 10 - (1 - 0.94^n) / 0.06; the player's dash distances reach it
  // at n = 6 (gap at n = 5 is 1.2249 > 1.085).
  const InterceptResult r = At(Vector2D(), 0.0, Vector2D(10, 0), Vector2D(-1.0, 0));
  EXPECT_EQ(r.cycles, 6);
}

TEST_F(InterceptTest, GoalieCatchesInOwnPenaltyArea) {
  InterceptPlayer p;
  p.body = {Vector2D(-50, 0), Vector2D(), 0.0};
  p.goalie = true;
  const BallKinematics ball{Vector2D(-48.8, 0), Vector2D()};
  EXPECT_EQ(estimator_->Estimate(p, ball).cycles, 0);
  p.goalie = false;
  EXPECT_EQ(estimator_->Estimate(p, ball).cycles, 1);
  p.goalie = true;
  p.ours = false;  // their goalie: its area is at +x
  EXPECT_EQ(estimator_->Estimate(p, ball).cycles, 1);
}

TEST_F(InterceptTest, FrozenPlayerWaits) {
  InterceptPlayer p;
  p.body = {Vector2D(), Vector2D(), 0.0};
  p.frozen = 3;
  EXPECT_EQ(estimator_->Estimate(p, {Vector2D(5, 0), Vector2D()}).cycles, 8);
}

TEST_F(InterceptTest, CloserStartIsNeverSlower) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    // A still ball: start points on a ray toward it, one body direction.
    const Vector2D ball(u(rng) * 40, u(rng) * 25);
    const double body = u(rng) * 180;
    const Vector2D far = ball + Vector2D::Polar(40.0, u(rng) * 180);
    int last = InterceptResult::kNever + 1;
    for (double t = 0.0; t <= 1.0; t += 0.02) {
      const InterceptResult r = At(far + (ball - far) * t, body, ball);
      EXPECT_LE(r.cycles, last) << "still, trial " << trial << " t " << t;
      last = r.cycles;
    }
    // A ball rolling toward the players along its line.
    const Vector2D dir = Vector2D::Polar(1.0, u(rng) * 180);
    const Vector2D vel = -dir * (0.5 + (u(rng) + 1.0));
    last = InterceptResult::kNever + 1;
    for (double d = 40.0; d >= 0.0; d -= 1.0) {
      const InterceptResult r = At(ball + dir * d, body, ball, vel);
      EXPECT_LE(r.cycles, last) << "rolling, trial " << trial << " d " << d;
      last = r.cycles;
    }
  }
}

TEST_F(InterceptTest, TableFindsFastest) {
  WorldState w;
  w.ball = {Vector2D(0, 0), Vector2D(1.0, 0), 0, 0};
  w.self.pos = Vector2D(-10, 0);
  for (int i = 0; i < 10; ++i) {
    PlayerState p;
    p.ours = true;
    p.pos = Vector2D(-30 + 3.0 * i, 10);
    w.teammates.push_back(p);
    p.ours = false;
    p.pos = Vector2D(30 - 2.0 * i, -10);
    p.body = 180.0;
    w.opponents.push_back(p);
  }
  const InterceptTable t = estimator_->Build(w);
  ASSERT_EQ(t.teammates().size(), 10u);
  ASSERT_EQ(t.opponents().size(), 10u);
  ASSERT_GE(t.fastest_teammate(), 0);
  ASSERT_GE(t.fastest_opponent(), 0);
  EXPECT_EQ(t.teammates()[static_cast<size_t>(t.fastest_teammate())].cycles, t.teammate_cycles());
  EXPECT_EQ(t.opponents()[static_cast<size_t>(t.fastest_opponent())].cycles, t.opponent_cycles());
  for (const InterceptResult& r : t.teammates()) EXPECT_GE(r.cycles, t.teammate_cycles());
  // The farthest opponent (index 0 at (30, -10)) is slower than the best.
  EXPECT_GT(t.opponents()[0].cycles, t.opponent_cycles());
  EXPECT_TRUE(t.self().reachable());
}

// A dribbler re-reaching its own kick (ball ahead on the body line, the
// player already running): the estimate must not be later than a brute
// force over "m full dashes, then drift" simulated with PlayerModel (the
// server's step: accel, speed cap, move, decay; kickable distance at the
// end of cycle n). Checks the off-by-one suspected in docs/WORLD_MODEL.md.
TEST_F(InterceptTest, DribblerReReachingOwnKickIsNotLate) {
  const PlayerType& type = params_.types[0];
  const PlayerModel model(params_.server, type);
  const double kickable = type.player_size + params_.server.ball_size + type.kickable_margin;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> us(0.0, 1.0), ub(0.6, 2.2), uy(-0.5, 0.5), ux(0.3, 1.0);
  int late = 0, cases = 0;
  for (int i = 0; i < 3000; ++i) {
    const BodyKinematics start{Vector2D(), Vector2D(us(rng), 0.0), 0.0};
    const Vector2D ball0(ux(rng), uy(rng));
    const Vector2D ball_vel0(ub(rng), 0.1 * uy(rng));
    int brute = InterceptResult::kNever;
    for (int n = 0; n <= 30 && brute == InterceptResult::kNever; ++n) {
      for (int m = 0; m <= n; ++m) {
        BodyKinematics b = start;
        Vector2D bp = ball0, bv = ball_vel0;
        for (int c = 0; c < n; ++c) {
          b = c < m ? model.StepDash(b, 100.0, 0.0, type.effort_max) : model.Step(b);
          bp += bv;
          bv *= params_.server.ball_decay;
        }
        if (b.pos.Dist(bp) <= kickable) {
          brute = n;
          break;
        }
      }
    }
    if (brute == InterceptResult::kNever) continue;
    ++cases;
    const InterceptResult r = At(start.pos, start.body, ball0, ball_vel0, start.vel);
    if (r.cycles > brute) ++late;
    EXPECT_LE(r.cycles, brute) << "case " << i << " vel " << start.vel.x << " ball (" << ball0.x
                               << ", " << ball0.y << ") v " << ball_vel0.x;
  }
  EXPECT_GT(cases, 1000);
  EXPECT_EQ(late, 0);
}

}  // namespace
}  // namespace ss2d
