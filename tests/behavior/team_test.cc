// The team parts: formation, set-play takers, goalie, marking, support,
// and the rule-based on-ball planner.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "service/behavior/skills/decision_context.h"
#include "service/behavior/strategy_config.h"
#include "service/behavior/strategy_factory.h"
#include "service/behavior/team/chain_on_ball_planner.h"
#include "service/behavior/team/channel_guard.h"
#include "service/behavior/team/cutback_support.h"
#include "service/behavior/team/defensive_assigner.h"
#include "service/behavior/team/dynamic_formation.h"
#include "service/behavior/team/goalie.h"
#include "service/behavior/team/off_ball_movement.h"
#include "service/behavior/team/press_policy.h"
#include "service/behavior/team/rule_based_planner.h"
#include "service/behavior/team/set_play.h"
#include "service/physics/tackle_and_catch.h"
#include "tests/behavior/behavior_test_util.h"

namespace ss2d {
namespace {

using testing_util::DefaultParams;
using testing_util::Player;
using testing_util::PlayOn;

TEST(DynamicFormationTest, StaysOnsideInsideThePitchAndClearOfTheirSetPlays) {
  const MatchParams mp = DefaultParams();
  DynamicFormation f;
  const double margin = f.options().offside_margin;
  for (double bx = -50.0; bx <= 50.0; bx += 10.0) {
    for (double by = -30.0; by <= 30.0; by += 15.0) {
      for (double line : {0.0, 10.0, 25.0, 40.0}) {
        for (TeamPhase phase : {TeamPhase::kAttack, TeamPhase::kDefend, TeamPhase::kContested}) {
          WorldState w = PlayOn(2, {0.0, 0.0}, 0.0, {bx, by});
          w.offside_line_x = std::max(line, bx);
          for (int u = 2; u <= 11; ++u) {
            const Vector2D h = f.Home(u, w, phase, mp.server);
            EXPECT_LE(h.x, w.offside_line_x - margin + 1e-9) << "unum " << u;
            EXPECT_LE(std::fabs(h.x), 52.5);
            EXPECT_LE(std::fabs(h.y), 34.0);
          }
          w.play_mode = PlayMode{GameMode::kKickIn, ModeSide::kTheirs};
          for (int u = 2; u <= 11; ++u) {
            EXPECT_GE(f.Home(u, w, phase, mp.server).Dist(w.ball.pos), 9.15) << "unum " << u;
          }
        }
      }
    }
  }
}

TEST(DynamicFormationTest, BackLineGoalSideOfTheBallWhenDefending) {
  const MatchParams mp = DefaultParams();
  DynamicFormation f;
  WorldState w = PlayOn(2, {0.0, 0.0}, 0.0, {-20.0, 5.0});
  for (int u = 2; u <= 5; ++u) {
    EXPECT_LT(f.Home(u, w, TeamPhase::kDefend, mp.server).x, w.ball.pos.x);
  }
  // Kick-off positions: our half, outside the circle except the taker.
  for (int u = 1; u <= 11; ++u) {
    const Vector2D p = f.KickOffPosition(u, /*our_kickoff=*/false, mp.server);
    EXPECT_LT(p.x, 0.0);
    EXPECT_GE(p.Length(), mp.server.center_circle_r);
  }
  EXPECT_LT(f.KickOffPosition(DynamicFormation::kKickOffTaker, true, mp.server).Length(), 1.0);
}

TEST(SetPlayTest, TakerIsTheNearestFieldPlayerOrTheGoalie) {
  WorldState w = PlayOn(7, {10.0, 30.0}, 0.0, {15.0, 34.0});
  w.play_mode = PlayMode{GameMode::kKickIn, ModeSide::kOurs};
  w.teammates.push_back(Player(true, 9, {14.0, 32.0}));
  w.teammates.push_back(Player(true, 11, {20.0, 25.0}));
  w.teammates.push_back(Player(true, 1, {-50.0, 0.0}));
  SetPlay sp;
  EXPECT_EQ(sp.SelectTaker(w), 9);
  EXPECT_FALSE(sp.SelfIsTaker(w));
  // Equal distance: the lower unum.
  w.teammates[0].pos = Vector2D(15.0, 34.0) + (Vector2D(10.0, 30.0) - Vector2D(15.0, 34.0));
  EXPECT_EQ(sp.SelectTaker(w), 7);
  w.play_mode = PlayMode{GameMode::kGoalKick, ModeSide::kOurs};
  EXPECT_EQ(sp.SelectTaker(w), 1);
  w.play_mode = PlayMode{GameMode::kKickOff, ModeSide::kOurs};
  EXPECT_EQ(sp.SelectTaker(w), DynamicFormation::kKickOffTaker);
  // Waits for the positioning, kicks at the latest after max_wait.
  w.play_mode = PlayMode{GameMode::kKickIn, ModeSide::kOurs};
  EXPECT_FALSE(sp.ReadyToKick(w, 3));
  EXPECT_TRUE(sp.ReadyToKick(w, sp.options().wait_cycles));
}

class GoalieTest : public ::testing::Test {
 protected:
  MatchParams mp_ = DefaultParams();
  SkillModels models_{mp_};
  Goalie goalie_;
  RuleBasedOnBallPlanner planner_;
  OnBallExecutor executor_;
  StaminaPolicy stamina_;
};

TEST_F(GoalieTest, CatchesABallInThePenaltyArea) {
  WorldState w = PlayOn(1, {-50.0, 0.0}, 30.0, {-49.2, 0.3}, {-0.5, 0.0});
  w.opponents.push_back(Player(false, 9, {-44.0, 1.0}));
  DecisionContext ctx(w, models_);
  std::optional<KickReport> kick;
  const BodyCmd cmd = goalie_.Decide(ctx, 10, false, planner_, executor_, stamina_, &kick);
  ASSERT_TRUE(std::holds_alternative<CatchCmd>(cmd));
  const double dir = std::get<CatchCmd>(cmd).direction;
  EXPECT_GE(CatchProbability(mp_.server, mp_.Type(0), w.self.pos, w.self.body, dir, w.ball.pos),
            0.9);
}

TEST_F(GoalieTest, NoCatchAfterATeammatesKickOrOutsideTheArea) {
  WorldState w = PlayOn(1, {-50.0, 0.0}, 0.0, {-49.2, 0.3});
  DecisionContext ctx(w, models_);
  std::optional<KickReport> kick;
  const BodyCmd back_pass =
      goalie_.Decide(ctx, 10, /*teammate_kicked_last=*/true, planner_, executor_, stamina_, &kick);
  EXPECT_FALSE(std::holds_alternative<CatchCmd>(back_pass));
  EXPECT_TRUE(std::holds_alternative<KickCmd>(back_pass));  // clears it instead
  WorldState out = PlayOn(1, {-34.0, 0.0}, 0.0, {-33.2, 0.0});
  DecisionContext ctx_out(out, models_);
  EXPECT_FALSE(goalie_.CatchNow(ctx_out, false).has_value());
}

TEST_F(GoalieTest, MovesAfterTheCatchThenKicksOnce) {
  WorldState w = PlayOn(1, {-50.0, 0.0}, 0.0, {-49.4, 0.0});
  w.play_mode = PlayMode{GameMode::kFreeKick, ModeSide::kOurs};
  w.teammates.push_back(Player(true, 4, {-30.0, -20.0}));
  DecisionContext ctx(w, models_);
  std::optional<KickReport> kick;
  const BodyCmd first = goalie_.Decide(ctx, 0, false, planner_, executor_, stamina_, &kick);
  ASSERT_TRUE(std::holds_alternative<MoveCmd>(first));
  const Vector2D spot = std::get<MoveCmd>(first).pos;
  EXPECT_LT(spot.x, -36.0);
  EXPECT_LT(std::fabs(spot.y), 20.16);
  // Later in the mode: a kick.
  WorldState later = w;
  later.cycle += 30;
  later.self.pos = spot;
  later.ball.pos = spot + Vector2D(0.5, 0.0);
  DecisionContext ctx2(later, models_);
  const BodyCmd kick_cmd = goalie_.Decide(ctx2, 30, false, planner_, executor_, stamina_, &kick);
  EXPECT_TRUE(std::holds_alternative<KickCmd>(kick_cmd));
  EXPECT_TRUE(kick.has_value());
}

TEST_F(GoalieTest, GuardsOnTheBisectorOfThePostsAngle) {
  const Vector2D ball(-30.0, 15.0);
  const Vector2D g = goalie_.GuardSpot(ball, mp_.server);
  const double post = mp_.server.goal_width * 0.5;
  const double to_low = (Vector2D(-52.5, -post) - ball).Angle();
  const double to_high = (Vector2D(-52.5, post) - ball).Angle();
  const double to_goalie = (g - ball).Angle();
  // Equal angles to both posts seen from the ball.
  EXPECT_NEAR(AngleDiff(to_goalie, to_low), -AngleDiff(to_goalie, to_high), 0.5);
  EXPECT_GT(g.x, -52.5 + 2.5);  // advanced off the line
  EXPECT_LT(g.x, -52.5 + 10.0);
  // Not on the ball--centre line when the ball is wide (that leaves the
  // near post open).
  const Vector2D goal(-52.5, 0.0);
  EXPECT_GT(std::fabs((g - goal).Cross(ball - goal)) / (ball - goal).Length(), 0.3);
}

TEST_F(GoalieTest, StaysHomeForABallTheirForwardTakesFirst) {
  // A pass rolls toward our goal; their forward stands on its path 8 m
  // out of the box and gets it within two cycles; the goalie, at its guard
  // spot for that forward, would need several.
  WorldState w = PlayOn(1, {-47.5, 0.0}, 90.0, {-26.0, 0.5}, {-2.2, -0.1});
  w.opponents.push_back(Player(false, 9, {-30.5, 0.3}, 0.0));
  GoalieOptions old_options;
  old_options.shot_chase_lead = 100;
  GoalieOptions options;
  options.shot_chase_lead = 0;
  options.guard_their_ball_point = true;
  DecisionContext ctx(w, models_);
  ASSERT_TRUE(Goalie(options).ShotOnGoal(ctx));
  std::optional<KickReport> kick;
  // Before: out to the ball (a full dash towards +x).
  const BodyCmd chase =
      Goalie(old_options).Decide(ctx, 10, false, planner_, executor_, stamina_, &kick);
  // Now: it stays where it guards the forward's ball point (body 90 is
  // square to that line: no dash towards the ball).
  const BodyCmd stay = Goalie(options).Decide(ctx, 10, false, planner_, executor_, stamina_, &kick);
  const auto out_dash = [](const BodyCmd& c, double body) {
    const DashCmd* d = std::get_if<DashCmd>(&c);
    if (d == nullptr) return 0.0;
    return d->power * std::cos((body + d->direction) * M_PI / 180.0);
  };
  const auto turned_out = [](const BodyCmd& c) {
    const TurnCmd* t = std::get_if<TurnCmd>(&c);
    return t != nullptr && std::fabs(AngleDiff(90.0 + t->moment, 0.0)) < 30.0;
  };
  EXPECT_TRUE(out_dash(chase, 90.0) > 50.0 || turned_out(chase));
  EXPECT_LT(out_dash(stay, 90.0), 30.0);
  EXPECT_FALSE(turned_out(stay));
}

TEST_F(GoalieTest, StandsSquareToTheBallLineAtTheGuardSpot) {
  const Vector2D ball(-30.0, 10.0);
  const Vector2D spot = goalie_.GuardSpot(ball, mp_.server);
  // Facing the ball at the spot: turns to the perpendicular.
  const double to_ball = (ball - spot).Angle();
  WorldState w = PlayOn(1, spot, to_ball, ball);
  DecisionContext ctx(w, models_);
  std::optional<KickReport> kick;
  const BodyCmd cmd = goalie_.Decide(ctx, 10, false, planner_, executor_, stamina_, &kick);
  const TurnCmd* t = std::get_if<TurnCmd>(&cmd);
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(std::fabs(AngleDiff(to_ball + t->moment, to_ball)), 90.0, 1.0);
  // Already square: no turn.
  WorldState sq = PlayOn(1, spot, to_ball + 95.0, ball);
  DecisionContext ctx_sq(sq, models_);
  const BodyCmd cmd2 = goalie_.Decide(ctx_sq, 10, false, planner_, executor_, stamina_, &kick);
  ASSERT_TRUE(std::holds_alternative<TurnCmd>(cmd2));
  EXPECT_NEAR(std::get<TurnCmd>(cmd2).moment, 0.0, 1e-9);
}

TEST_F(GoalieTest, RunsAtAShotOnGoalEvenWhenADefenderIsNearer) {
  WorldState w = PlayOn(1, {-49.0, 0.0}, 90.0, {-40.0, 6.0});
  w.ball.vel = (Vector2D(-52.5, 1.0) - w.ball.pos).WithLength(2.5);
  // A defender nearer the ball's path (the old rule left it to him).
  w.teammates.push_back(Player(true, 2, {-43.0, 4.5}));
  w.opponents.push_back(Player(false, 9, {-38.0, 7.0}));
  DecisionContext ctx(w, models_);
  EXPECT_TRUE(goalie_.ShotOnGoal(ctx));
  std::optional<KickReport> kick;
  const BodyCmd cmd = goalie_.Decide(ctx, 10, false, planner_, executor_, stamina_, &kick);
  EXPECT_EQ(std::get_if<CatchCmd>(&cmd), nullptr);
  // It moves (dash or turn toward the path), not toward the guard spot.
  EXPECT_TRUE(std::holds_alternative<DashCmd>(cmd) || std::holds_alternative<TurnCmd>(cmd));
  // A ball going wide is no shot.
  WorldState wide = w;
  wide.ball.vel = (Vector2D(-52.5, 15.0) - w.ball.pos).WithLength(2.5);
  DecisionContext ctx_wide(wide, models_);
  EXPECT_FALSE(goalie_.ShotOnGoal(ctx_wide));
}

// The formation before session 14: no midfield screen, no narrowing.
DynamicFormationOptions OldShape() {
  DynamicFormationOptions o;
  o.holding_mid_gap = 0.0;
  o.mid_gap = 0.0;
  o.back_narrow_min = 1.0;
  o.mid_narrow_min = 1.0;
  return o;
}

// With holding_mid_gap / mid_gap the midfield screens in front of the back
// line while they attack from x -26.6 (match 8: the holding midfielder's
// home was 3.4 m behind the line).
TEST(DynamicFormationTest, MidfieldScreensInFrontOfTheBackLine) {
  const MatchParams mp = DefaultParams();
  const ServerParam& sp = mp.server;
  WorldState w = PlayOn(6, {-40.0, 0.0}, 0.0, {-26.6, -11.1});
  const DynamicFormation plain(OldShape());
  const double line = plain.BackLineX(w, TeamPhase::kDefend);
  EXPECT_LT(plain.Home(6, w, TeamPhase::kDefend, sp).x, line);  // the old shape
  DynamicFormationOptions o = OldShape();
  o.holding_mid_gap = 4.0;
  o.mid_gap = 7.0;
  const DynamicFormation screen(o);
  EXPECT_DOUBLE_EQ(screen.BackLineX(w, TeamPhase::kDefend), line);
  EXPECT_GE(screen.Home(6, w, TeamPhase::kDefend, sp).x, line + 4.0 - 1e-9);
  EXPECT_GE(screen.Home(7, w, TeamPhase::kDefend, sp).x, line + 7.0 - 1e-9);
  EXPECT_GE(screen.Home(8, w, TeamPhase::kDefend, sp).x, line + 7.0 - 1e-9);
  // The backs do not move.
  EXPECT_DOUBLE_EQ(screen.Home(2, w, TeamPhase::kDefend, sp).x,
                   plain.Home(2, w, TeamPhase::kDefend, sp).x);
  // A ball wide and deeper than the screen (a cut-back from the by-line):
  // the midfield still holds the edge of the box.
  w.ball.pos = Vector2D(-47.0, 18.0);
  const double deep_line = screen.BackLineX(w, TeamPhase::kDefend);
  EXPECT_GE(screen.Home(6, w, TeamPhase::kDefend, sp).x, deep_line + 4.0 - 1e-9);
  EXPECT_LT(plain.Home(6, w, TeamPhase::kDefend, sp).x, deep_line + 4.0);
}

// Attack support: with the ball at their by-line the forwards stand in the
// box and the midfield behind them (session 11: our winger there had
// nobody within 20 m), but only while we attack, and never offside.
TEST(DynamicFormationTest, AttackSupportBringsTheFrontIntoTheBox) {
  const MatchParams mp = DefaultParams();
  const ServerParam& sp = mp.server;
  WorldState w = PlayOn(11, {50.0, 22.0}, 0.0, {50.0, 22.0});
  w.offside_line_x = 50.0;
  DynamicFormationOptions off;
  off.attack_support_min_ball_x = 60.0;  // beyond the pitch
  const DynamicFormation plain(off);
  DynamicFormationOptions o;
  o.attack_support_min_ball_x = 0.0;
  o.attack_mid_ahead = -8.0;  // the midfield too (the default keeps it)
  o.attack_dm_ahead = -18.0;
  const DynamicFormation support(o);
  for (int u : {9, 10}) {
    EXPECT_LT(plain.Home(u, w, TeamPhase::kAttack, sp).x, 36.0) << u;  // the old shape
    EXPECT_NEAR(support.Home(u, w, TeamPhase::kAttack, sp).x, o.attack_front_max_x, 1e-9) << u;
  }
  for (int u : {7, 8}) {
    EXPECT_NEAR(support.Home(u, w, TeamPhase::kAttack, sp).x, o.attack_mid_max_x, 1e-9) << u;
  }
  EXPECT_NEAR(support.Home(6, w, TeamPhase::kAttack, sp).x, o.attack_dm_max_x, 1e-9);
  // The backs and the goalie do not move; nor does anybody in defence.
  for (int u : {1, 2, 3, 4, 5}) {
    EXPECT_DOUBLE_EQ(support.Home(u, w, TeamPhase::kAttack, sp).x,
                     plain.Home(u, w, TeamPhase::kAttack, sp).x)
        << u;
  }
  for (int u = 1; u <= 11; ++u) {
    EXPECT_DOUBLE_EQ(support.Home(u, w, TeamPhase::kDefend, sp).x,
                     plain.Home(u, w, TeamPhase::kDefend, sp).x)
        << u;
  }
  // Onside still rules: a deep offside line holds the forwards behind it.
  w.offside_line_x = 40.0;
  EXPECT_LE(support.Home(10, w, TeamPhase::kAttack, sp).x, 40.0 - o.offside_margin + 1e-9);
  // Level with a ball in midfield.
  w.ball.pos = Vector2D(20.0, 0.0);
  w.offside_line_x = 40.0;
  EXPECT_NEAR(support.Home(10, w, TeamPhase::kAttack, sp).x, 20.0 + o.attack_front_ahead, 1e-9);
}

TEST(DynamicFormationTest, BackLineStepsUpBehindTheBall) {
  const MatchParams mp = DefaultParams();
  DynamicFormation f;
  for (double bx : {-25.0, -10.0, 0.0, 10.0}) {
    WorldState w = PlayOn(2, {-36.0, -6.0}, 0.0, {bx, 0.0});
    for (int u : {2, 3, 4, 5}) {
      const Vector2D h = f.Home(u, w, TeamPhase::kDefend, mp.server);
      EXPECT_LE(h.x, bx - f.options().line_behind_ball + 1.0 + 1e-9) << u << " ball " << bx;
      EXPECT_GE(h.x, std::min(bx - f.options().max_line_gap, f.options().max_step_up_line_x) - 1e-9)
          << u << " ball " << bx;
    }
  }
}

TEST(DynamicFormationTest, BackFourNarrowsAsTheBallNearsOurGoal) {
  const MatchParams mp = DefaultParams();
  const ServerParam& sp = mp.server;
  const DynamicFormation plain(OldShape());
  DynamicFormationOptions o = OldShape();
  o.back_narrow_min = 0.5;
  o.mid_narrow_min = 0.75;
  const DynamicFormation narrow(o);
  auto width = [&](const DynamicFormation& f, double bx, std::initializer_list<int> unums) {
    const WorldState w = PlayOn(2, {-36.0, -6.0}, 0.0, {bx, 0.0});
    double lo = 1e9, hi = -1e9;
    for (int u : unums) {
      const double y = f.Home(u, w, TeamPhase::kDefend, sp).y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    return hi - lo;
  };
  // Off (1): the same width wherever the ball is. The defaults narrow.
  EXPECT_NEAR(width(plain, -40.0, {2, 3, 4, 5}), width(plain, 20.0, {2, 3, 4, 5}), 1e-9);
  const DynamicFormation defaults;
  EXPECT_LT(width(defaults, -40.0, {2, 3, 4, 5}), 0.6 * width(defaults, 20.0, {2, 3, 4, 5}));
  // Unchanged with the ball at or beyond narrow_start_x, halved at narrow_full_x and deeper,
  // half-way between.
  const double full = width(plain, 20.0, {2, 3, 4, 5});
  EXPECT_NEAR(width(narrow, 5.0, {2, 3, 4, 5}), full, 1e-9);
  EXPECT_NEAR(width(narrow, o.narrow_full_x, {2, 3, 4, 5}), 0.5 * full, 1e-9);
  EXPECT_NEAR(width(narrow, -45.0, {2, 3, 4, 5}), 0.5 * full, 1e-9);
  EXPECT_NEAR(width(narrow, 0.5 * o.narrow_full_x, {2, 3, 4, 5}), 0.75 * full, 1e-9);
  // The midfielders by their own factor; the forwards not at all.
  EXPECT_NEAR(width(narrow, -40.0, {7, 8}), 0.75 * width(plain, -40.0, {7, 8}), 1e-9);
  EXPECT_NEAR(width(narrow, -40.0, {9, 11}), width(plain, -40.0, {9, 11}), 1e-9);
  // The shape still shifts toward a ball out wide.
  const WorldState wide = PlayOn(2, {-36.0, -6.0}, 0.0, {-40.0, -25.0});
  EXPECT_LT(narrow.Home(5, wide, TeamPhase::kDefend, sp).y,
            plain.Home(5, wide, TeamPhase::kDefend, sp).y);
  EXPECT_LT(narrow.Home(5, wide, TeamPhase::kDefend, sp).y, 5.0);
}

// Each line's base x is an option: raising it raises that line's home by as
// much wherever no other rule (onside, the screen, the pitch) binds, and
// leaves the other lines where they were.
TEST(DynamicFormationTest, EachLineStandsWhereItsBaseSays) {
  const MatchParams mp = DefaultParams();
  const ServerParam& sp = mp.server;
  DynamicFormationOptions no_screen;
  no_screen.holding_mid_gap = 0.0;
  no_screen.mid_gap = 0.0;
  const DynamicFormation plain(no_screen);
  const DynamicFormation plain_screen;
  for (double bx : {-10.0, 0.0, 15.0}) {
    WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {bx, 3.0});
    w.offside_line_x = 50.0;
    for (TeamPhase phase : {TeamPhase::kAttack, TeamPhase::kContested, TeamPhase::kDefend}) {
      DynamicFormationOptions o = no_screen;
      o.mid_base_x += 6.0;
      o.wing_base_x += 8.0;
      o.forward_base_x += 8.0;
      const DynamicFormation up(o);
      for (int u : {7, 8}) {
        EXPECT_NEAR(up.Home(u, w, phase, sp).x, plain.Home(u, w, phase, sp).x + 6.0, 1e-9)
            << u << " ball " << bx;
      }
      for (int u : {9, 10, 11}) {
        EXPECT_NEAR(up.Home(u, w, phase, sp).x, plain.Home(u, w, phase, sp).x + 8.0, 1e-9)
            << u << " ball " << bx;
      }
      for (int u : {1, 2, 3, 4, 5, 6}) {
        EXPECT_DOUBLE_EQ(up.Home(u, w, phase, sp).x, plain.Home(u, w, phase, sp).x) << u;
      }
      // The back line moves with its base; the screen in front moves with it.
      DynamicFormationOptions b;
      b.back_line_base_x += 10.0;
      b.holding_mid_base_x += 10.0;
      const DynamicFormation high(b);
      const double line = high.BackLineX(w, phase);
      EXPECT_GE(line, plain_screen.BackLineX(w, phase) - 1e-9) << "ball " << bx;
      EXPECT_GE(high.Home(6, w, phase, sp).x, line + b.holding_mid_gap - 1e-9) << "ball " << bx;
    }
  }
  // With the ball at the centre spot and nothing binding, the back line
  // stands at its base (no phase shift when contested).
  WorldState c = PlayOn(2, {0.0, 0.0}, 0.0, {0.0, 0.0});
  c.offside_line_x = 50.0;
  DynamicFormationOptions b;
  b.back_line_base_x = -12.0;
  EXPECT_NEAR(DynamicFormation(b).BackLineX(c, TeamPhase::kContested), -12.0, 1e-9);
}

TEST(DefensiveAssignerTest, NearestFreeDefenderMarksTheMostDangerousOpponent) {
  const MatchParams mp = DefaultParams();
  WorldState w = PlayOn(2, {-36.0, -6.0}, 0.0, {-10.0, 0.0});
  w.opponents.push_back(Player(false, 9, {-38.0, -4.0}));
  w.opponents.push_back(Player(false, 10, {-30.0, 15.0}));
  TeamHomes homes{};
  for (int u = 1; u <= 11; ++u) homes[static_cast<size_t>(u)] = DynamicFormation::Base(u);
  ProximityAssigner a;
  const MarkAssignment m = a.Assign(w, homes, /*chaser_unum=*/6, mp.server);
  EXPECT_EQ(m.opponent[2], 0);   // CB 2 takes the striker near it
  EXPECT_EQ(m.opponent[6], -1);  // the chaser marks nobody
  EXPECT_LT(m.spot[2].Dist(Vector2D(-52.5, 0.0)), w.opponents[0].pos.Dist(Vector2D(-52.5, 0.0)));
  EXPECT_EQ(m.opponent[5], 1);
}

TEST(DefensiveAssignerTest, MarkSpotIsGoalSideAndOnThePassLane) {
  const MatchParams mp = DefaultParams();
  // Ball wide near our by-line, a receiver at the edge of the box.
  WorldState w = PlayOn(2, {-36.0, -6.0}, 0.0, {-49.0, 20.0});
  w.opponents.push_back(Player(false, 9, {-40.0, 5.0}));
  TeamHomes homes{};
  for (int u = 1; u <= 11; ++u) homes[static_cast<size_t>(u)] = DynamicFormation::Base(u);
  ProximityAssignerOptions o;
  o.cover_zones = false;
  const MarkAssignment m = ProximityAssigner(o).Assign(w, homes, /*chaser_unum=*/0, mp.server);
  int marker = 0;
  for (int u = 2; u <= 11; ++u) marker = m.opponent[static_cast<size_t>(u)] == 0 ? u : marker;
  ASSERT_GT(marker, 0);
  const Vector2D opp = w.opponents[0].pos;
  const Vector2D spot = m.spot[static_cast<size_t>(marker)];
  const Vector2D goal(-52.5, 0.0);
  EXPECT_NEAR(spot.Dist(opp), o.mark_dist, 1e-6);
  EXPECT_LT(spot.Dist(goal), opp.Dist(goal));              // goal-side
  EXPECT_LT(spot.Dist(w.ball.pos), opp.Dist(w.ball.pos));  // toward the passer
  // Nearer the ball--receiver line than the straight goal-side spot.
  const Vector2D straight = opp + (goal - opp).WithLength(o.mark_dist);
  auto lane_dist = [&](const Vector2D& p) {
    const Vector2D d = (opp - w.ball.pos).WithLength(1.0);
    return std::fabs((p - w.ball.pos).Cross(d));
  };
  EXPECT_LT(lane_dist(spot), lane_dist(straight));
}

TEST(DefensiveAssignerTest, CoversTheCutBackAndFarPostWhenTheBallIsWideAtOurByLine) {
  const MatchParams mp = DefaultParams();
  TeamHomes homes{};
  for (int u = 1; u <= 11; ++u) homes[static_cast<size_t>(u)] = DynamicFormation::Base(u);
  homes[2] = Vector2D(-44.0, 2.0);
  homes[3] = Vector2D(-44.0, 10.0);
  homes[5] = Vector2D(-42.0, 20.0);
  ProximityAssigner a;
  // Ball at the by-line on the right (y > 0), nobody in the zones.
  WorldState w = PlayOn(2, {-44.0, 2.0}, 0.0, {-49.0, 22.0});
  w.opponents.push_back(Player(false, 7, {-49.5, 22.5}));  // on the ball
  const std::vector<Vector2D> zones = a.Zones(w.ball.pos);
  ASSERT_EQ(zones.size(), 2u);
  EXPECT_GT(zones[0].x, -45.0);  // out in front of the goal area
  EXPECT_GE(zones[0].y, 0.0);    // toward the ball's side
  EXPECT_LT(zones[1].y, 0.0);    // far post: away from the ball
  const MarkAssignment m = a.Assign(w, homes, /*chaser_unum=*/5, mp.server);
  int covered = 0;
  for (int u = 2; u <= 11; ++u) {
    if (!m.zone[static_cast<size_t>(u)]) continue;
    ++covered;
    EXPECT_EQ(m.opponent[static_cast<size_t>(u)], -1);
    EXPECT_NE(u, 5);  // not the chaser
    EXPECT_TRUE(m.spot[static_cast<size_t>(u)].Dist(zones[0]) < 1e-9 ||
                m.spot[static_cast<size_t>(u)].Dist(zones[1]) < 1e-9);
  }
  EXPECT_EQ(covered, 2);
  // An opponent standing in the cut-back zone is marked, not zoned.
  WorldState w2 = w;
  w2.opponents.push_back(Player(false, 9, zones[0] + Vector2D(1.0, 0.0)));
  const MarkAssignment m2 = a.Assign(w2, homes, 5, mp.server);
  int zoned = 0;
  bool marked = false;
  for (int u = 2; u <= 11; ++u) {
    zoned += m2.zone[static_cast<size_t>(u)] ? 1 : 0;
    marked = marked || m2.opponent[static_cast<size_t>(u)] == 1;
  }
  EXPECT_EQ(zoned, 1);
  EXPECT_TRUE(marked);
  // Ball in midfield or central: no zones.
  EXPECT_TRUE(a.Zones({-20.0, 22.0}).empty());
  EXPECT_TRUE(a.Zones({-45.0, 3.0}).empty());
}

TEST(PressPolicyTest, SecondFastestBlocksTheDribbleLaneFastestChases) {
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  // An opponent on the ball in our half; #7 is next to it, self (#6) is
  // second, #2 far behind.
  const Vector2D ball(-20.0, 5.0);
  WorldState w = PlayOn(6, {-27.0, 2.0}, 0.0, ball);
  w.opponents.push_back(Player(false, 9, ball + Vector2D(0.4, 0.0)));
  w.teammates.push_back(Player(true, 7, {-19.0, 7.0}));
  w.teammates.push_back(Player(true, 2, {-40.0, -6.0}));
  DecisionContext ctx(w, models);
  PressPolicy press;
  ASSERT_EQ(press.Role(ctx), PressRole::kBlock);
  const Vector2D spot = press.BlockSpot(ctx);
  const Vector2D goal(-52.5, 0.0);
  // On the ball--goal line, goal-side of the ball, close to it.
  EXPECT_NEAR((spot - ball).Cross(goal - ball) / (goal - ball).Length(), 0.0, 0.5);
  EXPECT_LT(spot.x, ball.x);
  EXPECT_LT(spot.Dist(ball), 4.0);
  // The nearest chases; the third does nothing special.
  WorldState w7 = PlayOn(7, {-19.0, 7.0}, 0.0, ball);
  w7.opponents = w.opponents;
  w7.teammates.push_back(Player(true, 6, {-27.0, 2.0}));
  w7.teammates.push_back(Player(true, 2, {-40.0, -6.0}));
  DecisionContext ctx7(w7, models);
  EXPECT_EQ(press.Role(ctx7), PressRole::kChase);
  WorldState w2 = PlayOn(2, {-40.0, -6.0}, 0.0, ball);
  w2.opponents = w.opponents;
  w2.teammates.push_back(Player(true, 6, {-27.0, 2.0}));
  w2.teammates.push_back(Player(true, 7, {-19.0, 7.0}));
  DecisionContext ctx2(w2, models);
  EXPECT_EQ(press.Role(ctx2), PressRole::kNone);
  // Their ball deep in their half: no block.
  WorldState far = w;
  far.ball.pos = Vector2D(30.0, 5.0);
  far.opponents[0].pos = far.ball.pos + Vector2D(0.4, 0.0);
  far.self.pos = Vector2D(22.0, 2.0);
  far.teammates[0].pos = Vector2D(31.0, 7.0);
  DecisionContext ctx_far(far, models);
  EXPECT_EQ(press.Role(ctx_far), PressRole::kNone);
}

TEST(PressPolicyTest, WideBlockStandsDownTheLine) {
  // Their winger has the ball wide in our half at (-20, 26); #7 chases,
  // self (#5) blocks. By default the block spot is toward our goal centre;
  // with block_wide_min_abs_y it is toward (-52.5, 26 * block_wide_y_share):
  // nearer the touch line, between the ball and our by-line corner.
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  const Vector2D ball(-20.0, 26.0);
  WorldState w = PlayOn(5, {-27.0, 22.0}, 0.0, ball);
  w.opponents.push_back(Player(false, 11, ball + Vector2D(0.4, 0.0)));
  w.teammates.push_back(Player(true, 7, {-19.0, 24.5}));
  DecisionContext ctx(w, models);
  PressOptions wide;
  wide.block_wide_min_abs_y = 15.0;
  const PressPolicy central_press;
  const PressPolicy wide_press(wide);
  ASSERT_EQ(wide_press.Role(ctx), PressRole::kBlock);
  const Vector2D central = central_press.BlockSpot(ctx);
  const Vector2D down_line = wide_press.BlockSpot(ctx);
  const Vector2D aim(-52.5, 26.0 * wide.block_wide_y_share);
  EXPECT_NEAR((down_line - ball).Cross(aim - ball) / (aim - ball).Length(), 0.0, 1e-6);
  EXPECT_NEAR(down_line.Dist(ball), wide.block_dist, 1e-6);
  EXPECT_GT(down_line.y, central.y + 0.5);
  EXPECT_LT(down_line.x, ball.x);
  // A central ball: the same spot either way.
  WorldState mid = w;
  mid.ball.pos = Vector2D(-20.0, 5.0);
  mid.opponents[0].pos = mid.ball.pos + Vector2D(0.4, 0.0);
  DecisionContext ctx_mid(mid, models);
  EXPECT_LT(wide_press.BlockSpot(ctx_mid).Dist(central_press.BlockSpot(ctx_mid)), 1e-9);
}

// Their winger carries the ball down our touch line at 0.7 m/cycle; self
// (the chaser) stands goal-side, infield. With dribbler_speed the chaser
// runs to a point of his path ahead of him that it reaches first (farther
// toward our by-line than the intercept of the freely rolling ball);
// behind him, or off, or close to him, it intercepts.
TEST(PressPolicyTest, TheChaserMeetsTheDribblerOnHisPath) {
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  const Vector2D holder(-25.0, -29.0);
  WorldState w = PlayOn(4, {-30.0, -22.0}, -90.0, holder + Vector2D(-0.5, 0.0));
  w.ball.vel = Vector2D(-0.7, 0.0);
  PlayerState winger = Player(false, 10, holder, 180.0);
  winger.vel = Vector2D(-0.7, 0.0);
  winger.vel_count = 0;
  w.opponents.push_back(winger);
  DecisionContext ctx(w, models);
  ASSERT_EQ(ctx.TheirCycles(), 0);
  EXPECT_FALSE(PressPolicy().DribblerPathSpot(ctx).has_value());  // off by default
  PressOptions o;
  o.dribbler_speed = 0.7;
  const PressPolicy press(o);
  const std::optional<Vector2D> spot = press.DribblerPathSpot(ctx);
  ASSERT_TRUE(spot.has_value());
  EXPECT_NEAR(spot->y, holder.y, 1e-6);  // on his line
  EXPECT_LT(spot->x, holder.x - 1.0);    // ahead of him
  // Self reaches it no later than he does.
  const InterceptResult r =
      models.intercept().Estimate(SelfInterceptPlayer(w), BallKinematics{*spot, Vector2D()});
  ASSERT_TRUE(r.reachable());
  EXPECT_LE(r.cycles, static_cast<int>(std::lround((holder.x - spot->x) / 0.7)));
  // Ahead of the free ball's intercept point.
  EXPECT_LT(spot->x, ctx.intercept().self().ball_pos.x);
  // Far behind him: no point of his path is reached first.
  WorldState behind = w;
  behind.self.pos = Vector2D(-5.0, -22.0);
  DecisionContext ctx_behind(behind, models);
  EXPECT_FALSE(press.DribblerPathSpot(ctx_behind).has_value());
  // Next to him: intercept (and tackle).
  WorldState close = w;
  close.self.pos = holder + Vector2D(-1.0, 1.0);
  DecisionContext ctx_close(close, models);
  EXPECT_FALSE(press.DribblerPathSpot(ctx_close).has_value());
  // A free ball (nobody of theirs controls it): intercept.
  WorldState free_ball = w;
  free_ball.opponents[0].pos = holder + Vector2D(6.0, 0.0);
  DecisionContext ctx_free(free_ball, models);
  ASSERT_GT(ctx_free.TheirCycles(), 0);
  EXPECT_FALSE(press.DribblerPathSpot(ctx_free).has_value());
}

// In the central shooting zone near our box the second fastest blocks the
// shot lane when shot_zone_abs_y is set; wide of it, or with it off, it
// does not.
TEST(PressPolicyTest, ShotZoneBlockStandsInTheShotLane) {
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  const Vector2D ball(-39.0, 3.0);
  WorldState w = PlayOn(3, {-45.0, 1.0}, 0.0, ball);
  w.opponents.push_back(Player(false, 9, ball + Vector2D(0.4, 0.0)));
  w.teammates.push_back(Player(true, 6, {-38.0, 4.5}));  // next to the ball: chases
  w.teammates.push_back(Player(true, 2, {-44.0, -8.0}));
  DecisionContext ctx(w, models);
  EXPECT_EQ(PressPolicy().Role(ctx), PressRole::kNone);  // off by default
  PressOptions o;
  o.shot_zone_abs_y = 12.0;
  PressPolicy press(o);
  ASSERT_EQ(press.Role(ctx), PressRole::kBlock);
  const Vector2D spot = press.BlockSpot(ctx);
  const Vector2D goal(-52.5, 0.0);
  EXPECT_NEAR((spot - ball).Cross(goal - ball) / (goal - ball).Length(), 0.0, 0.5);
  EXPECT_LT(spot.x, ball.x);
  // Wide of the zone (near the by-line): the defenders mark instead.
  WorldState wide = w;
  wide.ball.pos = Vector2D(-39.0, 20.0);
  wide.opponents[0].pos = wide.ball.pos + Vector2D(0.4, 0.0);
  wide.teammates[0].pos = Vector2D(-38.0, 21.5);
  wide.self.pos = Vector2D(-45.0, 15.0);
  DecisionContext ctx_wide(wide, models);
  EXPECT_EQ(press.Role(ctx_wide), PressRole::kNone);
  // Inside the goal area (below shot_zone_min_x): no block either.
  WorldState deep = w;
  deep.ball.pos = Vector2D(-49.0, 2.0);
  deep.opponents[0].pos = deep.ball.pos + Vector2D(0.4, 0.0);
  deep.teammates[0].pos = Vector2D(-48.5, 3.0);
  DecisionContext ctx_deep(deep, models);
  EXPECT_EQ(press.Role(ctx_deep), PressRole::kNone);
}

TEST(PressPolicyTest, AStaleTeammateDoesNotTakeTheChaseFromSelf) {
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  const Vector2D ball(-15.0, 0.0);
  WorldState w = PlayOn(7, {-20.0, 0.0}, 0.0, ball);
  w.opponents.push_back(Player(false, 9, ball + Vector2D(0.4, 0.0)));
  w.teammates.push_back(Player(true, 6, {-18.0, 1.0}));  // nearer, seen now
  PressPolicy press;
  DecisionContext fresh(w, models);
  EXPECT_NE(press.Role(fresh), PressRole::kChase);
  WorldState old = w;
  old.teammates[0].pos_count = 8;  // seen 8 cycles ago
  DecisionContext stale(old, models);
  EXPECT_GT(stale.TeammateCycles(0, 0.5), fresh.TeammateCycles(0, 0.5));
  EXPECT_EQ(press.Role(stale), PressRole::kChase);
}

TEST(SupportTest, MovesOutOfABlockedLaneAndStaysOnside) {
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  WorldState w = PlayOn(9, {10.0, -15.0}, 0.0, {0.0, 0.0});
  w.offside_line_x = 14.0;
  // An opponent right on the lane ball -> home.
  w.opponents.push_back(Player(false, 3, {5.0, -7.5}));
  DecisionContext ctx(w, models);
  SupportPositioner s;
  const Vector2D home(10.0, -15.0);
  const Vector2D t = s.SupportTarget(ctx, home, w.ball.pos);
  EXPECT_LE(t.x, w.offside_line_x - 1.0 + 1e-9);
  EXPECT_GT(t.Dist(home), 1.0);
}

TEST(CutbackSupportTest, SendsTheNearestMidfieldersToTheSpotsBehindAWideBall) {
  // Our winger 9 has the ball wide at their by-line. The nearest of the
  // unums 6-11 to each spot takes it: 8 the cut-back spot (back 2, nearer,
  // is a defender), 10 the far side of the penalty spot; 7 none.
  const MatchParams mp = DefaultParams();
  SkillModels models(mp);
  SupportOptions o;
  o.cutback_min_ball_x = 30.0;
  o.cutback_back_dist = 10.0;  // the cut-back spot of session 20
  o.cutback_y_share = 0.3;
  const CutbackSupport cutback(o);
  const Vector2D ball(45.0, 24.0);
  const std::vector<std::pair<int, Vector2D>> team = {
      {9, ball}, {8, {33.0, 10.0}}, {10, {40.0, 2.0}}, {7, {25.0, 15.0}}, {2, {34.0, 9.0}}};
  auto world_of = [&](int self_unum, double offside_line_x) {
    WorldState w;
    for (const auto& [unum, pos] : team) {
      if (unum == self_unum) w = PlayOn(unum, pos, 0.0, ball);
    }
    for (const auto& [unum, pos] : team) {
      if (unum != self_unum) w.teammates.push_back(Player(true, unum, pos));
    }
    w.offside_line_x = offside_line_x;
    return w;
  };
  auto target = [&](int self_unum, double offside_line_x = 48.0) {
    const WorldState w = world_of(self_unum, offside_line_x);
    DecisionContext ctx(w, models);
    return cutback.Target(ctx, ball, /*receiver_index=*/0);
  };
  const Vector2D cut(35.0, 24.0 * o.cutback_y_share);
  const Vector2D far(o.cutback_far_x, -o.cutback_far_abs_y);
  ASSERT_TRUE(target(8).has_value());
  EXPECT_LT(target(8)->Dist(cut), 1e-9);
  ASSERT_TRUE(target(10).has_value());
  EXPECT_LT(target(10)->Dist(far), 1e-9);
  EXPECT_FALSE(target(7).has_value());
  EXPECT_FALSE(target(2).has_value());  // a back never goes
  // Onside: the far spot comes back to the offside line less the margin.
  ASSERT_TRUE(target(10, 38.0).has_value());
  EXPECT_NEAR(target(10, 38.0)->x, 38.0 - o.offside_margin, 1e-9);
  // Not with the ball central, short of min_ball_x, or with min_ball_x
  // beyond the pitch (off).
  const WorldState w = world_of(8, 48.0);
  EXPECT_TRUE(cutback.Spots(w, mp.server, {45.0, 8.0}).empty());
  EXPECT_TRUE(cutback.Spots(w, mp.server, {25.0, 24.0}).empty());
  SupportOptions off;
  off.cutback_min_ball_x = 1000.0;
  EXPECT_TRUE(CutbackSupport(off).Spots(w, mp.server, ball).empty());
  // The defaults (since session 25): the near post, ball x - 3 and 0.45
  // of ball y, first.
  const std::vector<Vector2D> spots = CutbackSupport().Spots(w, mp.server, ball);
  ASSERT_FALSE(spots.empty());
  EXPECT_LT(spots.front().Dist(Vector2D(42.0, 24.0 * 0.45)), 1e-9);
}

class PlannerTest : public ::testing::Test {
 protected:
  MatchParams mp_ = DefaultParams();
  SkillModels models_{mp_};
  RuleBasedOnBallPlanner planner_;
};

TEST(OnBallActionTest, KindNamesAndTraceIntents) {
  EXPECT_STREQ(ToString(OnBallAction::Kind::kShoot), "shoot");
  EXPECT_STREQ(ToString(OnBallAction::Kind::kClear), "clear");
  EXPECT_STREQ(IntentName(OnBallAction::Kind::kPass), "on_ball_pass");
  EXPECT_STREQ(IntentName(OnBallAction::Kind::kHold), "on_ball_hold");
  EXPECT_STREQ(IntentName(OnBallAction::Kind::kDribble), "on_ball_dribble");
}

TEST_F(PlannerTest, ShootsAtAnOpenGoal) {
  WorldState w = PlayOn(10, {40.0, 0.0}, 0.0, {40.6, 0.0});
  w.opponents.push_back(Player(false, 1, {52.0, 6.5}));
  DecisionContext ctx(w, models_);
  const OnBallAction a = planner_.Plan(ctx, {});
  EXPECT_EQ(a.kind, OnBallAction::Kind::kShoot);
  EXPECT_NEAR(a.target.x, 52.5, 1e-9);
  EXPECT_LT(a.target.y, 0.0);  // away from the goalie
}

TEST_F(PlannerTest, PassesAroundABlockAndDribblesIntoSpace) {
  // Pressed from the front, a free teammate to the side.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.opponents.push_back(Player(false, 6, {2.5, 0.0}, 180.0));
  w.opponents.push_back(Player(false, 7, {3.0, 2.0}, 180.0));
  w.opponents.push_back(Player(false, 8, {3.0, -2.0}, 180.0));
  w.teammates.push_back(Player(true, 9, {-1.0, -14.0}));
  DecisionContext ctx(w, models_);
  const OnBallAction a = planner_.Plan(ctx, {});
  EXPECT_EQ(a.kind, OnBallAction::Kind::kPass);
  EXPECT_EQ(a.receiver_unum, 9);
  // Nobody around: dribble forward.
  WorldState open = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  DecisionContext ctx2(open, models_);
  const OnBallAction d = planner_.Plan(ctx2, {});
  EXPECT_EQ(d.kind, OnBallAction::Kind::kDribble);
  EXPECT_GT(d.target.x, 3.0);
  // Set plays never dribble or hold.
  OnBallRequest sp;
  sp.set_play = true;
  const OnBallAction s = planner_.Plan(ctx2, sp);
  EXPECT_TRUE(s.kind == OnBallAction::Kind::kPass || s.kind == OnBallAction::Kind::kClear ||
              s.kind == OnBallAction::Kind::kShoot);
  EXPECT_EQ(s.max_kicks, 1);
}

TEST_F(PlannerTest, KicksOnceWhenAnOpponentIsAtTheBall) {
  // The same free teammate; an opponent one step from the ball, then far.
  for (const bool pressed : {true, false}) {
    WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
    w.teammates.push_back(Player(true, 9, {-1.0, -14.0}));
    w.opponents.push_back(
        Player(false, 6, pressed ? Vector2D(1.6, 0.9) : Vector2D(12.0, 8.0), 180.0));
    DecisionContext ctx(w, models_);
    const OnBallAction a = planner_.Plan(ctx, {});
    ASSERT_TRUE(a.kind == OnBallAction::Kind::kPass || a.kind == OnBallAction::Kind::kClear ||
                a.kind == OnBallAction::Kind::kDribble)
        << ToString(a.kind);
    if (pressed) {
      EXPECT_EQ(a.max_kicks, 1) << ToString(a.kind);
    } else if (a.kind != OnBallAction::Kind::kDribble) {
      EXPECT_EQ(a.max_kicks, 3) << ToString(a.kind);
    }
  }
  // Off: up to three kicks even when pressed.
  RuleBasedPlannerOptions off;
  off.one_kick_pressure_cycles = 0;
  off.two_kick_pressure_cycles = 0;
  RuleBasedOnBallPlanner planner(off);
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.teammates.push_back(Player(true, 9, {-1.0, -14.0}));
  w.opponents.push_back(Player(false, 6, {1.6, 0.9}, 180.0));
  DecisionContext ctx(w, models_);
  const OnBallAction a = planner.Plan(ctx, {});
  if (a.kind != OnBallAction::Kind::kDribble) {
    EXPECT_EQ(a.max_kicks, 3) << ToString(a.kind);
  }
}

TEST_F(PlannerTest, PressedWithNoForwardDribbleTheEscapeTurnsAway) {
  // Midfield, standing, boxed in from the front and both sides, free
  // behind: no forward dribble is safe; with escapes on, the dribble goes
  // away from their goal, and only when pressed.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.self.vel = Vector2D(0.0, 0.0);
  for (const Vector2D& p : {Vector2D(3.5, 0.0), Vector2D(3.0, 3.5), Vector2D(3.0, -3.5),
                            Vector2D(0.5, 5.0), Vector2D(0.5, -5.0)}) {
    w.opponents.push_back(Player(false, static_cast<int>(w.opponents.size()) + 2, p, 180.0));
  }
  DecisionContext ctx(w, models_);
  EXPECT_FALSE(planner_.BestDribble(ctx).has_value());
  RuleBasedPlannerOptions escape;
  escape.escape_dribble_min_x = -60.0;
  RuleBasedOnBallPlanner escaping(escape);
  const std::optional<OnBallAction> away = escaping.BestDribble(ctx);
  ASSERT_TRUE(away.has_value());
  EXPECT_GT(std::fabs(AngleDiff(away->dash_dir, 0.0)), 90.0) << away->dash_dir;
  EXPECT_LT(away->target.x, w.ball.pos.x);
  EXPECT_EQ(escaping.Plan(ctx, {}).kind, OnBallAction::Kind::kDribble);
  // Not pressed (everyone 3 m farther off): no escape, whatever else.
  for (PlayerState& o : w.opponents) o.pos = o.pos + o.pos.WithLength(3.0);
  DecisionContext calm(w, models_);
  if (const std::optional<OnBallAction> d = escaping.BestDribble(calm)) {
    EXPECT_LT(std::fabs(AngleDiff(d->dash_dir, 0.0)), 90.0) << d->dash_dir;
  }
}

TEST_F(PlannerTest, PressedWithNothingSafeTheRiskyPassComesBeforeTheClear) {
  // Midfield, boxed in (no dribble is safe), a teammate 14 m away and an
  // opponent just behind him, moved away until a pass to him beats that
  // opponent by 0 or 1 cycles, not by the safe margin (2): by default the
  // rules clear; with pressed_pass_margin 0 they pass to him.
  RuleBasedPlannerOptions risky_options;
  risky_options.pressed_pass_margin = 0;
  RuleBasedOnBallPlanner risky(risky_options);
  bool found = false;
  for (double off = 0.0; off <= 8.0 && !found; off += 0.25) {
    WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
    w.from_fullstate = false;  // the safe margin is perception_pass_margin (2)
    w.self.vel = Vector2D(0.0, 0.0);
    for (const Vector2D& p : {Vector2D(3.5, 0.0), Vector2D(3.0, 3.5), Vector2D(3.0, -3.5),
                              Vector2D(0.5, 5.0), Vector2D(-2.5, 2.0), Vector2D(-3.0, -1.5)}) {
      w.opponents.push_back(Player(false, static_cast<int>(w.opponents.size()) + 2, p, 180.0));
    }
    w.teammates.push_back(Player(true, 9, {-1.0, -14.0}));
    w.opponents.push_back(
        Player(false, 11, Vector2D(-1.0, -16.0) + Vector2D(off, -off * 0.3), 180.0));
    DecisionContext ctx(w, models_);
    if (planner_.BestDribble(ctx) || planner_.BestShot(ctx, 1)) continue;
    if (planner_.BestPassAtMargin(ctx, 1, 2) || !planner_.BestPassAtMargin(ctx, 1, 0)) continue;
    found = true;
    EXPECT_EQ(planner_.Plan(ctx, {}).kind, OnBallAction::Kind::kClear) << "off " << off;
    const OnBallAction a = risky.Plan(ctx, {});
    EXPECT_EQ(a.kind, OnBallAction::Kind::kPass) << "off " << off;
    EXPECT_EQ(a.receiver_unum, 9);
    // Not at a set play: there the clear stays.
    OnBallRequest set_play;
    set_play.set_play = true;
    EXPECT_NE(risky.Plan(ctx, set_play).kind, OnBallAction::Kind::kPass);
  }
  EXPECT_TRUE(found) << "no opponent offset gave a pass between the margins";
}

TEST_F(PlannerTest, AClearOutOfPlayCountsAsTheirs) {
  // Pressed near the touch line in their half, opponents spread in front:
  // no opponent reaches a ball kicked out, so without clear_out_cycles the
  // clear goes out (their kick-in or goal kick); with it the clear stays in.
  WorldState w = PlayOn(11, {30.0, -30.0}, 0.0, {30.6, -30.0});
  w.opponents.push_back(Player(false, 2, {31.5, -28.8}, 180.0));
  w.opponents.push_back(Player(false, 3, {42.0, -20.0}));
  w.opponents.push_back(Player(false, 4, {40.0, -8.0}));
  w.opponents.push_back(Player(false, 5, {36.0, 2.0}));
  w.opponents.push_back(Player(false, 6, {22.0, -12.0}));
  DecisionContext ctx(w, models_);
  const ServerParam& sp = mp_.server;
  const auto is_out = [&](const Vector2D& p) {
    return std::fabs(p.y) > sp.pitch_width * 0.5 || p.x > sp.pitch_length * 0.5;
  };
  const OnBallAction old_clear = planner_.Clear(ctx, 1);
  EXPECT_TRUE(is_out(old_clear.target))
      << "(" << old_clear.target.x << " " << old_clear.target.y << ")";
  RuleBasedPlannerOptions in_play;
  in_play.clear_out_cycles = 4;
  const OnBallAction clear = RuleBasedOnBallPlanner(in_play).Clear(ctx, 1);
  EXPECT_FALSE(is_out(clear.target)) << "(" << clear.target.x << " " << clear.target.y << ")";
}

TEST_F(PlannerTest, ClearsTowardATeammateWhoGetsThereFirst) {
  // Nothing to pass to within pass_max_dist; a teammate far up the left,
  // an opponent far up the middle.
  WorldState w = PlayOn(4, {-30.0, 0.0}, 0.0, {-29.4, 0.0});
  w.teammates.push_back(Player(true, 9, {2.0, 26.0}));
  w.opponents.push_back(Player(false, 6, {10.0, 0.0}));
  w.opponents.push_back(Player(false, 7, {-28.0, -1.2}, 180.0));
  w.opponents.push_back(Player(false, 8, {-4.0, 30.0}));  // behind our man
  w.opponents.push_back(Player(false, 5, {5.0, -25.0}));
  DecisionContext ctx(w, models_);
  RuleBasedPlannerOptions off;
  off.clear_teammate_first_bonus = 0.0;
  const OnBallAction away = RuleBasedOnBallPlanner(off).Clear(ctx, 3);
  const OnBallAction to_mate = planner_.Clear(ctx, 3);
  const double mate_dir = (Vector2D(2.0, 26.0) - w.ball.pos).Angle();
  const double away_dir = (away.target - w.ball.pos).Angle();
  const double chosen_dir = (to_mate.target - w.ball.pos).Angle();
  EXPECT_LT(std::fabs(AngleDiff(chosen_dir, mate_dir)), 20.0)
      << "chosen " << chosen_dir << " mate " << mate_dir << " away " << away_dir;
  EXPECT_GT(std::fabs(AngleDiff(away_dir, mate_dir)), 20.0) << "away " << away_dir;
}

TEST_F(PlannerTest, HoldsUnderPressureOnlyBeyondTheConfiguredLine) {
  // Pressed from the front by three, no teammate: clear by default; hold
  // with pressed_hold_min_x = -17.5 at midfield but still clear in our third.
  RuleBasedPlannerOptions hold;
  hold.pressed_hold_min_x = -17.5;
  RuleBasedOnBallPlanner holder(hold);
  for (const double x : {0.0, -30.0}) {
    WorldState w = PlayOn(7, {x, 0.0}, 0.0, {x + 0.6, 0.0});
    w.opponents.push_back(Player(false, 6, {x + 2.0, 0.0}, 180.0));
    w.opponents.push_back(Player(false, 7, {x + 2.5, 2.0}, 180.0));
    w.opponents.push_back(Player(false, 8, {x + 2.5, -2.0}, 180.0));
    w.opponents.push_back(Player(false, 9, {x - 1.0, 2.5}, 0.0));
    w.opponents.push_back(Player(false, 10, {x - 1.0, -2.5}, 0.0));
    DecisionContext ctx(w, models_);
    EXPECT_EQ(planner_.Plan(ctx, {}).kind, OnBallAction::Kind::kClear) << "x " << x;
    EXPECT_EQ(holder.Plan(ctx, {}).kind,
              x >= -17.5 ? OnBallAction::Kind::kHold : OnBallAction::Kind::kClear)
        << "x " << x;
  }
}

TEST_F(PlannerTest, HarderPassesBeatOpponentsBesideTheLane) {
  // pass_fast_end_speed adds candidates: every pass found without it is
  // still found, and an opponent beside the lane leaves some passes that
  // only the harder ball makes.
  RuleBasedPlannerOptions fast;
  fast.pass_fast_end_speed = 2.0;
  RuleBasedOnBallPlanner hard(fast);
  int fast_only = 0;
  for (double ox = 4.0; ox <= 16.0; ox += 0.5) {
    for (const double oy : {2.5, 3.5}) {
      WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
      w.teammates.push_back(Player(true, 9, {18.0, 0.0}));
      w.opponents.push_back(Player(false, 6, {ox, oy}));
      DecisionContext ctx(w, models_);
      const bool slow = planner_.BestPass(ctx, 3).has_value();
      const bool any = hard.BestPass(ctx, 3).has_value();
      EXPECT_TRUE(any || !slow) << "opponent " << ox << "," << oy;
      if (any && !slow) ++fast_only;
    }
  }
  EXPECT_GT(fast_only, 0);
}

TEST_F(PlannerTest, SlowerClearsAreExtraCandidates) {
  // clear_slow_share adds a shorter ball per direction: the chosen clear
  // scores at least as well, and with our man 20 m ahead and their man 15 m
  // behind him the shorter ball is the one taken.
  RuleBasedPlannerOptions slow;
  slow.clear_slow_share = 0.6;
  RuleBasedOnBallPlanner shorter(slow);
  WorldState w = PlayOn(4, {-30.0, 0.0}, 0.0, {-29.4, 0.0});
  w.teammates.push_back(Player(true, 9, {-10.0, 0.0}));
  w.opponents.push_back(Player(false, 6, {5.0, 0.0}));
  w.opponents.push_back(Player(false, 7, {-28.0, -1.2}, 180.0));
  for (const double y : {-20.0, -10.0, 10.0, 20.0}) {
    w.opponents.push_back(Player(false, 8, {-5.0, y}));
  }
  DecisionContext ctx(w, models_);
  const OnBallAction fast_only = planner_.Clear(ctx, 3);
  const OnBallAction both = shorter.Clear(ctx, 3);
  EXPECT_GE(both.value, fast_only.value);
  EXPECT_LT(both.first_speed, fast_only.first_speed);
  // A finer angle step (a divisor of the default) only adds directions.
  RuleBasedPlannerOptions fine;
  fine.clear_angle_step = 7.5;
  EXPECT_GE(RuleBasedOnBallPlanner(fine).Clear(ctx, 3).value, fast_only.value);
}

TEST_F(PlannerTest, PassesNeedALargerMarginOnThePerceptionModel) {
  // A receiver 15 m away, an opponent slid along the lane: every pass safe
  // under perception is safe on fullstate, and some fullstate passes are
  // not taken under perception.
  int full_only = 0;
  for (double ox = 2.0; ox <= 16.0; ox += 0.5) {
    WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
    w.teammates.push_back(Player(true, 9, {15.0, 0.0}));
    w.opponents.push_back(Player(false, 6, {ox, 4.0}));
    w.from_fullstate = true;
    DecisionContext full_ctx(w, models_);
    const bool full = planner_.BestPass(full_ctx, 3).has_value();
    w.from_fullstate = false;
    DecisionContext perc_ctx(w, models_);
    const bool perc = planner_.BestPass(perc_ctx, 3).has_value();
    EXPECT_TRUE(full || !perc) << "opponent x " << ox;
    if (full && !perc) ++full_only;
  }
  EXPECT_GT(full_only, 0);
}

TEST_F(PlannerTest, GoalAngleWeightPrefersTheBoxToTheByLine) {
  const ServerParam& sp = mp_.server;
  const Vector2D by_line(51.0, -14.0), spot(41.5, 0.0);
  // agent2d's value alone prefers the by-line to the penalty spot.
  EXPECT_GT(planner_.FieldValue(by_line, sp), planner_.FieldValue(spot, sp));
  RuleBasedPlannerOptions angle;
  angle.goal_angle_weight = 0.3;
  const RuleBasedOnBallPlanner inside(angle);
  EXPECT_GT(inside.FieldValue(spot, sp), inside.FieldValue(by_line, sp));
  // Free on the wing 15 m from the by-line: the dribble cuts inside.
  WorldState w = PlayOn(9, {38.0, -22.0}, 0.0, {38.6, -22.0});
  w.opponents.push_back(Player(false, 1, {51.5, 0.0}));
  DecisionContext ctx(w, models_);
  const std::optional<OnBallAction> plain = planner_.BestDribble(ctx);
  const std::optional<OnBallAction> cut = inside.BestDribble(ctx);
  ASSERT_TRUE(plain.has_value());
  ASSERT_TRUE(cut.has_value());
  EXPECT_LT(std::fabs(cut->target.y), std::fabs(plain->target.y) - 1.0)
      << "plain (" << plain->target.x << " " << plain->target.y << ") cut (" << cut->target.x << " "
      << cut->target.y << ")";
}

TEST_F(PlannerTest, ATiredHolderPlansTheDribbleHeCanRun) {
  // Free in midfield, the same holder fresh and just above the stamina
  // floor: tired, the dribble dashes at less than full power, so its trap
  // point is nearer, and its dashes leave stamina above the floor.
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.opponents.push_back(Player(false, 1, {51.5, 0.0}));
  const ServerParam& sp = mp_.server;
  const std::optional<OnBallAction> fresh = planner_.BestDribble(DecisionContext(w, models_));
  ASSERT_TRUE(fresh.has_value());
  EXPECT_DOUBLE_EQ(fresh->dash_power, sp.max_dash_power);
  const double floor = sp.recover_dec_thr * sp.stamina_max + StaminaOptions().reserve;
  w.self.stamina = floor + 100.0;
  const std::optional<OnBallAction> tired = planner_.BestDribble(DecisionContext(w, models_));
  ASSERT_TRUE(tired.has_value());
  EXPECT_LT(tired->dash_power, sp.max_dash_power - 1.0);
  EXPECT_LT(tired->target.Dist(w.ball.pos), fresh->target.Dist(w.ball.pos) - 1.0);
  const double rec = w.self.recovery * mp_.Type(w.self.type_id).stamina_inc_max;
  EXPECT_GE(w.self.stamina - tired->dashes * (tired->dash_power - rec), floor - 1e-6);
}

// Counts the constructed states in which only the wider of two planners
// finds an action, and checks in each that the narrower one never finds
// one the wider does not (an option that only widens or only narrows).
struct WiderOnlyCount {
  int count = 0;
  void Add(bool narrow_found, bool wide_found, const std::string& where) {
    EXPECT_TRUE(wide_found || !narrow_found) << where;
    if (wide_found && !narrow_found) ++count;
  }
  // Some states on the option's side of its line, none on the other.
  void ExpectOnlyOnItsSide(bool on_its_side) const {
    if (on_its_side) {
      EXPECT_GT(count, 0);
    } else {
      EXPECT_EQ(count, 0);
    }
  }
};

// Our 9 wide at (x0, -20) with 10 free inside at (x0 + 2, -8), and one
// opponent 3.5 m ahead, `ox` m in from the touch-line side, seen
// `opponent_pos_count` cycles ago; slid along the pitch with x0. For each
// ox, `wide` must find every pass `narrow` finds; it must find more only
// when x0 >= line.
void ExpectMorePassesOnlyBeyond(const RuleBasedOnBallPlanner& narrow,
                                const RuleBasedOnBallPlanner& wide, const SkillModels& models,
                                double line, int opponent_pos_count) {
  for (const double x0 : {40.0, 0.0}) {
    WiderOnlyCount wide_only;
    for (double ox = 2.0; ox <= 12.0; ox += 0.5) {
      WorldState w = PlayOn(9, {x0, -20.0}, 90.0, {x0, -19.4});
      w.offside_line_x = 52.5;
      w.teammates.push_back(Player(true, 10, {x0 + 2.0, -8.0}));
      PlayerState o = Player(false, 3, {x0 + 3.5, -20.0 + ox});
      o.pos_count = opponent_pos_count;
      w.opponents.push_back(o);
      DecisionContext ctx(w, models);
      wide_only.Add(narrow.BestPass(ctx, 3).has_value(), wide.BestPass(ctx, 3).has_value(),
                    "x " + std::to_string(x0) + " opponent " + std::to_string(ox));
    }
    wide_only.ExpectOnlyOnItsSide(x0 >= line);
  }
}

TEST_F(PlannerTest, AttackPassMarginOnlyBeyondItsLine) {
  // The same lane slid along, at their by-line and at midfield: with
  // attack_pass_min_x 36 and margin 0 every pass found before is still
  // found, some more are at the by-line, and none more at midfield.
  RuleBasedPlannerOptions off;
  off.attack_pass_min_x = 60.0;  // beyond the pitch
  const RuleBasedOnBallPlanner plain(off);
  RuleBasedPlannerOptions attack;
  attack.attack_pass_min_x = 36.0;
  attack.attack_pass_margin = 0;
  const RuleBasedOnBallPlanner bold(attack);
  ExpectMorePassesOnlyBeyond(plain, bold, models_, 36.0, /*opponent_pos_count=*/0);
}

TEST_F(PlannerTest, AttackStalenessOnlyBeyondItsLine) {
  // The lane of AttackPassMarginOnlyBeyondItsLine with the opponent seen
  // 4 cycles ago: with attack_staleness_min_x 25 and factor 0 every pass
  // found before is still found, some more near their goal (where the
  // default's 0.5 a cycle brings him 2 cycles nearer), and none more at
  // midfield.
  RuleBasedPlannerOptions stale;
  stale.attack_staleness_min_x = 60.0;  // beyond the pitch: off
  const RuleBasedOnBallPlanner plain(stale);
  RuleBasedPlannerOptions fresh;
  fresh.attack_staleness_min_x = 25.0;
  fresh.attack_staleness_factor = 0.0;
  const RuleBasedOnBallPlanner trusting(fresh);
  ExpectMorePassesOnlyBeyond(plain, trusting, models_, 25.0, /*opponent_pos_count=*/4);
}

TEST_F(PlannerTest, AttackDribbleMarginOnlyBeyondItsLine) {
  // A winger boxed in by a ring of opponents in front of him, the ring
  // widened step by step, at their by-line and at midfield: with
  // attack_dribble_min_x 36 and margin -1 every dribble found before is
  // still found, some more are found near their goal, and none more at
  // midfield.
  RuleBasedPlannerOptions attack;
  attack.attack_dribble_min_x = 36.0;
  attack.attack_dribble_margin = -1;
  RuleBasedOnBallPlanner bold(attack);
  for (const double x0 : {38.0, 0.0}) {
    WiderOnlyCount bold_only;
    for (double r = 3.0; r <= 14.0; r += 0.5) {
      WorldState w = PlayOn(9, {x0, -20.0}, 0.0, {x0 + 0.6, -20.0});
      w.self.vel = Vector2D(0.0, 0.0);
      const double goal_dir = (Vector2D(52.5, 0.0) - w.self.pos).Angle();
      for (int i = 0; i < 5; ++i) {
        const Vector2D p = w.self.pos + Vector2D::Polar(r, goal_dir - 80.0 + 40.0 * i);
        w.opponents.push_back(Player(false, i + 2, p, 180.0));
      }
      DecisionContext ctx(w, models_);
      bold_only.Add(planner_.BestDribble(ctx).has_value(), bold.BestDribble(ctx).has_value(),
                    "x " + std::to_string(x0) + " ring " + std::to_string(r));
    }
    bold_only.ExpectOnlyOnItsSide(x0 >= 36.0);
  }
}

TEST_F(PlannerTest, DefencePassMarginOnlyBehindItsLine) {
  // A teammate 14 m away with an opponent behind him, moved away step by
  // step, in our box and at midfield: with defence_pass_max_x -30 and
  // margin 4 (the defaults) every pass found in our box is also found with
  // the option off, some found with it off are not, and at midfield the
  // same are found.
  RuleBasedPlannerOptions off_options;
  off_options.defence_pass_max_x = -60.0;
  RuleBasedOnBallPlanner without(off_options);
  RuleBasedPlannerOptions careful;
  careful.defence_pass_max_x = -30.0;
  careful.defence_pass_margin = 4;
  RuleBasedOnBallPlanner safe(careful);
  for (const double x0 : {-45.0, 0.0}) {
    WiderOnlyCount plain_only;
    for (double off = 0.0; off <= 8.0; off += 0.25) {
      WorldState w = PlayOn(2, {x0, -20.0}, 90.0, {x0, -19.4});
      w.teammates.push_back(Player(true, 6, {x0 + 1.0, -6.0}));
      w.opponents.push_back(
          Player(false, 9, Vector2D(x0 + 1.0, -4.0) + Vector2D(off, off * 0.3), 180.0));
      DecisionContext ctx(w, models_);
      plain_only.Add(safe.BestPass(ctx, 3).has_value(), without.BestPass(ctx, 3).has_value(),
                     "x " + std::to_string(x0) + " opponent " + std::to_string(off));
    }
    plain_only.ExpectOnlyOnItsSide(x0 <= -30.0);
  }
}

TEST_F(PlannerTest, PassShotBonusFindsTheReceiverWithAnOpenShot) {
  // Outside their box: a forward at their by-line beside the goalie (the
  // higher field value, no shot from there) and one in front of the goal
  // 13 m out. The bonus turns the pass to the one with the shot; with three
  // defenders between him and the goal he has none, and it does not.
  auto world = [](bool blocked) {
    WorldState w = PlayOn(7, {30.0, -10.0}, 0.0, {30.6, -10.0});
    w.teammates.push_back(Player(true, 10, {47.0, -15.0}));
    w.teammates.push_back(Player(true, 9, {39.0, 1.0}));
    w.opponents.push_back(Player(false, 1, {51.0, -4.0}, 180.0));
    if (blocked) {
      for (int i = 0; i < 3; ++i) {
        w.opponents.push_back(Player(false, i + 2, {45.0, -3.0 + 3.0 * i}, 180.0));
      }
    }
    return w;
  };
  RuleBasedPlannerOptions with;
  with.pass_shot_bonus = 20.0;
  const RuleBasedOnBallPlanner shooter_first(with);
  for (const bool blocked : {false, true}) {
    const WorldState w = world(blocked);
    DecisionContext ctx(w, models_);
    const auto plain = planner_.BestPass(ctx, 3);
    const auto bonus = shooter_first.BestPass(ctx, 3);
    ASSERT_TRUE(plain.has_value());
    ASSERT_TRUE(bonus.has_value());
    SCOPED_TRACE(blocked ? "blocked" : "open");
    EXPECT_EQ(plain->receiver_unum, 10);
    EXPECT_EQ(bonus->receiver_unum, blocked ? 10 : 9);
  }
}

TEST_F(PlannerTest, GoalieMarginKeepsTheByLinePassOutOfTheGoaliesCatch) {
  // Our holder at their by-line corner, a forward 5 m in front of the
  // near post and their goalie on his line at the near post: the pass the
  // margin allows goes to the forward; with goalie_pass_margin 3 it must
  // beat the goalie by three cycles more, and that pass is gone. An
  // opponent on the same spot who is not the goalie gets no head start.
  auto world = [](bool goalie) {
    WorldState w = PlayOn(11, {50.0, 20.0}, -90.0, {50.0, 19.4});
    w.offside_line_x = 51.0;
    w.teammates.push_back(Player(true, 10, {46.0, 9.0}));
    w.opponents.push_back(Player(false, 1, {51.2, 5.5}, 180.0));
    w.opponents.back().goalie = goalie;
    return w;
  };
  RuleBasedPlannerOptions with;
  with.goalie_pass_margin = 3;
  const RuleBasedOnBallPlanner careful(with);
  for (const bool goalie : {true, false}) {
    SCOPED_TRACE(goalie ? "goalie" : "field player");
    const WorldState w = world(goalie);
    DecisionContext ctx(w, models_);
    const auto plain = planner_.BestPass(ctx, 3);
    ASSERT_TRUE(plain.has_value());
    EXPECT_EQ(plain->receiver_unum, 10);
    const auto kept = careful.BestPass(ctx, 3);
    if (goalie) {
      EXPECT_FALSE(kept.has_value() && kept->receiver_unum == 10);
    } else {
      ASSERT_TRUE(kept.has_value());
      EXPECT_EQ(kept->receiver_unum, 10);
    }
  }
}

TEST_F(PlannerTest, WingPassBonusFindsTheWingerWithTheLaneOpen) {
  // Our holder in midfield; a teammate ahead in the centre and our winger
  // out wide at the touch line, both free. By field value the central
  // pass wins (farther up); with wing_pass_bonus the winger, whose lane
  // down the line is open. An opponent in that lane takes the bonus away,
  // and so does a winger behind wing_min_x.
  auto world = [](const Vector2D& winger, bool lane_blocked) {
    WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
    w.teammates.push_back(Player(true, 10, {12.0, 3.0}));
    w.teammates.push_back(Player(true, 11, winger));
    if (lane_blocked) w.opponents.push_back(Player(false, 2, winger + Vector2D(9.0, -2.0), 180.0));
    w.opponents.push_back(Player(false, 6, {5.0, -6.0}, 180.0));
    return w;
  };
  RuleBasedPlannerOptions o;
  o.wing_pass_bonus = 20.0;
  const RuleBasedOnBallPlanner wide(o);
  const WorldState open = world({4.0, 26.0}, false);
  DecisionContext ctx(open, models_);
  const auto plain = planner_.BestPass(ctx, 3);
  ASSERT_TRUE(plain.has_value());
  EXPECT_EQ(plain->receiver_unum, 10);
  const auto bonus = wide.BestPass(ctx, 3);
  ASSERT_TRUE(bonus.has_value());
  EXPECT_EQ(bonus->receiver_unum, 11);
  EXPECT_GE(std::fabs(bonus->target.y), o.wing_min_abs_y);
  const WorldState blocked = world({4.0, 26.0}, true);
  DecisionContext ctx_blocked(blocked, models_);
  const auto b = wide.BestPass(ctx_blocked, 3);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->receiver_unum, 10);
  const WorldState deep = world({-25.0, 26.0}, false);
  DecisionContext ctx_deep(deep, models_);
  const auto d = wide.BestPass(ctx_deep, 3);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->receiver_unum, 10);
  // wing_pass_max_holder_abs_y: the bonus only for a switch from a more
  // central holder; the same pass from a holder out wide gets none.
  RuleBasedPlannerOptions switch_only = o;
  switch_only.wing_pass_max_holder_abs_y = 15.0;
  const auto central = RuleBasedOnBallPlanner(switch_only).BestPass(ctx, 3);
  ASSERT_TRUE(central.has_value());
  EXPECT_EQ(central->receiver_unum, 11);
  WorldState wide_holder = open;
  wide_holder.self.pos = Vector2D(0.0, 18.0);
  wide_holder.ball.pos = Vector2D(0.6, 18.0);
  DecisionContext ctx_wide_holder(wide_holder, models_);
  const auto along = wide.BestPass(ctx_wide_holder, 3);
  const auto kept = RuleBasedOnBallPlanner(switch_only).BestPass(ctx_wide_holder, 3);
  ASSERT_TRUE(along.has_value());
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(along->receiver_unum, 11);
  EXPECT_EQ(kept->receiver_unum, 10);
}

TEST_F(PlannerTest, WingDribbleBonusRunsDownTheOpenLine) {
  // Our winger on the ball at the touch line in midfield, the lane ahead
  // open, a free teammate out wide behind him (the side back) and one in
  // the centre. With wing_pass_bonus alone he passes (the side back's
  // receive point is out wide too); with wing_dribble_bonus he dribbles,
  // down the line (the dribble's end stays out wide).
  WorldState w = PlayOn(11, {0.0, 27.0}, 0.0, {0.6, 27.0});
  w.teammates.push_back(Player(true, 5, {-12.0, 28.0}));
  w.teammates.push_back(Player(true, 10, {6.0, 4.0}));
  w.opponents.push_back(Player(false, 4, {3.0, 17.0}, 180.0));
  w.opponents.push_back(Player(false, 7, {14.0, 8.0}, 180.0));
  DecisionContext ctx(w, models_);
  RuleBasedPlannerOptions pass_only;
  pass_only.wing_pass_bonus = 20.0;
  pass_only.wing_min_x = -30.0;
  RuleBasedPlannerOptions run = pass_only;
  run.wing_dribble_bonus = 20.0;
  const OnBallAction passed = RuleBasedOnBallPlanner(pass_only).Plan(ctx, {});
  EXPECT_EQ(passed.kind, OnBallAction::Kind::kPass);
  const OnBallAction ran = RuleBasedOnBallPlanner(run).Plan(ctx, {});
  ASSERT_EQ(ran.kind, OnBallAction::Kind::kDribble);
  EXPECT_GE(std::fabs(ran.target.y), run.wing_min_abs_y);
  EXPECT_GT(ran.target.x, 3.0);
}

TEST_F(PlannerTest, PressedInTheirBoxTheBlockedShotComesBeforeTheClear) {
  // Boxed in 12 m from their goal, every lane to the mouth covered: no
  // safe shot, pass or dribble; with pressed_shot_dist 0 the rules clear,
  // with 16 they shoot anyway. The same block 30 m out: a clear either
  // way.
  RuleBasedPlannerOptions plain_options;
  plain_options.pressed_shot_dist = 0.0;
  RuleBasedOnBallPlanner plain(plain_options);
  RuleBasedPlannerOptions bold_options;
  bold_options.pressed_shot_dist = 16.0;
  RuleBasedOnBallPlanner bold(bold_options);
  for (const double dist : {12.0, 30.0}) {
    const double x0 = 52.5 - dist;
    WorldState w = PlayOn(10, {x0, 0.0}, 0.0, {x0 + 0.6, 0.0});
    w.self.vel = Vector2D(0.0, 0.0);
    w.offside_line_x = 52.5;
    for (const Vector2D& p : {Vector2D(2.0, 0.0), Vector2D(2.0, 0.9), Vector2D(2.0, -0.9),
                              Vector2D(2.0, 1.8), Vector2D(2.0, -1.8), Vector2D(0.0, 3.0),
                              Vector2D(0.0, -3.0), Vector2D(-2.0, 2.0), Vector2D(-2.0, -2.0)}) {
      w.opponents.push_back(
          Player(false, static_cast<int>(w.opponents.size()) + 2, w.ball.pos + p, 180.0));
    }
    w.opponents.push_back(Player(false, 1, {51.0, 0.0}, 180.0));
    w.opponents.back().goalie = true;
    DecisionContext ctx(w, models_);
    ASSERT_FALSE(plain.BestShot(ctx, 1).has_value()) << dist;
    ASSERT_FALSE(plain.BestDribble(ctx).has_value()) << dist;
    EXPECT_EQ(plain.Plan(ctx, {}).kind, OnBallAction::Kind::kClear) << dist;
    const OnBallAction a = bold.Plan(ctx, {});
    if (dist <= 16.0) {
      EXPECT_EQ(a.kind, OnBallAction::Kind::kShoot);
      EXPECT_NEAR(a.target.x, 52.5, 1e-9);
      EXPECT_LE(std::fabs(a.target.y), 7.01);
    } else {
      EXPECT_EQ(a.kind, OnBallAction::Kind::kClear);
    }
  }
}

TEST_F(PlannerTest, ThroughPassesGoBehindTheirLineOnlyForAnOnsideReceiver) {
  // Our forward 1.5 m onside, open space behind their line: the plain pass
  // meets him short of where he stands, the through ball ahead of him,
  // at the line.
  RuleBasedPlannerOptions through;
  through.through_pass_max_move = 15.0;
  RuleBasedOnBallPlanner deep(through);
  auto make = [](double forward_x) {
    WorldState w = PlayOn(8, {15.0, 0.0}, 0.0, {15.6, 0.0});
    w.offside_line_x = 30.0;
    w.teammates.push_back(Player(true, 9, {forward_x, 6.0}));
    w.opponents.push_back(Player(false, 1, {50.0, 0.0}));
    w.opponents.push_back(Player(false, 2, {30.0, -8.0}, 180.0));
    w.opponents.push_back(Player(false, 3, {30.0, 14.0}, 180.0));
    w.opponents.push_back(Player(false, 6, {17.5, -3.0}, 180.0));
    return w;
  };
  // The best pass without and with through balls, forward at `forward_x`.
  auto best_passes = [&](double forward_x) {
    const WorldState w = make(forward_x);
    const DecisionContext ctx(w, models_);
    return std::make_pair(planner_.BestPass(ctx, 3), deep.BestPass(ctx, 3));
  };
  const auto [plain, ball] = best_passes(28.5);
  ASSERT_TRUE(plain.has_value());
  ASSERT_TRUE(ball.has_value());
  EXPECT_EQ(ball->receiver_unum, 9);
  EXPECT_LT(plain->target.x, 28.5);
  EXPECT_GT(ball->target.x, 29.5);
  EXPECT_GT(ball->value, plain->value);
  // Within the onside margin of the line he gets the plain pass only.
  const auto [p, t] = best_passes(29.5);
  ASSERT_TRUE(p.has_value());
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->target.x, p->target.x, 1e-9);
  EXPECT_NEAR(t->target.y, p->target.y, 1e-9);
}

// The chain scored as agent2d scores it (no risk term, opponents stay).
chain::ChainConfig StayChainConfig() {
  chain::ChainConfig config;
  config.evaluator.risk_weight = 0.0;
  config.opponents.mode = chain::SimpleOpponentPredictor::Mode::kStay;
  return config;
}

// Our 7 with the ball at the halfway line, pressed from the front and both
// sides, nobody to pass to.
WorldState PressedInMidfield() {
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0});
  w.opponents.push_back(Player(false, 6, {2.0, 0.0}, 180.0));
  w.opponents.push_back(Player(false, 7, {2.5, 1.5}, 180.0));
  w.opponents.push_back(Player(false, 8, {2.5, -1.5}, 180.0));
  w.opponents.push_back(Player(false, 9, {0.5, 2.0}, -90.0));
  w.opponents.push_back(Player(false, 10, {0.5, -2.0}, 90.0));
  return w;
}

TEST_F(PlannerTest, ChainHandsAPressedHoldToTheRules) {
  // Pressed from the front in midfield, nobody to pass to: the chain holds
  // (its clear is for our third only); with chain_pressed_hold_dist the
  // rules decide instead and never hold with the opponent that near.
  const chain::ChainConfig config = StayChainConfig();
  WorldState w = PressedInMidfield();
  DecisionContext ctx(w, models_);
  ChainOnBallPlanner plain(config, RuleBasedPlannerOptions{});
  const OnBallAction held = plain.Plan(ctx, {});
  ASSERT_EQ(held.kind, OnBallAction::Kind::kHold);
  ChainOnBallPlanner handing(config, RuleBasedPlannerOptions{}, 3.0);
  const OnBallAction ruled = handing.Plan(ctx, {});
  EXPECT_NE(ruled.kind, OnBallAction::Kind::kHold);
  EXPECT_EQ(ruled.kind, planner_.Plan(ctx, {}).kind);
  // With the opponents farther than that, the chain's hold stands.
  for (PlayerState& o : w.opponents) o.pos = o.pos * 3.0;
  DecisionContext far_ctx(w, models_);
  if (plain.Plan(far_ctx, {}).kind == OnBallAction::Kind::kHold) {
    EXPECT_EQ(handing.Plan(far_ctx, {}).kind, OnBallAction::Kind::kHold);
  }
}

TEST_F(PlannerTest, ChainLeavesTheBallBehindItsLineToTheRules) {
  // The pressed midfield state above, where the chain holds and the rules
  // do not: with the rules line ahead of the ball the rules decide, with
  // it behind the ball the chain does.
  const chain::ChainConfig config = StayChainConfig();
  WorldState w = PressedInMidfield();
  DecisionContext ctx(w, models_);
  ChainOnBallPlanner behind(config, RuleBasedPlannerOptions{});
  behind.set_rules_below_x(-1.0);
  EXPECT_EQ(behind.Plan(ctx, {}).kind, OnBallAction::Kind::kHold);
  ChainOnBallPlanner ahead(config, RuleBasedPlannerOptions{});
  ahead.set_rules_below_x(1.0);
  const OnBallAction ruled = ahead.Plan(ctx, {});
  const OnBallAction rules = planner_.Plan(ctx, {});
  EXPECT_NE(ruled.kind, OnBallAction::Kind::kHold);
  EXPECT_EQ(ruled.kind, rules.kind);
  EXPECT_NEAR(ruled.target.x, rules.target.x, 1e-9);
  EXPECT_NEAR(ruled.target.y, rules.target.y, 1e-9);
  // The strategy's chain_min_x reaches the planner.
  StrategyConfig strategy;
  strategy.chain = std::make_shared<chain::ChainConfig>(config);
  strategy.chain_min_x = 1.0;
  EXPECT_EQ(MakeChainOnBallPlanner(strategy)->Plan(ctx, {}).kind, rules.kind);
}

TEST(ChannelGuardTest, SideBackStandsGoalSideOfTheDeepestWingerInHisChannel) {
  // They have the ball at (-18, 20); their wingers are in our left-hand
  // (y > 0) channel at (-30, 26) and (-26, 23) and in the other one at
  // (-31, -21); a forward at (-20, 25) is past the back line (-30) by more
  // than channel_ahead_of_line. Side back 5 guards the deepest of his
  // side, 4 the one on his; nobody else has a spot.
  const ServerParam sp;
  ProximityAssignerOptions o;
  o.channel_min_abs_y = 14.0;
  const ChannelGuard guard(o);
  WorldState w = PlayOn(5, {-29.0, 20.0}, 180.0, {-18.0, 20.0});
  w.opponents.push_back(Player(false, 7, {-18.5, 20.0}));  // on the ball
  w.opponents.push_back(Player(false, 11, {-30.0, 26.0}));
  w.opponents.push_back(Player(false, 8, {-26.0, 23.0}));
  w.opponents.push_back(Player(false, 9, {-31.0, -21.0}));
  w.opponents.push_back(Player(false, 10, {-20.0, 25.0}));
  const double line = -30.0;
  const std::optional<Vector2D> five = guard.Spot(w, 5, line, {-29.0, 20.0}, sp);
  ASSERT_TRUE(five.has_value());
  EXPECT_NEAR(five->x, -30.0 - o.channel_goal_side_dist, 1e-9);
  EXPECT_NEAR(five->y, 26.0 - o.channel_inside_dist, 1e-9);
  const std::optional<Vector2D> four = guard.Spot(w, 4, line, {-29.0, -10.0}, sp);
  ASSERT_TRUE(four.has_value());
  EXPECT_NEAR(four->x, -31.0 - o.channel_goal_side_dist, 1e-9);
  EXPECT_NEAR(four->y, -21.0 + o.channel_inside_dist, 1e-9);
  EXPECT_FALSE(guard.Spot(w, 2, line, {-30.0, 6.0}, sp).has_value());
  EXPECT_FALSE(guard.Spot(w, 7, line, {-20.0, 10.0}, sp).has_value());
  // Too far from the home, or the ball in their half: no spot.
  EXPECT_FALSE(guard.Spot(w, 5, line, {-29.0, 5.0}, sp).has_value());
  WorldState far_ball = w;
  far_ball.ball.pos = {5.0, 20.0};
  EXPECT_FALSE(guard.Spot(far_ball, 5, line, {-29.0, 20.0}, sp).has_value());
  // Only the forward in the channel, ahead of the line: nobody guarded.
  WorldState ahead = w;
  ahead.opponents = {Player(false, 10, {-20.0, 25.0})};
  EXPECT_FALSE(guard.Spot(ahead, 5, line, {-29.0, 20.0}, sp).has_value());
  // Off by default.
  EXPECT_FALSE(ChannelGuard().Spot(w, 5, line, {-29.0, 20.0}, sp).has_value());
  // Side back 5 chasing: he has no spot; centre back 3 takes his channel
  // only with channel_centre_back_covers (2 never: the other side).
  EXPECT_FALSE(guard.Spot(w, 5, line, {-29.0, 20.0}, sp, /*chaser_unum=*/5).has_value());
  EXPECT_FALSE(guard.Spot(w, 3, line, {-30.0, 15.0}, sp, /*chaser_unum=*/5).has_value());
  ProximityAssignerOptions cover = o;
  cover.channel_centre_back_covers = true;
  const ChannelGuard covered(cover);
  const std::optional<Vector2D> three = covered.Spot(w, 3, line, {-30.0, 15.0}, sp, 5);
  ASSERT_TRUE(three.has_value());
  EXPECT_LT(three->Dist(*five), 1e-9);
  EXPECT_FALSE(covered.Spot(w, 3, line, {-30.0, 15.0}, sp, 8).has_value());
  EXPECT_FALSE(covered.Spot(w, 2, line, {-30.0, -5.0}, sp, 5).has_value());
}

}  // namespace
}  // namespace ss2d
