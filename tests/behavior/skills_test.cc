// The skills on constructed states, checked against the exact physics
// models (closed loop through testing_util::Step where the skill spans
// several cycles).
#include <gtest/gtest.h>

#include <cmath>

#include "service/behavior/skills/decision_context.h"
#include "service/behavior/skills/dribble_executor.h"
#include "service/behavior/skills/focus_policy.h"
#include "service/behavior/skills/go_to_point.h"
#include "service/behavior/skills/hold_ball.h"
#include "service/behavior/skills/intercept_skill.h"
#include "service/behavior/skills/kick_executor.h"
#include "service/behavior/skills/look_first.h"
#include "service/behavior/skills/say_policy.h"
#include "service/behavior/skills/skill_models.h"
#include "service/behavior/skills/stamina_policy.h"
#include "service/behavior/skills/tackle_decision.h"
#include "service/behavior/skills/view_control.h"
#include "service/physics/tackle_and_catch.h"
#include "service/world/perception/say_codec.h"
#include "tests/behavior/behavior_test_util.h"

namespace ss2d {
namespace {

using testing_util::DefaultParams;
using testing_util::Player;
using testing_util::PlayOn;

class SkillsTest : public ::testing::Test {
 protected:
  // Runs InterceptCmd closed loop from `w` with `models`: whether self
  // controls the ball within `max_cycles`.
  // The neck turn `view` sends in `w`, the body command being `body`.
  double NeckTurn(ViewControl& view, const WorldState& w,
                  const BodyCmd& body = TurnCmd{0.0}) const {
    DecisionContext ctx(w, models_);
    PlayerCommands cmds;
    cmds.body = body;
    view.Apply(ctx, {}, &cmds);
    EXPECT_TRUE(cmds.turn_neck.has_value());
    return cmds.turn_neck.value_or(0.0);
  }

  // The direction the player faces after a fresh ViewControl with
  // `options` turns the neck in `w`.
  double FaceAfterView(const WorldState& w, const ViewOptions& options,
                       const BodyCmd& body = TurnCmd{0.0}) const {
    ViewControl view(options);
    return w.self.body + w.self.neck + NeckTurn(view, w, body);
  }

  bool InterceptGetsTheBall(WorldState w, const SkillModels& models, int max_cycles) const {
    for (int c = 0; c <= max_cycles; ++c) {
      DecisionContext ctx(w, models);
      if (ctx.kickable()) return true;
      testing_util::Step(mp_, InterceptCmd(ctx, {}), &w);
    }
    return false;
  }

  MatchParams mp_ = DefaultParams();
  SkillModels models_{mp_};
};

TEST_F(SkillsTest, KickExecutorReachesTargetVelocityOverSeveralKicks) {
  // A still ball beside the player: 2.9 m/cycle forward needs 2-3 kicks.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.0, 0.6});
  const Vector2D target(2.9, 0.0);
  KickExecutor exec;
  Vector2D last_vel;
  int kicks = 0;
  for (; kicks < 3; ++kicks) {
    DecisionContext ctx(w, models_);
    ASSERT_TRUE(ctx.kickable()) << "lost the ball before kick " << kicks;
    auto k = exec.Execute(ctx, target);
    ASSERT_TRUE(k.has_value());
    const KickModel km(mp_.server, mp_.Type(0));
    last_vel = km.BallVelAfterKick({w.self.pos, w.self.body, w.ball.pos, w.ball.vel},
                                   KickCommand{k->kick.power, k->kick.direction});
    EXPECT_NEAR((last_vel - k->ball_vel_after).Length(), 0.0, 1e-6);
    testing_util::Step(mp_, k->kick, &w);
    if (k->kicks_left == 0) break;
  }
  EXPECT_GE(kicks, 1) << "one kick cannot give 2.9 m/cycle to a ball at the side";
  EXPECT_LT((last_vel - target).Length(), 0.02);
  EXPECT_FALSE(exec.has_plan());
}

TEST_F(SkillsTest, KickExecutorReplansWhenTheBallIsNotWherePlanned) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.0, 0.6});
  const Vector2D target(2.9, 0.0);
  KickExecutor exec;
  {
    DecisionContext ctx(w, models_);
    auto k = exec.Execute(ctx, target);
    ASSERT_TRUE(k.has_value());
    ASSERT_GT(k->kicks_left, 0);
    testing_util::Step(mp_, k->kick, &w);
  }
  ASSERT_TRUE(exec.has_plan());
  // Someone moved the ball 0.3 m: the remembered kick no longer fits.
  w.ball.pos += Vector2D(-0.3, 0.0);
  DecisionContext ctx(w, models_);
  ASSERT_TRUE(ctx.kickable());
  KickExecutor fresh;
  auto replanned = exec.Execute(ctx, target);
  auto expected = fresh.Execute(ctx, target);
  ASSERT_TRUE(replanned && expected);
  EXPECT_DOUBLE_EQ(replanned->kick.power, expected->kick.power);
  EXPECT_DOUBLE_EQ(replanned->kick.direction, expected->kick.direction);
}

TEST_F(SkillsTest, KickExecutorOneKickInSetPlays) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.5, 0.0});
  KickExecutor exec;
  DecisionContext ctx(w, models_);
  auto k = exec.Execute(ctx, Vector2D(3.0, 0.0), /*max_kicks=*/1);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->kicks_left, 0);
  EXPECT_FALSE(exec.has_plan());
  EXPECT_GT(k->ball_vel_after.x, 2.0);
}

TEST_F(SkillsTest, InterceptGoesToThePredictedPointAndGetsTheBall) {
  // Ball rolling along +x; the player stands off the line facing away.
  WorldState w = PlayOn(7, {12.0, 4.0}, -90.0, {0.0, 0.0}, {1.6, 0.0});
  DecisionContext first(w, models_);
  const InterceptResult est = first.intercept().self();
  ASSERT_TRUE(est.reachable());
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(InterceptCmd(first, {})));
  const Vector2D point = InterceptPoint(first);
  EXPECT_NEAR(point.Dist(est.ball_pos), 0.0, 1e-9);
  EXPECT_TRUE(InterceptGetsTheBall(w, models_, est.cycles + 2))
      << "estimate " << est.cycles << " cycles";
}

// With angled dashes allowed the estimate may reach a ball passing beside
// the player without a turn; the skill then dashes at that angle (not
// straight ahead) and gets the ball as estimated.
TEST_F(SkillsTest, InterceptFollowsAnAngledDashEstimate) {
  SkillModelOptions o;
  o.intercept.allow_angled_dash = true;
  SkillModels angled(mp_, o);
  // Facing +x; the ball passes 1.5 m to the left at 1 m/cycle: a turn
  // would come too late.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {-1.0, 1.5}, {1.0, 0.0});
  DecisionContext first(w, angled);
  const InterceptResult est = first.intercept().self();
  ASSERT_TRUE(est.reachable());
  ASSERT_EQ(est.turn_cycles, 0);
  ASSERT_GT(std::fabs(est.dash_dir), 5.0) << "expected an angled dash";
  const BodyCmd cmd = InterceptCmd(first, {});
  ASSERT_TRUE(std::holds_alternative<DashCmd>(cmd));
  EXPECT_NEAR(std::get<DashCmd>(cmd).direction, est.dash_dir, 1e-9);
  EXPECT_TRUE(InterceptGetsTheBall(w, angled, est.cycles + 1))
      << "estimate " << est.cycles << " cycles";
}

// InterceptSkillOptions::small_turn_dash_angle: a small turn the estimate
// asks for becomes an angled dash; larger ones stay turns.
TEST_F(SkillsTest, InterceptDashesAtASmallAngleInsteadOfTurning) {
  // Facing +x; a slow ball 10 m away, 10 degrees to the left.
  const Vector2D ball = Vector2D::Polar(10.0, 10.0);
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, ball, {0.1, 0.0});
  DecisionContext ctx(w, models_);
  ASSERT_GT(ctx.intercept().self().turn_cycles, 0);
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(InterceptCmd(ctx, {})));
  InterceptSkillOptions o;
  o.small_turn_dash_angle = 15.0;
  const BodyCmd cmd = InterceptCmd(ctx, o);
  ASSERT_TRUE(std::holds_alternative<DashCmd>(cmd));
  EXPECT_NEAR(std::get<DashCmd>(cmd).direction, 10.0, 2.0);
  EXPECT_DOUBLE_EQ(std::get<DashCmd>(cmd).power, o.max_power);
  // 30 degrees off: still a turn.
  WorldState w30 = PlayOn(7, {0.0, 0.0}, 0.0, Vector2D::Polar(10.0, 30.0), {0.0, 0.0});
  DecisionContext ctx30(w30, models_);
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(InterceptCmd(ctx30, o)));
}

TEST_F(SkillsTest, GoToPointArrives) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 90.0, {30.0, 0.0});
  const Vector2D target(10.0, -6.0);
  GoToPointOptions go;
  go.dist_thr = 0.5;
  int c = 0;
  const PlayerModel& body = models_.body(0);
  for (; c < 40; ++c) {
    auto cmd = GoToPoint(body, w.self, target, go);
    if (!cmd) break;
    testing_util::Step(mp_, *cmd, &w);
  }
  EXPECT_LT(c, 25);
  EXPECT_LT(w.self.pos.Dist(target), 1.0);
}

TEST_F(SkillsTest, GoToPointDashesObliquelyToAMovingTargetNearby) {
  // A target 4 m away, 40 deg off the body, moving sideways 0.3 m a cycle
  // (a mark spot): the default turns first; with wide omni dashes the
  // player dashes at once (rate >= 0.7) and is nearer after 8 cycles.
  const PlayerModel& body = models_.body(0);
  const auto run = [&](const GoToPointOptions& go, BodyCmd* first) {
    WorldState w = PlayOn(4, {0.0, 0.0}, 0.0, {30.0, 0.0});
    Vector2D target = Vector2D(4.0, 0.0).Rotated(40.0);
    for (int c = 0; c < 8; ++c) {
      auto cmd = GoToPoint(body, w.self, target, go);
      if (!cmd) break;
      if (c == 0) *first = *cmd;
      testing_util::Step(mp_, *cmd, &w);
      target += Vector2D(0.0, 0.3);
    }
    return w.self.pos.Dist(target);
  };
  GoToPointOptions turn_first;
  turn_first.dist_thr = 0.5;
  GoToPointOptions omni = turn_first;
  omni.wide_omni_dash_dist = 6.0;
  BodyCmd a, b;
  const double d_turn = run(turn_first, &a);
  const double d_omni = run(omni, &b);
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(a));
  const DashCmd* dash = std::get_if<DashCmd>(&b);
  ASSERT_NE(dash, nullptr);
  EXPECT_NEAR(dash->direction, 40.0, 1.0);
  EXPECT_LT(d_omni, d_turn);
  // 90 deg off (rate 0.4 < 0.7): still a turn.
  WorldState w = PlayOn(4, {0.0, 0.0}, 0.0, {30.0, 0.0});
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(*GoToPoint(body, w.self, {0.0, 4.0}, omni)));
}

TEST_F(SkillsTest, TurnMomentUsesInertia) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {30.0, 0.0});
  w.self.vel = Vector2D(0.5, 0.0);
  const PlayerModel& body = models_.body(0);
  const TurnCmd t = TurnToAngle(body, w.self, 30.0);
  EXPECT_NEAR(body.ActualTurn(t.moment, 0.5), 30.0, 1e-6);
  EXPECT_NEAR(BodyAfter(body, w.self, t), 30.0, 1e-6);
}

TEST_F(SkillsTest, TackleWhenTheOpponentHasTheBall) {
  WorldState w = PlayOn(4, {-20.0, 0.0}, 0.0, {-19.0, 0.0});
  w.self.pos = Vector2D(-20.0, 0.0);
  w.ball.pos = Vector2D(-18.75, 0.0);  // beyond our kickable area, in tackle range
  w.opponents.push_back(Player(false, 9, {-18.2, 0.0}, 180.0));
  DecisionContext ctx(w, models_);
  ASSERT_FALSE(ctx.kickable());
  auto t = DecideTackle(ctx);
  ASSERT_TRUE(t.has_value());
  const Vector2D accel = TackleAccel(mp_.server, w.self.pos, w.self.body, w.ball.pos, t->direction);
  EXPECT_GT(accel.x, 0.0);
  EXPECT_FALSE(t->foul);
}

TEST_F(SkillsTest, TackleDirectionByWhoReachesTheBallFirst) {
  // Their 9 holds the ball in front of self; straight ahead (+x, the
  // fastest ball toward their goal) their 6 waits 12 m away; our 8 stands
  // 12 m to the left (+y). By speed alone the tackle goes ahead, to their 6;
  // scored by reach it goes toward our 8.
  WorldState w = PlayOn(4, {-20.0, 0.0}, 0.0, {-18.75, 0.0});
  w.opponents.push_back(Player(false, 9, {-18.2, 0.0}, 180.0));
  w.opponents.push_back(Player(false, 6, {-7.0, 0.0}, 180.0));
  w.teammates.push_back(Player(true, 8, {-16.0, 12.0}, -90.0));
  DecisionContext ctx(w, models_);
  TackleOptions speed_only;
  TackleOptions by_reach;
  by_reach.reach_weight = 0.5;
  const auto fast = DecideTackle(ctx, speed_only);
  const auto safe = DecideTackle(ctx, by_reach);
  ASSERT_TRUE(fast.has_value());
  ASSERT_TRUE(safe.has_value());
  const Vector2D a_fast =
      TackleAccel(mp_.server, w.self.pos, w.self.body, w.ball.pos, fast->direction);
  const Vector2D a_safe =
      TackleAccel(mp_.server, w.self.pos, w.self.body, w.ball.pos, safe->direction);
  EXPECT_LT(std::fabs(a_fast.y), 0.5 * a_fast.x);  // ahead, to their 6
  EXPECT_GT(a_safe.y, 0.3);                        // to our 8's side
}

TEST_F(SkillsTest, NoTackleForAFreeBallOrALowProbability) {
  WorldState w = PlayOn(4, {-20.0, 0.0}, 0.0, {-18.75, 0.0});
  DecisionContext free_ball(w, models_);
  EXPECT_FALSE(DecideTackle(free_ball).has_value());
  // Ball beside the body: tackle probability ~0.
  w.ball.pos = Vector2D(-20.0, 1.6);
  w.opponents.push_back(Player(false, 9, {-20.0, 2.2}, 180.0));
  DecisionContext side(w, models_);
  EXPECT_LT(TackleSuccessProbability(mp_.server, w.self.pos, w.self.body, w.ball.pos), 0.5);
  EXPECT_FALSE(DecideTackle(side).has_value());
}

// A ball distance straight ahead of the body whose tackle probability lies
// between the danger threshold and the general one (0 if none).
double BetweenTackleThresholds(const ServerParam& sp, const TackleOptions& o) {
  for (double x = 0.5; x < 2.5; x += 0.02) {
    const double p = TackleSuccessProbability(sp, {0.0, 0.0}, 0.0, {x, 0.0});
    if (p > o.min_probability_danger + 0.02 && p < o.min_probability - 0.02) return x;
  }
  return 0.0;
}

TEST_F(SkillsTest, TacklesAtALowerProbabilityNearOurGoal) {
  const TackleOptions o;
  const double d = BetweenTackleThresholds(mp_.server, o);
  ASSERT_GT(d, 0.0);
  auto make = [&](double x) {
    WorldState w = PlayOn(4, {x, 0.0}, 0.0, {x + d, 0.0});
    w.opponents.push_back(Player(false, 9, {x + d + 0.5, 0.0}, 180.0));
    return w;
  };
  const WorldState in_box = make(-42.0);
  DecisionContext near_goal(in_box, models_);
  ASSERT_FALSE(near_goal.kickable());
  EXPECT_TRUE(DecideTackle(near_goal, o).has_value());
  const WorldState mid = make(-10.0);
  DecisionContext midfield(mid, models_);
  EXPECT_FALSE(DecideTackle(midfield, o).has_value());
}

// With danger_max_abs_y the low threshold near our goal holds only
// centrally: at the touch line a probability between the two thresholds
// does not tackle (the general one applies).
TEST_F(SkillsTest, TheLowTackleThresholdStopsAtDangerMaxAbsY) {
  TackleOptions o;
  const double d = BetweenTackleThresholds(mp_.server, o);
  ASSERT_GT(d, 0.0);
  auto make = [&](double y) {
    WorldState w = PlayOn(4, {-42.0, y}, 0.0, {-42.0 + d, y});
    w.opponents.push_back(Player(false, 9, {-42.0 + d + 0.5, y}, 180.0));
    return w;
  };
  const WorldState wide = make(-28.0);
  const WorldState central = make(-8.0);
  DecisionContext wide_ctx(wide, models_);
  DecisionContext central_ctx(central, models_);
  ASSERT_FALSE(wide_ctx.kickable());
  EXPECT_TRUE(DecideTackle(wide_ctx, o).has_value());  // off by default
  o.danger_max_abs_y = 20.0;
  EXPECT_FALSE(DecideTackle(wide_ctx, o).has_value());
  EXPECT_TRUE(DecideTackle(central_ctx, o).has_value());
  // A sure tackle at the touch line still goes.
  WorldState sure = wide;
  sure.ball.pos = Vector2D(-42.0 + 1.2, -28.0);
  sure.opponents[0].pos = Vector2D(-42.0 + 1.7, -28.0);
  DecisionContext sure_ctx(sure, models_);
  ASSERT_FALSE(sure_ctx.kickable());
  ASSERT_GT(TackleSuccessProbability(mp_.server, sure.self.pos, sure.self.body, sure.ball.pos),
            o.min_probability);
  EXPECT_TRUE(DecideTackle(sure_ctx, o).has_value());
}

TEST_F(SkillsTest, HoldBallKeepsTheBallAwayFromTheOpponent) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.opponents.push_back(Player(false, 5, {1.6, 0.0}, 180.0));
  DecisionContext ctx(w, models_);
  auto cmd = HoldBallCmd(ctx, {52.5, 0.0});
  ASSERT_TRUE(cmd.has_value());
  ASSERT_TRUE(std::holds_alternative<KickCmd>(*cmd));
  const double before = w.ball.pos.Dist(w.opponents[0].pos);
  testing_util::Step(mp_, *cmd, &w);
  EXPECT_LE(w.ball.pos.Dist(w.self.pos), mp_.Type(0).kickable_area);
  EXPECT_GT(w.ball.pos.Dist(w.opponents[0].pos), before + 0.5);
}

TEST_F(SkillsTest, DribbleExecutorDashesAfterTheKick) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.5, 0.0});
  // The dribble kick: ball 4 m ahead in 5 cycles.
  const double speed = models_.ball().FirstSpeedForDistance(4.0, 5);
  KickExecutor kick;
  DecisionContext ctx0(w, models_);
  auto k = kick.Execute(ctx0, Vector2D(speed, 0.0), 1);
  ASSERT_TRUE(k.has_value());
  DribbleExecutor dribble;
  dribble.Start(DribblePlan{0.0, 0, 4, 100.0, Vector2D(4.5, 0.0)}, w.cycle);
  testing_util::Step(mp_, k->kick, &w);
  int dashes = 0;
  for (int i = 0; i < 6; ++i) {
    DecisionContext ctx(w, models_);
    auto cmd = dribble.Continue(ctx);
    if (!cmd) break;
    ASSERT_TRUE(std::holds_alternative<DashCmd>(*cmd));
    ++dashes;
    testing_util::Step(mp_, *cmd, &w);
  }
  EXPECT_GE(dashes, 3);
  EXPECT_LE(dashes, 4);
  EXPECT_LT(w.self.pos.Dist(w.ball.pos), 2.5);
}

TEST_F(SkillsTest, StaminaNeverCrossesTheRecoveryThreshold) {
  StaminaPolicy policy;
  SelfState self;
  self.stamina = 2800.0;
  const double p =
      policy.LimitDashPower(self, mp_.Type(0), mp_.server, 100.0, RunUrgency::kCritical);
  EXPECT_LE(self.stamina - p + self.recovery * mp_.Type(0).stamina_inc_max, self.stamina + 1e-9);
  EXPECT_GE(self.stamina - p, mp_.server.recover_dec_thr * mp_.server.stamina_max - 1e-9);
  self.stamina = 8000.0;
  EXPECT_DOUBLE_EQ(policy.LimitDashPower(self, mp_.Type(0), mp_.server, 100.0, RunUrgency::kNormal),
                   100.0);
  self.stamina = 3500.0;
  EXPECT_LE(policy.LimitDashPower(self, mp_.Type(0), mp_.server, 100.0, RunUrgency::kNormal),
            mp_.Type(0).stamina_inc_max + 1e-9);
}

TEST_F(SkillsTest, PlannedRunSharesWhatIsAboveTheFloor) {
  StaminaPolicy policy;
  const ServerParam& sp = mp_.server;
  const PlayerType& type = mp_.Type(0);
  const double floor = sp.recover_dec_thr * sp.stamina_max + policy.options().reserve;
  SelfState self;
  self.stamina = sp.stamina_max;
  EXPECT_DOUBLE_EQ(policy.PlannedRunPower(self, type, sp, 8), sp.max_dash_power);
  // 400 above the floor over 8 dashes: 50 each, plus what comes back.
  self.stamina = floor + 400.0;
  const double p = policy.PlannedRunPower(self, type, sp, 8);
  EXPECT_NEAR(p, 50.0 + self.recovery * type.stamina_inc_max, 1e-9);
  // Eight such dashes, each followed by the server's recovery, end above
  // the floor (rcssserver: the dash, then updateStamina).
  double stamina = self.stamina;
  for (int i = 0; i < 8; ++i) {
    stamina -= p;
    EXPECT_GE(stamina, sp.recover_dec_thr * sp.stamina_max);
    stamina = std::min(sp.stamina_max, stamina + self.recovery * type.stamina_inc_max);
  }
  EXPECT_GE(stamina, floor - 1e-6);
  // The half's capacity spent, without use_empty_capacity: nothing comes
  // back, so nothing is added, and a run at the floor stops.
  StaminaOptions floor_options;
  floor_options.use_empty_capacity = false;
  const StaminaPolicy floor_policy(floor_options);
  self.stamina_capacity = 0.0;
  EXPECT_NEAR(floor_policy.PlannedRunPower(self, type, sp, 8), 50.0, 1e-9);
  self.stamina = floor;
  EXPECT_DOUBLE_EQ(floor_policy.LimitDashPower(self, type, sp, 100.0, RunUrgency::kCritical), 0.0);
  // Without a capacity (stamina_capacity < 0) the capacity left is ignored.
  ServerParam unlimited = sp;
  unlimited.stamina_capacity = -1.0;
  EXPECT_NEAR(policy.LimitDashPower(self, type, unlimited, 100.0, RunUrgency::kCritical),
              self.recovery * type.stamina_inc_max, 1e-9);
}

TEST_F(SkillsTest, AnEmptyCapacitySpendsWhatIsLeftAndPacingSpreadsIt) {
  StaminaOptions options;
  options.use_empty_capacity = true;
  const StaminaPolicy policy(options);
  const ServerParam& sp = mp_.server;
  const PlayerType& type = mp_.Type(0);
  const double floor = sp.recover_dec_thr * sp.stamina_max + options.reserve;
  SelfState self;
  self.stamina = floor;
  self.stamina_capacity = 0.0;
  // Nothing recovers any more: a critical run spends the stamina left and
  // the extra_stamina rcssserver adds to a dash.
  EXPECT_DOUBLE_EQ(policy.LimitDashPower(self, type, sp, 100.0, RunUrgency::kCritical),
                   std::min(sp.max_dash_power, floor + type.extra_stamina));
  // A normal run below tired_share takes what a dash at stamina 0 gets.
  EXPECT_DOUBLE_EQ(policy.LimitDashPower(self, type, sp, 100.0, RunUrgency::kNormal),
                   type.extra_stamina);
  // At stamina 0 every dash still gets extra_stamina; a planned run of 8
  // dashes shares stamina + extra_stamina, and every one of them gets
  // that power from the server (the dash takes min(power, stamina +
  // extra_stamina), then stamina -= that, down to 0).
  self.stamina = 0.0;
  EXPECT_DOUBLE_EQ(policy.LimitDashPower(self, type, sp, 100.0, RunUrgency::kCritical),
                   type.extra_stamina);
  EXPECT_DOUBLE_EQ(policy.PlannedRunPower(self, type, sp, 8), type.extra_stamina);
  self.stamina = 600.0;
  const double p = policy.PlannedRunPower(self, type, sp, 8);
  EXPECT_NEAR(p, (600.0 + type.extra_stamina) / 8.0, 1e-9);
  double stamina = self.stamina;
  for (int i = 0; i < 8; ++i) {
    EXPECT_GE(stamina + type.extra_stamina, p - 1e-9) << i;
    stamina = std::max(0.0, stamina - std::min(p, stamina + type.extra_stamina));
  }
  // Off, the floor stays and nothing is spent.
  StaminaOptions off;
  off.use_empty_capacity = false;
  self.stamina = floor;
  EXPECT_DOUBLE_EQ(StaminaPolicy(off).LimitDashPower(self, type, sp, 100.0, RunUrgency::kCritical),
                   0.0);

  // Pacing: 900 capacity left over 100 cycles is 9 a cycle, below the 45
  // that recovers: a tired normal run takes 9 (plus its share of the
  // stamina above the floor), a fresh one full power, a critical one is
  // not paced, and without the cycles left nothing changes.
  StaminaOptions paced_options;
  paced_options.pace_factor = 1.0;
  const StaminaPolicy paced(paced_options);
  self.stamina = 3000.0;
  self.stamina_capacity = 900.0;
  const double per_cycle = (900.0 + (3000.0 - floor)) / 100.0;
  EXPECT_NEAR(paced.LimitDashPower(self, type, sp, 100.0, RunUrgency::kNormal, 100), per_cycle,
              1e-9);
  EXPECT_NEAR(paced.LimitDashPower(self, type, sp, 100.0, RunUrgency::kNormal, -1),
              self.recovery * type.stamina_inc_max, 1e-9);
  EXPECT_DOUBLE_EQ(paced.LimitDashPower(self, type, sp, 100.0, RunUrgency::kCritical, 100),
                   std::min(100.0, 3000.0 - floor + self.recovery * type.stamina_inc_max));
  self.stamina = sp.stamina_max;
  EXPECT_DOUBLE_EQ(paced.LimitDashPower(self, type, sp, 100.0, RunUrgency::kNormal, 100), 100.0);
}

TEST_F(SkillsTest, ViewKeepsTheBallInSightAndNarrowsNearIt) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {-3.0, 4.0});
  w.ball.pos_count = 2;
  DecisionContext ctx(w, models_);
  ViewControl view;
  PlayerCommands cmds;
  cmds.body = TurnCmd{0.0};
  view.Apply(ctx, {}, &cmds);
  ASSERT_TRUE(cmds.turn_neck.has_value());
  ASSERT_TRUE(cmds.change_view.has_value());
  EXPECT_EQ(*cmds.change_view, ViewWidthCmd::kNarrow);
  const double face = w.self.body + w.self.neck + *cmds.turn_neck;
  const double ball_dir = (w.ball.pos - w.self.pos).Angle();
  // The ball is 127 deg off the body: the neck turns as far as it can.
  EXPECT_LT(std::fabs(AngleDiff(ball_dir, face)), 30.0 + 1e-6 + 37.0);
  EXPECT_GT(*cmds.turn_neck, 60.0);
  // Unchanged view width is not re-sent next cycle.
  PlayerCommands again;
  again.body = TurnCmd{0.0};
  w.cycle += 1;
  DecisionContext ctx2(w, models_);
  view.Apply(ctx2, {}, &again);
  EXPECT_FALSE(again.change_view.has_value());
}

TEST_F(SkillsTest, ViewNeedNotHoldABallAtTheFeet) {
  // The ball 1 m behind the player, an opponent nobody has seen for 8
  // cycles 10 m ahead. Kept in the cone, the ball pulls the neck round to
  // it; felt (inside visible_distance next cycle), the neck may face the
  // opponent instead.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {-1.0, 0.0});
  PlayerState o = Player(false, 9, {10.0, 0.0});
  o.pos_count = 8;
  w.opponents.push_back(o);
  ViewOptions kept;
  kept.feel_ball_dist = 0.0;
  kept.ball_glance_cycles = 0;
  EXPECT_GT(std::fabs(FaceAfterView(w, kept)), 60.0);
  ViewOptions felt;  // the default
  EXPECT_EQ(felt.feel_ball_dist, 2.5);
  EXPECT_LT(std::fabs(FaceAfterView(w, felt)), 25.0);
  // After our own kick the ball leaves: keep it in view.
  EXPECT_GT(std::fabs(FaceAfterView(w, felt, KickCmd{50.0, 180.0})), 60.0);
  // A ball 4 m away is not felt (and, seen two cycles ago, not one to
  // glance away from either).
  w.ball.pos = Vector2D(-4.0, 0.0);
  w.ball.pos_count = 2;
  EXPECT_GT(std::fabs(FaceAfterView(w, felt)), 60.0);
}

TEST_F(SkillsTest, ViewGlancesAwayFromABallItHasJustSeen) {
  // The ball 10 m ahead, seen this cycle; an opponent nobody has seen for
  // 8 cycles 10 m to the left (90 deg off the ball, so no cone holds both).
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  PlayerState o = Player(false, 9, {0.0, 10.0});
  o.pos_count = 8;
  w.opponents.push_back(o);
  ViewOptions options;
  options.ball_glance_cycles = 1;
  EXPECT_GT(FaceAfterView(w, options), 60.0);  // looks at the opponent
  // Seen a cycle ago: back to the ball.
  w.ball.pos_count = 1;
  EXPECT_LT(std::fabs(FaceAfterView(w, options)), 30.0);
  // Seen now, but a player stands at it (it may be kicked): the ball.
  w.ball.pos_count = 0;
  w.teammates.push_back(Player(true, 8, {10.5, 0.5}));
  EXPECT_LT(std::fabs(FaceAfterView(w, options)), 30.0);
  // ... unless the ball is beyond glance_check_dist.
  options.glance_check_dist = 8.0;
  EXPECT_GT(FaceAfterView(w, options), 60.0);
}

TEST_F(SkillsTest, ViewWeighsPlayersByTheirStalenessUpToTheirOwnCap) {
  // The ball 15 m ahead (seen 2 cycles ago: kept in the cone), an opponent
  // unseen for 8 cycles 10 m out 70 deg to the left, one seen this cycle
  // 5 m out 70 deg to the right: no cone holds all three. By staleness
  // the neck goes left; with player_max_staleness 0 both weigh as fresh
  // and the nearer one wins.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {15.0, 0.0});
  w.ball.pos_count = 2;
  PlayerState stale = Player(false, 9, Vector2D::Polar(10.0, 70.0));
  stale.pos_count = 8;
  PlayerState fresh = Player(false, 10, Vector2D::Polar(5.0, -70.0));
  fresh.pos_count = 0;
  w.opponents = {stale, fresh};
  ViewOptions options;
  EXPECT_EQ(options.player_max_staleness, 10);
  EXPECT_GT(FaceAfterView(w, options), 10.0);
  options.player_max_staleness = 0;
  EXPECT_LT(FaceAfterView(w, options), -10.0);
}

TEST_F(SkillsTest, ViewScansDirectionsItHasNotLookedAt) {
  // Nothing to look at but a felt ball: with scanning on, the neck sweeps
  // both sides within a few cycles and covers what it had not looked at;
  // with it off, it stays put.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.7, 0.0});
  ViewOptions options;
  options.feel_ball_dist = 2.5;
  options.scan_weight = 0.2;
  ViewControl view(options);
  double min_face = 180.0, max_face = -180.0;
  for (int i = 0; i < 8; ++i) {
    w.self.neck += NeckTurn(view, w);
    min_face = std::min(min_face, w.self.neck);
    max_face = std::max(max_face, w.self.neck);
    EXPECT_EQ(view.ScanStaleness(w.self.body + w.self.neck, w.cycle), 0);
    w.cycle += 1;
  }
  EXPECT_LT(min_face, -45.0);
  EXPECT_GT(max_face, 45.0);
  // Behind the player (outside every neck angle's cone) stays unscanned.
  EXPECT_GT(view.ScanStaleness(180.0, w.cycle), 100);

  ViewOptions off;
  off.feel_ball_dist = 2.5;
  ViewControl still(off);
  w.self.neck = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(NeckTurn(still, w), 0.0, 1e-9);
    w.cycle += 1;
  }
}

TEST_F(SkillsTest, ViewNarrowsWhileTheBallIsContestedWithinReach) {
  // The ball 16 m away, standing: normal view unless it is contested.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {16.0, 0.0});
  ViewOptions options;
  options.contest_narrow_dist = 20.0;
  options.contest_player_dist = 5.0;
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(ViewControl(options).ChooseWidth(ctx), ViewWidthCmd::kNormal);
  }
  // An opponent 2 m from it: narrow (a kick there is seen next cycle).
  w.opponents.push_back(Player(false, 9, {18.0, 0.0}));
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(ViewControl(options).ChooseWidth(ctx), ViewWidthCmd::kNarrow);
    // Off by default.
    EXPECT_EQ(ViewControl().ChooseWidth(ctx), ViewWidthCmd::kNormal);
  }
  // Contested, but 30 m away: normal.
  w.ball.pos = Vector2D(30.0, 0.0);
  w.opponents.back().pos = Vector2D(31.0, 0.0);
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(ViewControl(options).ChooseWidth(ctx), ViewWidthCmd::kNormal);
  }
}

TEST_F(SkillsTest, SayTellsTheKickedBall) {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.5, 0.0});
  DecisionContext ctx(w, models_);
  auto said = DecideSay(ctx, KickReport{{2.0, 0.5}, 9, {20.0, 10.0}});
  ASSERT_TRUE(said.has_value());
  auto msg = DecodeSay(*said);
  ASSERT_TRUE(msg.ok());
  EXPECT_EQ(msg->kind, SayMessage::Kind::kPass);
  EXPECT_EQ(msg->receiver, 9);
  EXPECT_NEAR(msg->ball_vel.x, 2.0, 0.02);
  EXPECT_TRUE(msg->kick);
  // A kick without a receiver (dribble, clear) is a kick report too.
  auto dribble = DecodeSay(*DecideSay(ctx, KickReport{{1.0, 0.0}, 0, {}}));
  ASSERT_TRUE(dribble.ok());
  EXPECT_EQ(dribble->kind, SayMessage::Kind::kBall);
  EXPECT_TRUE(dribble->kick);
  // Not the nearest to the ball and not kicking: silent (8 is nearer, but
  // not at the ball: no self report either).
  w.ball.pos = Vector2D(10.0, 0.0);
  w.teammates.push_back(Player(true, 8, {7.5, 0.0}));
  DecisionContext far(w, models_);
  EXPECT_FALSE(DecideSay(far, std::nullopt).has_value());
}

TEST_F(SkillsTest, SayTellsSeenOpponentsOnTheirCycles) {
  SayOptions options;
  options.opponent_interval = 2;
  options.self_report_dist = 0.0;  // no self reports (the next test)
  // Self 10 m from the ball, the nearest of us: on odd cycles the ball.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  w.cycle = 101;
  w.opponents.push_back(Player(false, 9, {-20.0, 0.0}));
  w.opponents.push_back(Player(false, 4, {5.0, 5.0}));
  w.opponents.push_back(Player(false, 0, {-30.0, 0.0}));  // no number
  w.opponents.push_back(Player(false, 6, {-40.0, 0.0}));
  w.opponents.back().pos_count = 3;                        // not seen now
  w.opponents.push_back(Player(false, 2, {-35.0, 20.0}));  // 40 m away
  {
    DecisionContext ctx(w, models_);
    auto ball = DecodeSay(*DecideSay(ctx, std::nullopt, options));
    ASSERT_TRUE(ball.ok());
    EXPECT_EQ(ball->kind, SayMessage::Kind::kBall);
  }
  // Even cycle: the numbered opponents seen now within 30 m, nearest to
  // our goal first.
  w.cycle = 102;
  {
    DecisionContext ctx(w, models_);
    auto said = DecideSay(ctx, std::nullopt, options);
    ASSERT_TRUE(said.has_value());
    auto msg = DecodeSay(*said);
    ASSERT_TRUE(msg.ok());
    ASSERT_EQ(msg->kind, SayMessage::Kind::kOpponents);
    ASSERT_EQ(msg->num_opponents, 2);
    EXPECT_EQ(msg->opponents[0].unum, 9);
    EXPECT_EQ(msg->opponents[1].unum, 4);
    // Off (opponent_interval 0): the ball.
    SayOptions off = options;
    off.opponent_interval = 0;
    EXPECT_EQ(DecodeSay(*DecideSay(ctx, std::nullopt, off))->kind, SayMessage::Kind::kBall);
    // A kick is always said.
    EXPECT_EQ(DecodeSay(*DecideSay(ctx, KickReport{{1.0, 0.0}, 8, {5.0, 0.0}}, options))->kind,
              SayMessage::Kind::kPass);
  }
  // A teammate at the ball (a pass may come): quiet.
  w.teammates.push_back(Player(true, 8, {10.5, 0.0}));
  {
    DecisionContext ctx(w, models_);
    EXPECT_FALSE(DecideSay(ctx, std::nullopt, options).has_value());
  }
}

TEST_F(SkillsTest, SayReportsSelfWhileATeammateHasTheBall) {
  SayOptions options;  // self reports within 35 m (the default)
  options.opponent_interval = 2;
  // Self 10 m from the ball; teammate 8 has it at his feet.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  w.cycle = 101;
  w.teammates.push_back(Player(true, 8, {10.5, 0.0}));
  w.opponents.push_back(Player(false, 9, {-20.0, 0.0}));
  w.opponents.push_back(Player(false, 4, {5.0, 5.0}));
  w.opponents.push_back(Player(false, 3, {3.0, 0.0}));
  w.opponents.push_back(Player(false, 6, {1.0, 0.0}));
  w.opponents.back().pos_count = 2;  // not seen now
  {
    DecisionContext ctx(w, models_);
    auto said = DecideSay(ctx, std::nullopt, options);
    ASSERT_TRUE(said.has_value());
    auto msg = DecodeSay(*said);
    ASSERT_TRUE(msg.ok());
    ASSERT_EQ(msg->kind, SayMessage::Kind::kSelf);
    EXPECT_NEAR(msg->sender_pos.x, 0.0, kSaySelfPosStep);
    // The two seen opponents nearest to self.
    ASSERT_EQ(msg->num_opponents, 2);
    EXPECT_EQ(msg->opponents[0].unum, 3);
    EXPECT_EQ(msg->opponents[1].unum, 4);
    // A kick is still said as a kick.
    EXPECT_EQ(DecodeSay(*DecideSay(ctx, KickReport{{1.0, 0.0}, 8, {5.0, 0.0}}, options))->kind,
              SayMessage::Kind::kPass);
    // Off: quiet, as before.
    SayOptions off = options;
    off.self_report_dist = 0.0;
    EXPECT_FALSE(DecideSay(ctx, std::nullopt, off).has_value());
    // Farther from the ball than self_report_dist: quiet.
    SayOptions near = options;
    near.self_report_dist = 9.0;
    EXPECT_FALSE(DecideSay(ctx, std::nullopt, near).has_value());
  }
  // Nobody of ours at the ball: no self report (self says the ball).
  w.teammates.back().pos = {20.0, 0.0};
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(DecodeSay(*DecideSay(ctx, std::nullopt, options))->kind, SayMessage::Kind::kBall);
  }
}

TEST_F(SkillsTest, SelfReportNamesTheOpponentsNearTheBallAlsoWhileATeammateReceives) {
  SayOptions near_self;  // self reports within 35 m (the default)
  SayOptions near_ball;
  near_ball.self_report_near_ball = true;
  // Self 10 m from the ball; teammate 8 has it at his feet.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  w.cycle = 101;
  w.teammates.push_back(Player(true, 8, {10.5, 0.0}));
  w.opponents.push_back(Player(false, 3, {3.0, 0.0}));
  w.opponents.push_back(Player(false, 4, {5.0, 5.0}));
  w.opponents.push_back(Player(false, 6, {12.0, 2.0}));
  w.opponents.push_back(Player(false, 9, {9.0, -1.5}));
  {
    DecisionContext ctx(w, models_);
    auto mine = DecodeSay(*DecideSay(ctx, std::nullopt, near_self));
    ASSERT_TRUE(mine.ok());
    ASSERT_EQ(mine->kind, SayMessage::Kind::kSelf);
    ASSERT_EQ(mine->num_opponents, 2);
    EXPECT_EQ(mine->opponents[0].unum, 3);
    EXPECT_EQ(mine->opponents[1].unum, 4);
    auto theirs = DecodeSay(*DecideSay(ctx, std::nullopt, near_ball));
    ASSERT_TRUE(theirs.ok());
    ASSERT_EQ(theirs->kind, SayMessage::Kind::kSelf);
    EXPECT_NEAR(theirs->sender_pos.x, 0.0, kSaySelfPosStep);
    ASSERT_EQ(theirs->num_opponents, 2);
    EXPECT_EQ(theirs->opponents[0].unum, 9);
    EXPECT_EQ(theirs->opponents[1].unum, 6);
  }
  // A pass on its way to 8 (the ball not seen now, so self would not say
  // it); the opponents far from its path, 3 and 4 nearer self, 6 and 9
  // nearer where 8 receives it.
  w.ball.pos = {4.0, 0.0};
  w.ball.vel = {2.0, 0.0};
  w.ball.pos_count = 1;
  w.teammates.back().pos = {16.0, 0.0};
  w.opponents[0].pos = {-3.0, 12.0};
  w.opponents[1].pos = {0.0, -12.0};
  w.opponents[2].pos = {20.0, 13.0};
  w.opponents[3].pos = {17.0, -12.0};
  {
    DecisionContext ctx(w, models_);
    ASSERT_EQ(ctx.intercept().fastest_teammate(), 0);
    ASSERT_LT(ctx.intercept().teammate_cycles(), ctx.intercept().opponent_cycles());
    auto said = DecodeSay(*DecideSay(ctx, std::nullopt, near_ball));
    ASSERT_TRUE(said.ok());
    ASSERT_EQ(said->kind, SayMessage::Kind::kSelf);
    ASSERT_EQ(said->num_opponents, 2);
    EXPECT_EQ(said->opponents[0].unum, 9);
    EXPECT_EQ(said->opponents[1].unum, 6);
    // Without the option nobody is at the ball: no self report.
    auto plain = DecideSay(ctx, std::nullopt, near_self);
    EXPECT_TRUE(!plain.has_value() || DecodeSay(*plain)->kind != SayMessage::Kind::kSelf);
  }
  // Self sees the ball now and no teammate is nearer it: self says the ball.
  w.ball.pos_count = 0;
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(DecodeSay(*DecideSay(ctx, std::nullopt, near_ball))->kind, SayMessage::Kind::kBall);
  }
  // An opponent gets there first: no report for the receiver.
  w.ball.pos_count = 1;
  w.opponents[3].pos = {10.0, -1.0};
  {
    DecisionContext ctx(w, models_);
    ASSERT_LE(ctx.intercept().opponent_cycles(), ctx.intercept().teammate_cycles());
    auto said = DecideSay(ctx, std::nullopt, near_ball);
    EXPECT_TRUE(!said.has_value() || DecodeSay(*said)->kind != SayMessage::Kind::kSelf);
  }
}

TEST_F(SkillsTest, AttentionGoesToTheTeammateAtTheBall) {
  SayOptions options;  // attend_ball_holder (the default)
  SayOptions off;
  off.attend_ball_holder = false;
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  w.teammates.push_back(Player(true, 8, {10.5, 0.0}));
  w.teammates.push_back(Player(true, 9, {11.5, 0.0}));
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(DecideAttention(ctx, options), std::optional<int>(8));
    EXPECT_FALSE(DecideAttention(ctx, off).has_value());
  }
  // Not seen for 4 cycles: 9 is the one at the ball we know.
  w.teammates[0].pos_count = 4;
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(DecideAttention(ctx, options), std::optional<int>(9));
  }
  // Self at the ball: attention off.
  w.self.pos = {10.2, 0.0};
  {
    DecisionContext ctx(w, models_);
    EXPECT_EQ(DecideAttention(ctx, options), std::optional<int>(0));
  }
}

TEST_F(SkillsTest, FocusGoesToTheNextBallWithinTheLimits) {
  // Ball 20 m ahead, 5 m to the left, rolling +x; self still, facing 0,
  // neck 10, focus 3 m / -5 deg now; the neck turns by -10 this cycle.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {20.0, 5.0}, {1.0, 0.0});
  w.self.neck = 10.0;
  w.self.focus_dist = 3.0;
  w.self.focus_dir = -5.0;
  PlayerCommands cmds;
  cmds.body = TurnCmd{0.0};
  cmds.turn_neck = -10.0;
  DecisionContext ctx(w, models_);
  std::optional<ChangeFocusCmd> f = DecideFocus(ctx, cmds, ViewWidthCmd::kNormal);
  ASSERT_TRUE(f.has_value());
  const Vector2D next(21.0, 5.0);
  EXPECT_NEAR(3.0 + f->distance, next.Length(), 1e-9);
  EXPECT_NEAR(-5.0 + f->direction, next.Angle(), 1e-9);  // face 0 after the neck turn

  // Farther than 40 m: the server's limit; to the side beyond the view
  // cone: its edge (normal view, +-60 deg).
  w.ball.pos = Vector2D(10.0, 60.0);
  w.ball.vel = Vector2D();
  DecisionContext side(w, models_);
  f = DecideFocus(side, cmds, ViewWidthCmd::kNormal);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(3.0 + f->distance, 40.0, 1e-9);
  EXPECT_NEAR(-5.0 + f->direction, 60.0, 1e-9);

  // Already there: nothing to send; not localized or disabled: nothing.
  w.self.focus_dist = 40.0;
  w.self.focus_dir = 60.0;
  DecisionContext there(w, models_);
  EXPECT_FALSE(DecideFocus(there, cmds, ViewWidthCmd::kNormal).has_value());
  w.self.focus_dist = 0.0;
  w.self.localized = false;
  DecisionContext lost(w, models_);
  EXPECT_FALSE(DecideFocus(lost, cmds, ViewWidthCmd::kNormal).has_value());
  w.self.localized = true;
  FocusOptions off;
  off.enabled = false;
  DecisionContext disabled(w, models_);
  EXPECT_FALSE(DecideFocus(disabled, cmds, ViewWidthCmd::kNormal, off).has_value());
}

TEST_F(SkillsTest, LookFirstOncePerPossessionAndTowardTheStalest) {
  // Self holds the ball at (0, 0) facing their goal; opponent 6 unseen for
  // 4 cycles 8 m to the left, opponent 4 unseen for 7 cycles 9 m behind
  // (beyond the neck's reach): both are targets, the body turns toward the
  // stalest. One look a possession; a new possession after reset_cycles.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  PlayerState left = Player(false, 6, {0.0, 8.0});
  left.pos_count = 4;
  PlayerState behind = Player(false, 4, {-9.0, 0.0});
  behind.pos_count = 7;
  w.opponents = {left, behind};
  LookFirstOptions options;
  options.max_looks = 1;
  LookFirst look(options);
  std::optional<LookFirstStep> step = look.Step(DecisionContext(w, models_), 30.0);
  ASSERT_TRUE(step.has_value());
  EXPECT_EQ(step->look.size(), 2u);
  EXPECT_NEAR(step->face.x, -9.0, 1e-9);  // toward the one behind
  w.cycle += 1;
  EXPECT_FALSE(look.Step(DecisionContext(w, models_), 30.0).has_value());
  w.cycle += options.reset_cycles + 1;
  // Only the one to the left is stale now: the neck reaches him, the body
  // keeps facing their goal.
  w.opponents[1].pos_count = 0;
  step = look.Step(DecisionContext(w, models_), 30.0);
  ASSERT_TRUE(step.has_value());
  ASSERT_EQ(step->look.size(), 1u);
  EXPECT_GT(step->face.x, 50.0);
  // Too far from the ball, or seen too recently: nothing to look at.
  w.cycle += options.reset_cycles + 1;
  w.opponents[0].pos = {0.0, 13.0};
  EXPECT_FALSE(look.Step(DecisionContext(w, models_), 30.0).has_value());
  w.cycle += options.reset_cycles + 1;
  w.opponents[0].pos = {0.0, 8.0};
  w.opponents[0].pos_count = 2;
  EXPECT_FALSE(look.Step(DecisionContext(w, models_), 30.0).has_value());
  // In their penalty area: no look either.
  w.cycle += options.reset_cycles + 1;
  w.opponents[0].pos_count = 4;
  w.self.pos = {40.0, 0.0};
  w.ball.pos = {40.6, 0.0};
  w.opponents[0].pos = {40.0, 8.0};
  w.opponents[1].pos = {10.0, 0.0};
  EXPECT_FALSE(look.Step(DecisionContext(w, models_), 30.0).has_value());
}

TEST_F(SkillsTest, ViewAfterAKickThatKeepsTheBallIsFreeToLookAway) {
  // The ball at the feet, moving; an opponent unseen for 8 cycles 10 m to
  // the left. After a kick the ball is kept in view (it leaves) -- unless
  // the caller says the kick keeps it at the feet (HoldBall's touch).
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.7, 0.0}, {0.3, 0.0});
  w.ball.pos_count = 1;
  PlayerState o = Player(false, 9, {0.0, 10.0});
  o.pos_count = 8;
  w.opponents.push_back(o);
  DecisionContext ctx(w, models_);
  ViewOptions options;
  auto face = [&](const std::optional<Vector2D>& kicked) {
    ViewControl view(options);
    PlayerCommands cmds;
    cmds.body = KickCmd{20.0, 180.0};
    view.Apply(ctx, {}, &cmds, kicked);
    EXPECT_TRUE(cmds.turn_neck.has_value());
    return w.self.body + w.self.neck + cmds.turn_neck.value_or(0.0);
  };
  EXPECT_LT(std::fabs(face(std::nullopt)), 30.0);        // the ball
  EXPECT_GT(face(Vector2D(-0.2, 0.0)), 60.0);            // kept: the opponent
  EXPECT_LT(std::fabs(face(Vector2D(2.5, 0.0))), 30.0);  // kicked away: the ball
}

}  // namespace
}  // namespace ss2d
