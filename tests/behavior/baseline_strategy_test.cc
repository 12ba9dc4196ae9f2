// The baseline strategy and its parts on constructed world states.
#include "service/behavior/baseline_strategy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "service/behavior/basic_skills.h"
#include "service/behavior/formation.h"

namespace ss2d {
namespace {

MatchParams Params() {
  MatchParams mp;
  mp.types.push_back(PlayerType{}.Derive(mp.server));
  return mp;
}

WorldState PlayOnState(int unum, Vector2D self_pos, Vector2D ball) {
  WorldState w;
  w.cycle = 100;
  w.our_side = Side::kLeft;
  w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};
  w.self.unum = unum;
  w.self.goalie = unum == 1;
  w.self.pos = self_pos;
  w.self.localized = true;
  w.ball.pos = ball;
  w.ball.pos_count = 0;
  w.offside_line_x = 52.5;
  w.from_fullstate = true;
  return w;
}

PlayerState Mate(int unum, Vector2D pos) {
  PlayerState p;
  p.ours = true;
  p.unum = unum;
  p.goalie = unum == 1;
  p.pos = pos;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

// Checks the body command is one the server accepts in the mode.
void ExpectValidBody(const PlayerCommands& c, const WorldState& w, const MatchParams& mp) {
  ASSERT_FALSE(std::holds_alternative<std::monostate>(c.body));
  if (std::holds_alternative<MoveCmd>(c.body)) {
    EXPECT_TRUE(w.play_mode.AllowsMove());
  }
  if (std::holds_alternative<CatchCmd>(c.body)) {
    EXPECT_TRUE(w.self.goalie);
    EXPECT_TRUE(w.play_mode.CatchAllowed());
  }
  if (const KickCmd* k = std::get_if<KickCmd>(&c.body)) {
    EXPECT_TRUE(w.play_mode.KickAllowed());
    EXPECT_LE(w.self.pos.Dist(w.ball.pos), mp.Type(w.self.type_id).kickable_area);
    EXPECT_LE(k->power, mp.server.max_power);
    EXPECT_GE(k->power, 0.0);
  }
  if (const DashCmd* d = std::get_if<DashCmd>(&c.body)) {
    EXPECT_LE(d->power, mp.server.max_dash_power);
    EXPECT_GE(d->power, mp.server.min_dash_power);
  }
  if (const TurnCmd* t = std::get_if<TurnCmd>(&c.body)) {
    EXPECT_LE(std::fabs(t->moment), mp.server.max_moment);
  }
}

PlayerCommands Decide(BaselineStrategy& s, const WorldState& w, const MatchParams& mp) {
  DecisionStats stats;
  PlayerCommands c = s.Decide(w, mp, DecisionBudget{}, &stats);
  ExpectValidBody(c, w, mp);
  return c;
}

TEST(FormationTest, KickOffPositionsInOurHalfOutsideCircle) {
  const ServerParam sp;
  const Formation f;
  for (int unum = 1; unum <= 11; ++unum) {
    for (bool ours : {true, false}) {
      const Vector2D p = f.KickOff(unum, ours, sp);
      EXPECT_LT(p.x, 0.0) << unum;
      EXPECT_LE(std::fabs(p.y), sp.pitch_width / 2) << unum;
      if (!(ours && unum == Formation::kKickOffTaker)) {
        EXPECT_GT(p.Length(), sp.center_circle_r) << unum << " ours=" << ours;
      }
    }
  }
  EXPECT_LT(f.KickOff(Formation::kKickOffTaker, true, sp).Length(), 1.0);
}

TEST(FormationTest, HomeFollowsBallAndStaysOnside) {
  const ServerParam sp;
  const Formation f;
  const Vector2D back = f.Home(7, {-30, 0}, 52.5, sp);
  const Vector2D fwd = f.Home(7, {30, 0}, 52.5, sp);
  EXPECT_GT(fwd.x, back.x);
  const Vector2D striker = f.Home(10, {40, 0}, 20.0, sp);
  EXPECT_LE(striker.x, 20.0);
  for (int unum = 1; unum <= 11; ++unum) {
    const Vector2D p = f.Home(unum, {50, 30}, 52.5, sp);
    EXPECT_LE(std::fabs(p.x), sp.pitch_length / 2);
    EXPECT_LE(std::fabs(p.y), sp.pitch_width / 2);
  }
}

TEST(BasicSkillsTest, KickPowerGivesWantedSpeed) {
  const MatchParams mp = Params();
  const PlayerType& type = mp.types[0];
  SelfState self;
  self.body = 0;
  BallState ball;
  ball.pos = {0.7, 0.0};  // in front, gap = 0.7 - 0.385 = 0.315
  const auto kick = KickTo(self, type, mp.server, ball, {20, 0}, 1.5);
  ASSERT_TRUE(kick.has_value());
  const double eff = type.kick_power_rate * (1 - 0.25 * 0.315 / type.kickable_margin);
  EXPECT_NEAR(kick->power * eff, 1.5, 1e-6);
  EXPECT_NEAR(kick->direction, 0.0, 1e-9);

  // Too far to kick.
  ball.pos = {2.0, 0.0};
  EXPECT_FALSE(KickTo(self, type, mp.server, ball, {20, 0}, 1.5).has_value());
}

TEST(BasicSkillsTest, KickCancelsBallVelocity) {
  const MatchParams mp = Params();
  SelfState self;
  BallState ball;
  ball.pos = {0.5, 0.0};
  ball.vel = {0.0, 0.5};  // moving sideways
  const auto kick = KickTo(self, mp.types[0], mp.server, ball, {0.5, -20}, 1.0);
  ASSERT_TRUE(kick.has_value());
  // Resulting velocity ball.vel + accel must point at the target (-y).
  const double eff = KickPowerFactor(self, mp.types[0], mp.server, ball.pos);
  const Vector2D v = ball.vel + Vector2D::Polar(kick->power * eff, kick->direction);
  EXPECT_NEAR(v.x, 0.0, 1e-6);
  EXPECT_NEAR(v.y, -1.0, 1e-6);
}

TEST(BasicSkillsTest, GoToPointTurnsThenDashes) {
  const MatchParams mp = Params();
  SelfState self;
  self.body = 90;
  auto cmd = GoToPoint(self, mp.types[0], mp.server, {10, 0});
  ASSERT_TRUE(cmd.has_value());
  const TurnCmd* turn = std::get_if<TurnCmd>(&*cmd);
  ASSERT_NE(turn, nullptr);
  EXPECT_NEAR(turn->moment, -90, 1e-9);  // at rest: moment = angle
  self.body = 0;
  cmd = GoToPoint(self, mp.types[0], mp.server, {10, 0});
  ASSERT_TRUE(cmd.has_value());
  ASSERT_TRUE(std::holds_alternative<DashCmd>(*cmd));
  EXPECT_DOUBLE_EQ(std::get<DashCmd>(*cmd).power, 100);
  EXPECT_FALSE(GoToPoint(self, mp.types[0], mp.server, {0.5, 0}).has_value());
}

TEST(BasicSkillsTest, TurnAccountsForInertia) {
  const MatchParams mp = Params();
  SelfState self;
  self.vel = {0.2, 0};
  const TurnCmd t = TurnBodyTo(self, mp.types[0], mp.server, {0.2, 10});
  EXPECT_NEAR(t.moment, 90 * (1 + 5.0 * 0.2), 1e-9);
}

TEST(BasicSkillsTest, NeckStaysInRange) {
  const ServerParam sp;
  SelfState self;
  self.neck = 0;
  EXPECT_NEAR(NeckToPoint(self, sp, {0, 10}), 90, 1e-9);
  EXPECT_NEAR(NeckToPoint(self, sp, {-10, 0.01}), 90, 1e-9);  // clamped
  self.neck = 30;
  EXPECT_NEAR(NeckToPoint(self, sp, {10, 0}), -30, 1e-9);
}

TEST(BaselineStrategyTest, NameAndFactory) {
  std::unique_ptr<Strategy> s = MakeBaselineStrategy();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->name(), "baseline");
}

TEST(BaselineStrategyTest, MovesBeforeKickOff) {
  const MatchParams mp = Params();
  const Formation formation;
  for (int unum = 1; unum <= 11; ++unum) {
    BaselineStrategy s;
    WorldState w = PlayOnState(unum, {-3, -37}, {0, 0});
    w.cycle = 0;
    w.play_mode = PlayMode{GameMode::kBeforeKickOff, ModeSide::kNone};
    const PlayerCommands c = Decide(s, w, mp);
    const MoveCmd* move = std::get_if<MoveCmd>(&c.body);
    ASSERT_NE(move, nullptr) << unum;
    EXPECT_EQ(move->pos, formation.KickOff(unum, /*our_kickoff=*/true, mp.server));
    EXPECT_LT(move->pos.x, 0.0);

    // Once there, it no longer moves.
    w.self.pos = move->pos;
    EXPECT_FALSE(std::holds_alternative<MoveCmd>(Decide(s, w, mp).body)) << unum;
  }
}

TEST(BaselineStrategyTest, MovesBeforeLocalizedAndAfterGoals) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(10, {}, {});
  w.self.localized = false;
  w.play_mode = PlayMode{GameMode::kBeforeKickOff, ModeSide::kNone};
  EXPECT_TRUE(std::holds_alternative<MoveCmd>(Decide(s, w, mp).body));

  // They scored: we kick off, so 10 goes next to the ball.
  w = PlayOnState(10, {30, 5}, {0, 0});
  w.play_mode = PlayMode{GameMode::kGoal, ModeSide::kTheirs};
  const PlayerCommands c = Decide(s, w, mp);
  ASSERT_TRUE(std::holds_alternative<MoveCmd>(c.body));
  EXPECT_LT(std::get<MoveCmd>(c.body).pos.Length(), 1.0);
  // We scored: 10 stays outside the centre circle.
  w.play_mode = PlayMode{GameMode::kGoal, ModeSide::kOurs};
  const PlayerCommands c2 = Decide(s, w, mp);
  ASSERT_TRUE(std::holds_alternative<MoveCmd>(c2.body));
  EXPECT_GT(std::get<MoveCmd>(c2.body).pos.Length(), mp.server.center_circle_r);
}

TEST(BaselineStrategyTest, NearestKicksTowardGoal) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(9, {0, 0}, {0.6, 0});
  w.teammates.push_back(Mate(10, {-10, 0}));
  const PlayerCommands c = Decide(s, w, mp);
  const KickCmd* kick = std::get_if<KickCmd>(&c.body);
  ASSERT_NE(kick, nullptr);
  EXPECT_GT(kick->power, 0.0);
  EXPECT_LT(std::fabs(kick->direction), 10.0);  // goal is straight ahead (+x)
}

TEST(BaselineStrategyTest, ShootsNearGoal) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(10, {40, 0}, {40.6, 0});
  const PlayerCommands c = Decide(s, w, mp);
  const KickCmd* kick = std::get_if<KickCmd>(&c.body);
  ASSERT_NE(kick, nullptr);
  // A full-speed shot: the kick reaches ball_accel_max (or max power).
  const double eff = KickPowerFactor(w.self, mp.types[0], mp.server, w.ball.pos);
  EXPECT_NEAR(std::min(kick->power * eff, mp.server.ball_accel_max),
              std::min(mp.server.max_power * eff, mp.server.ball_speed_max), 1e-6);
  const Vector2D heading = Vector2D::Polar(1, kick->direction);
  // Aimed inside the goal mouth (|y| < 7.01 at x = 52.5).
  const double y_at_goal = w.ball.pos.y + heading.y / heading.x * (52.5 - w.ball.pos.x);
  EXPECT_LT(std::fabs(y_at_goal), mp.server.goal_width / 2);
}

TEST(BaselineStrategyTest, FastestChasesOthersGoHome) {
  const MatchParams mp = Params();
  WorldState w = PlayOnState(7, {0, 0}, {10, 0});
  w.self.body = 0;
  w.teammates.push_back(Mate(8, {30, 20}));
  BaselineStrategy s7;
  const PlayerCommands c7 = Decide(s7, w, mp);
  ASSERT_TRUE(std::holds_alternative<DashCmd>(c7.body));  // straight at the ball
  EXPECT_DOUBLE_EQ(std::get<DashCmd>(c7.body).power, 100.0);

  // Same ball, but 8 is now the one close to it: 7 goes to its home.
  WorldState w8 = w;
  w8.teammates[0].pos = {11, 0};
  w8.self.pos = Formation().Home(7, w8.ball.pos, w8.offside_line_x, mp.server);
  BaselineStrategy s7b;
  const PlayerCommands c = Decide(s7b, w8, mp);
  // At home: just faces the ball.
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(c.body));
}

TEST(BaselineStrategyTest, SetPlayNearestGoesAndPasses) {
  const MatchParams mp = Params();
  WorldState w = PlayOnState(9, {0, -30}, {5, -34});
  w.play_mode = PlayMode{GameMode::kKickIn, ModeSide::kOurs};
  w.teammates.push_back(Mate(10, {10, -15}));
  BaselineStrategy s;
  const PlayerCommands go = Decide(s, w, mp);
  EXPECT_TRUE(std::holds_alternative<TurnCmd>(go.body) || std::holds_alternative<DashCmd>(go.body));

  // At the ball: pass to 10.
  w.self.pos = {5, -33.4};
  w.self.body = 90;
  const PlayerCommands pass = Decide(s, w, mp);
  const KickCmd* kick = std::get_if<KickCmd>(&pass.body);
  ASSERT_NE(kick, nullptr);
  const double to_mate = (Vector2D(10, -15) - w.ball.pos).Angle();
  EXPECT_NEAR(AngleDiff(w.self.body + kick->direction, to_mate), 0.0, 1.0);

  // Play resumes; the kicker keeps off the ball (free_kick_fault) while
  // nobody else has touched it.
  w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};
  w.cycle += 1;
  w.ball.vel = {0.5, 1.5};
  const PlayerCommands after = Decide(s, w, mp);
  EXPECT_FALSE(std::holds_alternative<KickCmd>(after.body));
  // Someone else kicked: the kicker may play again.
  w.teammates[0].kicking = true;
  w.cycle += 1;
  const PlayerCommands later = Decide(s, w, mp);
  EXPECT_TRUE(std::holds_alternative<KickCmd>(later.body));
}

TEST(BaselineStrategyTest, NoKickInOffenceStoppage) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(9, {0, 0}, {0.5, 0});
  w.play_mode = PlayMode{GameMode::kOffside, ModeSide::kTheirs};  // our free kick next
  EXPECT_FALSE(std::holds_alternative<KickCmd>(Decide(s, w, mp).body));
}

TEST(BaselineStrategyTest, GoalieCatches) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(1, {-50, 0}, {-49.2, 0.5});
  w.ball.vel = {-1.0, 0.0};
  w.teammates.push_back(Mate(2, {-40, 0}));
  const PlayerCommands c = Decide(s, w, mp);
  const CatchCmd* catch_cmd = std::get_if<CatchCmd>(&c.body);
  ASSERT_NE(catch_cmd, nullptr);
  EXPECT_NEAR(catch_cmd->direction, (w.ball.pos - w.self.pos).Angle(), 1e-9);
  // Just out of reach (catchable_area_l = 1.2 for the default type).
  BaselineStrategy s2;
  WorldState far = w;
  far.ball.pos = {-48.75, 0.0};
  EXPECT_FALSE(std::holds_alternative<CatchCmd>(Decide(s2, far, mp).body));
  // The catch ban: no second attempt next cycle.
  w.cycle += 1;
  EXPECT_FALSE(std::holds_alternative<CatchCmd>(Decide(s, w, mp).body));
}

TEST(BaselineStrategyTest, GoalieDoesNotCatchOutsideArea) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(1, {-35.5, 0}, {-34.8, 0});
  EXPECT_FALSE(std::holds_alternative<CatchCmd>(Decide(s, w, mp).body));
  // Not in a set play either.
  w = PlayOnState(1, {-50, 0}, {-49.5, 0});
  w.play_mode = PlayMode{GameMode::kFreeKick, ModeSide::kTheirs};
  EXPECT_FALSE(std::holds_alternative<CatchCmd>(Decide(s, w, mp).body));
}

TEST(BaselineStrategyTest, GoalieKicksLongAfterCatch) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(1, {-48, 2}, {-47.615, 2});  // held: gap 0
  w.play_mode = PlayMode{GameMode::kGoalieCatch, ModeSide::kOurs};
  const PlayerCommands c = Decide(s, w, mp);
  const KickCmd* kick = std::get_if<KickCmd>(&c.body);
  ASSERT_NE(kick, nullptr);
  EXPECT_GT(kick->power, 90.0);
  EXPECT_LT(std::fabs(kick->direction), 60.0);  // up-field
}

TEST(BaselineStrategyTest, GoaliePositionsBetweenBallAndGoal) {
  const MatchParams mp = Params();
  BaselineStrategy s;
  WorldState w = PlayOnState(1, {-52, 10}, {-20, -10});
  w.teammates.push_back(Mate(4, {-21, -10}));
  const PlayerCommands c = Decide(s, w, mp);
  // Far from the guard spot on the goal-ball line: turns or dashes there.
  ASSERT_TRUE(std::holds_alternative<TurnCmd>(c.body) || std::holds_alternative<DashCmd>(c.body));
  const Vector2D guard = Vector2D(-52.5, 0) + (w.ball.pos - Vector2D(-52.5, 0)).WithLength(3.0);
  if (const TurnCmd* t = std::get_if<TurnCmd>(&c.body)) {
    EXPECT_NEAR(AngleDiff(w.self.body + t->moment, (guard - w.self.pos).Angle()), 0.0, 1e-6);
  }
}

TEST(BaselineStrategyTest, EveryDecisionHasAValidBody) {
  const MatchParams mp = Params();
  const GameMode modes[] = {GameMode::kUnknown,  GameMode::kBeforeKickOff, GameMode::kTimeOver,
                            GameMode::kPlayOn,   GameMode::kKickOff,       GameMode::kKickIn,
                            GameMode::kFreeKick, GameMode::kCornerKick,    GameMode::kGoalKick,
                            GameMode::kGoal,     GameMode::kOffside,       GameMode::kGoalieCatch,
                            GameMode::kDropBall, GameMode::kBackPass,      GameMode::kPenaltySetup};
  const ModeSide sides[] = {ModeSide::kNone, ModeSide::kOurs, ModeSide::kTheirs};
  const Vector2D balls[] = {{0, 0}, {-49, 1}, {45, -20}, {-30, 33}};
  int decisions = 0;
  for (int unum : {1, 2, 7, 10}) {
    for (GameMode m : modes) {
      for (ModeSide side : sides) {
        for (const Vector2D& ball : balls) {
          for (bool localized : {true, false}) {
            BaselineStrategy s;
            WorldState w = PlayOnState(unum, ball + Vector2D(0.5, 0.2), ball);
            w.self.localized = localized;
            w.play_mode = PlayMode{m, side};
            w.teammates.push_back(Mate(unum == 5 ? 6 : 5, {-20, 0}));
            Decide(s, w, mp);
            ++decisions;
          }
        }
      }
    }
  }
  EXPECT_EQ(decisions, 4 * 15 * 3 * 4 * 2);
}

}  // namespace
}  // namespace ss2d
