// The goalie against shots, closed loop: a shooter on an arc 8-20 m from
// our goal kicks the ball at a point of the mouth; the goalie starts at its
// guard spot for the shooter, square to the ball line, and decides every
// cycle on the true ball (testing_util::Step moves it, noise-free) until
// it catches or the ball crosses the goal line. A sweep over shooters,
// targets and speeds counts the shots it saves: a catch whose probability
// (CatchProbability at the moment of the command) is at least 0.5, or a
// ball it controls first (kickable) before the line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "service/behavior/skills/decision_context.h"
#include "service/behavior/team/goalie.h"
#include "service/behavior/team/on_ball_executor.h"
#include "service/behavior/team/rule_based_planner.h"
#include "service/physics/tackle_and_catch.h"
#include "tests/behavior/behavior_test_util.h"

namespace ss2d {
namespace {

using testing_util::DefaultParams;
using testing_util::PlayOn;
using testing_util::Step;

struct ShotOutcome {
  bool saved = false;
  int cycles = 0;  // until the catch or the line
};

class GoalieShotTest : public ::testing::Test {
 protected:
  // One shot from `from` at the mouth point (-52.5, target_y), first speed
  // `speed`; the goalie `options`.
  ShotOutcome Shoot(const GoalieOptions& options, const Vector2D& from, double target_y,
                    double speed) {
    Goalie goalie(options);
    const ServerParam& sp = mp_.server;
    const Vector2D spot = goalie.GuardSpot(from, sp);
    const double to_ball = (from - spot).Angle();
    WorldState w = PlayOn(1, spot, NormalizeAngle(to_ball + 90.0), from);
    w.ball.vel = (Vector2D(-sp.pitch_length * 0.5, target_y) - from).WithLength(speed);
    // The ball leaves the shooter's foot: one step first (the goalie sees
    // it moving).
    w.ball.pos = w.ball.pos + w.ball.vel;
    w.ball.vel = w.ball.vel * sp.ball_decay;
    RuleBasedOnBallPlanner planner;
    OnBallExecutor executor;
    StaminaPolicy stamina;
    ShotOutcome out;
    for (int t = 0; t < 40; ++t) {
      out.cycles = t;
      if (w.ball.pos.x < -sp.pitch_length * 0.5) return out;
      if (w.self.pos.Dist(w.ball.pos) <= mp_.Type(0).kickable_area) {
        out.saved = true;
        return out;
      }
      DecisionContext ctx(w, models_);
      std::optional<KickReport> kick;
      const BodyCmd cmd = goalie.Decide(ctx, 10, false, planner, executor, stamina, &kick);
      if (const CatchCmd* c = std::get_if<CatchCmd>(&cmd)) {
        out.saved = CatchProbability(sp, mp_.Type(0), w.self.pos, w.self.body, c->direction,
                                     w.ball.pos) >= 0.5;
        if (out.saved) return out;
      }
      Step(mp_, cmd, &w);
      if (std::fabs(w.ball.vel.Length()) < 0.3) return out;  // stopped short: not a shot
    }
    return out;
  }

  // Saves over the sweep: shooters at 8..20 m, -60..60 degrees around the
  // goal centre, targets inside each post by 0.5 m and the centre, speeds
  // 2.0 / 2.5 / 2.9.
  std::pair<int, int> Sweep(const GoalieOptions& options, bool print = false) {
    const double half_l = mp_.server.pitch_length * 0.5;
    const double post = mp_.server.goal_width * 0.5;
    int saved = 0, shots = 0;
    for (double dist : {8.0, 11.0, 14.0, 17.0, 20.0}) {
      for (double angle : {-60.0, -40.0, -20.0, 0.0, 20.0, 40.0, 60.0}) {
        const double a = angle * M_PI / 180.0;
        const Vector2D from(-half_l + dist * std::cos(a), dist * std::sin(a));
        for (double ty : {-post + 0.5, 0.0, post - 0.5}) {
          for (double speed : {2.0, 2.5, 2.9}) {
            const ShotOutcome o = Shoot(options, from, ty, speed);
            ++shots;
            saved += o.saved;
            if (print && !o.saved) {
              std::printf("goal: from (%.1f, %.1f) to y %.1f at %.1f\n", from.x, from.y, ty, speed);
            }
          }
        }
      }
    }
    return {saved, shots};
  }

  MatchParams mp_ = DefaultParams();
  SkillModels models_{mp_};
};

// The default goalie saves what it saved when the sweep was written
// (session 19: 202 of 315, every shot at 2.0 m/s from 14 m and beyond; the
// goals are shots at 2.5-2.9 m/s inside a post from 8-14 m, which no run
// of the goalie from its guard spot reaches before the line: the best run
// for a 2.5 m/s shot from 11 m at a corner ends 3.0 m from the ball).
TEST_F(GoalieShotTest, SavesTheReachableShotsOfTheSweep) {
  const auto [saved, shots] = Sweep(GoalieOptions{});
  EXPECT_EQ(shots, 315);
  EXPECT_GE(saved, 202);
  // A goalie on its goal line (guard distance 0.8 m) saves fewer.
  GoalieOptions line;
  line.min_guard_dist = line.max_guard_dist = 0.8;
  EXPECT_LT(Sweep(line).first, saved);
}

TEST_F(GoalieShotTest, SavesEverySlowShotFromDistance) {
  const double half_l = mp_.server.pitch_length * 0.5;
  const double post = mp_.server.goal_width * 0.5;
  for (double dist : {14.0, 17.0, 20.0}) {
    for (double angle : {-40.0, 0.0, 40.0}) {
      const double a = angle * M_PI / 180.0;
      const Vector2D from(-half_l + dist * std::cos(a), dist * std::sin(a));
      for (double ty : {-post + 0.5, post - 0.5}) {
        EXPECT_TRUE(Shoot(GoalieOptions{}, from, ty, 2.0).saved)
            << "from (" << from.x << ", " << from.y << ") to y " << ty;
      }
    }
  }
}

}  // namespace
}  // namespace ss2d
