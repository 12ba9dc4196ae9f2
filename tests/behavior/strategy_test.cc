// The strategies end to end on constructed states: every decision is a
// valid body command for the mode over a sweep of modes, positions and
// ball positions; the factory's names.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "service/behavior/chain_strategy.h"
#include "service/behavior/strategy_factory.h"
#include "service/behavior/team/defensive_assigner.h"
#include "service/behavior/team/dynamic_formation.h"
#include "tests/behavior/behavior_test_util.h"

namespace ss2d {
namespace {

using testing_util::DefaultParams;
using testing_util::Player;
using testing_util::PlayOn;

WorldState Crowded(int unum, Vector2D self_pos, Vector2D ball, PlayMode mode) {
  WorldState w = PlayOn(unum, self_pos, 45.0, ball);
  w.play_mode = mode;
  for (int u = 1; u <= 11; ++u) {
    if (u == unum) continue;
    w.teammates.push_back(Player(true, u, DynamicFormation::Base(u) + Vector2D(5.0, 0.0)));
  }
  for (int u = 1; u <= 11; ++u) {
    Vector2D p = -DynamicFormation::Base(u) + Vector2D(-8.0, 3.0);
    w.opponents.push_back(Player(false, u, p, 180.0));
  }
  w.offside_line_x = 20.0;
  return w;
}

// Lets `strategy` decide for self in `w` for `cycles` cycles, the body
// command stepped by the physics and the ball held at `ball`; returns
// self's last position and the first decision's intent in *first_intent.
Vector2D RunWithTheBallHeld(Strategy* strategy, const MatchParams& mp, WorldState w,
                            const Vector2D& ball, int cycles, std::string* first_intent) {
  for (int t = 0; t < cycles; ++t) {
    DecisionStats stats;
    const PlayerCommands c = strategy->Decide(w, mp, {}, &stats);
    if (t == 0) *first_intent = stats.intent;
    testing_util::Step(mp, c.body, &w);
    w.ball.pos = ball;
    w.ball.vel = Vector2D();
  }
  return w.self.pos;
}

TEST(StrategyFactoryTest, Names) {
  for (const std::string& n : StrategyNames()) {
    auto s = MakeStrategy(n);
    ASSERT_NE(s, nullptr) << n;
  }
  EXPECT_EQ(MakeStrategy("rules")->name(), "rules");
  EXPECT_EQ(MakeStrategy("baseline")->name(), "baseline");
  EXPECT_EQ(MakeStrategy("nope"), nullptr);
  const std::string chain = MakeStrategy("chain")->name();
  EXPECT_TRUE(chain == "chain" || chain == "rules");
}

class SweepTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SweepTest, EveryDecisionIsValidForTheMode) {
  const MatchParams mp = DefaultParams();
  const std::vector<PlayMode> modes = {
      {GameMode::kBeforeKickOff, ModeSide::kNone}, {GameMode::kPlayOn, ModeSide::kNone},
      {GameMode::kKickOff, ModeSide::kOurs},       {GameMode::kKickOff, ModeSide::kTheirs},
      {GameMode::kKickIn, ModeSide::kOurs},        {GameMode::kKickIn, ModeSide::kTheirs},
      {GameMode::kFreeKick, ModeSide::kOurs},      {GameMode::kFreeKick, ModeSide::kTheirs},
      {GameMode::kCornerKick, ModeSide::kOurs},    {GameMode::kCornerKick, ModeSide::kTheirs},
      {GameMode::kGoalKick, ModeSide::kOurs},      {GameMode::kGoalKick, ModeSide::kTheirs},
      {GameMode::kGoal, ModeSide::kOurs},          {GameMode::kOffside, ModeSide::kTheirs},
      {GameMode::kGoalieCatch, ModeSide::kOurs},   {GameMode::kTimeOver, ModeSide::kNone},
      {GameMode::kFoulCharge, ModeSide::kTheirs},  {GameMode::kDropBall, ModeSide::kNone},
  };
  const std::vector<Vector2D> balls = {{0, 0}, {-45, -10}, {40, 5}, {20, 33}, {-51, 33}};
  int decisions = 0;
  for (int unum : {1, 2, 6, 9, 10}) {
    auto strategy = MakeStrategy(GetParam());
    ASSERT_NE(strategy, nullptr);
    for (const PlayMode& mode : modes) {
      for (const Vector2D& ball : balls) {
        for (const Vector2D& off :
             {Vector2D(0.5, 0.1), Vector2D(6.0, -3.0), Vector2D(-20.0, 8.0)}) {
          WorldState w = Crowded(unum, ball + off, ball, mode);
          w.cycle = 200 + decisions;
          DecisionStats stats;
          DecisionBudget budget;
          budget.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
          const PlayerCommands c = strategy->Decide(w, mp, budget, &stats);
          SCOPED_TRACE(testing::Message()
                       << "unum " << unum << " mode " << static_cast<int>(mode.mode) << " ball "
                       << ball.x << "," << ball.y);
          testing_util::ExpectValidBody(c, w, mp);
          if (c.say) {
            EXPECT_LE(c.say->size(), 10u);
          }
          ++decisions;
        }
      }
    }
  }
  EXPECT_GT(decisions, 1000);
}

INSTANTIATE_TEST_SUITE_P(All, SweepTest, ::testing::Values("chain", "rules", "baseline"));

TEST(ChainStrategyTest, SetPlayTakerKicksOnceAndThenKeepsOff) {
  const MatchParams mp = DefaultParams();
  auto s = MakeStrategy("rules");
  WorldState w = Crowded(9, {10.0, -33.4}, {10.5, -33.5}, {GameMode::kKickIn, ModeSide::kOurs});
  w.opponents.clear();
  int kicks = 0;
  int first_kick = -1;
  for (int i = 0; i < 40; ++i) {
    w.cycle = 500 + i;
    const PlayerCommands c = s->Decide(w, mp, {}, nullptr);
    if (std::holds_alternative<KickCmd>(c.body)) {
      ++kicks;
      if (first_kick < 0) first_kick = i;
      w.play_mode = PlayMode{GameMode::kPlayOn, ModeSide::kNone};  // the ball stays for the test
    }
  }
  EXPECT_EQ(kicks, 1);
  EXPECT_GE(first_kick, SetPlayOptions{}.wait_cycles);
}

TEST(ChainStrategyTest, DeterministicForTheSameInput) {
  const MatchParams mp = DefaultParams();
  WorldState w = Crowded(7, {0.0, 0.0}, {0.6, 0.0}, {GameMode::kPlayOn, ModeSide::kNone});
  auto a = MakeStrategy("rules");
  auto b = MakeStrategy("rules");
  const PlayerCommands ca = a->Decide(w, mp, {}, nullptr);
  const PlayerCommands cb = b->Decide(w, mp, {}, nullptr);
  ASSERT_EQ(ca.body.index(), cb.body.index());
  if (const KickCmd* k = std::get_if<KickCmd>(&ca.body)) {
    EXPECT_DOUBLE_EQ(k->power, std::get<KickCmd>(cb.body).power);
    EXPECT_DOUBLE_EQ(k->direction, std::get<KickCmd>(cb.body).direction);
  }
}

TEST(ChainStrategyTest, AnnouncedReceiverGoesForThePass) {
  // A pass rolls along y = 10 toward +x; teammate 8 stands right on its
  // path (the fastest by self's world), self (7) is 10 m short of it,
  // facing the path. The formation keeps 7 off the ball; the heard pass
  // (receiver 7) sends it to the ball.
  const MatchParams mp = DefaultParams();
  WorldState w = PlayOn(7, {20.0, 0.0}, 90.0, {5.0, 10.0}, {2.0, 0.0});
  w.teammates.push_back(Player(true, 8, {12.0, 10.5}));
  w.opponents.push_back(Player(false, 5, {40.0, -20.0}, 180.0));
  StrategyConfig config;
  config.receiver_chase_cycles = 10;
  auto without = MakeStrategy("rules", config);
  const PlayerCommands c0 = without->Decide(w, mp, {}, nullptr);
  w.heard_pass = {7, {21.0, 10.0}, w.cycle - 1};
  auto with = MakeStrategy("rules", config);
  const PlayerCommands c1 = with->Decide(w, mp, {}, nullptr);
  const DashCmd* dash = std::get_if<DashCmd>(&c1.body);
  ASSERT_NE(dash, nullptr);
  EXPECT_GT(dash->power, 50.0);
  EXPECT_NEAR(dash->direction, 0.0, 1e-9);
  const DashCmd* dash0 = std::get_if<DashCmd>(&c0.body);
  EXPECT_TRUE(dash0 == nullptr || dash0->power < 50.0 || std::fabs(dash0->direction) > 1.0)
      << "without the heard pass self does not chase";
  // Stale (older than receiver_chase_cycles) or for another player: no effect.
  w.heard_pass = {7, {21.0, 10.0}, w.cycle - 11};
  auto stale = MakeStrategy("rules", config);
  EXPECT_EQ(stale->Decide(w, mp, {}, nullptr).body.index(), c0.body.index());
}

TEST(ChainStrategyTest, NearBallChaserGoesTooWhenOptionSet) {
  // A still ball at (10, 0) in their half; teammate 8 is 1.5 m from it
  // (the fastest), self 2.6 m (within 3 cycles). By default only 8 goes;
  // with team.chase_near_cycles 3 self goes too (DecisionStats::intent).
  const MatchParams mp = DefaultParams();
  WorldState w = PlayOn(7, {12.6, 0.0}, 180.0, {10.0, 0.0}, {0.0, 0.0});
  w.teammates.push_back(Player(true, 8, {8.5, 0.0}, 0.0));
  w.opponents.push_back(Player(false, 5, {40.0, -20.0}, 180.0));
  DecisionStats stats;
  auto plain = MakeStrategy("rules");
  plain->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "intercept");
  ASSERT_GT(stats.self_cycles, stats.teammate_cycles);
  ASSERT_LE(stats.self_cycles, 3);
  StrategyConfig config;
  config.chase_near_cycles = 3;
  auto near = MakeStrategy("rules", config);
  near->Decide(w, mp, {}, &stats);
  EXPECT_STREQ(stats.intent, "intercept");
  // Farther than that: not.
  config.chase_near_cycles = stats.self_cycles - 1;
  auto short_reach = MakeStrategy("rules", config);
  short_reach->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "intercept");
}

TEST(ChainStrategyTest, FastestKeepsItsJobWhenFarBehindTheirHolder) {
  // Their winger dribbles at (-20, -28) toward our goal, the ball at his
  // feet; self (side back 4, goal-side at (-30, -24)) is our fastest to
  // the ball but many cycles behind him. By default self intercepts; with
  // team.chase_their_lead 3 (helios-base's rule) it keeps its formation
  // job, and still goes when within chase_always_cycles of the ball.
  const MatchParams mp = DefaultParams();
  auto intent = [&](int lead, Vector2D self_pos, DecisionStats* stats) {
    StrategyConfig config;
    config.chase_their_lead = lead;
    auto strategy = MakeStrategy("rules", config);
    const Vector2D ball(-20.0, -28.0);
    WorldState w = PlayOn(4, self_pos, 0.0, ball, {-0.6, 0.0});
    w.opponents.push_back(Player(false, 11, ball + Vector2D(0.4, 0.0), 180.0));
    w.opponents.push_back(Player(false, 1, {51.0, 0.0}, 180.0));
    w.teammates.push_back(Player(true, 8, {10.0, 0.0}, 180.0));
    strategy->Decide(w, mp, {}, stats);
    return std::string(stats->intent);
  };
  DecisionStats stats;
  EXPECT_EQ(intent(1000, {-30.0, -24.0}, &stats), "intercept");
  ASSERT_GT(stats.self_cycles, stats.opponent_cycles + 3);
  ASSERT_GT(stats.self_cycles, 3);
  EXPECT_NE(intent(3, {-30.0, -24.0}, &stats), "intercept");
  // Next to the ball: within chase_always_cycles, it goes.
  EXPECT_EQ(intent(3, {-21.5, -27.0}, &stats), "intercept");
  ASSERT_LE(stats.self_cycles, 3);
}

TEST(ChainStrategyTest, AttentionToTheHolderIsSentWhenItChanges) {
  // Teammate 8 has the ball; self (7) listens to him, once.
  const MatchParams mp = DefaultParams();
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {10.0, 0.0});
  w.teammates.push_back(Player(true, 8, {10.5, 0.0}));
  w.opponents.push_back(Player(false, 5, {40.0, -20.0}, 180.0));
  auto s = MakeStrategy("rules");  // attend_ball_holder is the default
  const PlayerCommands c0 = s->Decide(w, mp, {}, nullptr);
  ASSERT_TRUE(c0.attention_to.has_value());
  EXPECT_FALSE(c0.attention_to->off);
  EXPECT_TRUE(c0.attention_to->our_team);
  EXPECT_EQ(c0.attention_to->unum, 8);
  w.cycle += 1;
  EXPECT_FALSE(s->Decide(w, mp, {}, nullptr).attention_to.has_value());
  // The ball leaves him: attention off.
  w.cycle += 1;
  w.ball.pos = {30.0, 0.0};
  const PlayerCommands c2 = s->Decide(w, mp, {}, nullptr);
  ASSERT_TRUE(c2.attention_to.has_value());
  EXPECT_TRUE(c2.attention_to->off);
  // Off: never sent.
  StrategyConfig config;
  config.say.attend_ball_holder = false;
  auto plain = MakeStrategy("rules", config);
  w.ball.pos = {10.0, 0.0};
  EXPECT_FALSE(plain->Decide(w, mp, {}, nullptr).attention_to.has_value());
}

TEST(ChainStrategyTest, MarksOnlyWithTheBallAtOurByLine) {
  // Their winger has the ball at our by-line corner; their forward waits
  // free near our far post (session 19: a pass across to him scored).
  // With team.mark_at_by_line the field player the assigner gives him
  // runs to his goal-side mark spot; without it, and with the ball
  // elsewhere, that player keeps to his formation home.
  const MatchParams mp = DefaultParams();
  const ServerParam& sp = mp.server;
  const Vector2D corner_ball(-50.0, 22.0);
  const Vector2D forward(-45.0, -6.0);
  auto world_for = [&](const Vector2D& ball, int self_unum, const Vector2D& self_pos) {
    WorldState w = PlayOn(self_unum, self_pos, 180.0, ball);
    w.opponents.push_back(Player(false, 9, ball + Vector2D(-0.6, 0.4), -90.0));
    w.opponents.push_back(Player(false, 10, forward, 0.0));
    w.opponents.push_back(Player(false, 1, {50.0, 0.0}, 180.0));
    // A teammate presses the winger (he is the chaser).
    if (self_unum != 3) w.teammates.push_back(Player(true, 3, ball + Vector2D(1.0, -1.0), 90.0));
    return w;
  };
  // The marker and his spot, as the assigner sees them.
  const ProximityAssigner assigner;
  ASSERT_FALSE(assigner.Zones(corner_ball).empty());
  const DynamicFormation formation;
  const WorldState probe = world_for(corner_ball, 2, {-40.0, 0.0});
  TeamHomes homes{};
  for (int u = 1; u <= 11; ++u) {
    homes[static_cast<size_t>(u)] = formation.Home(u, probe, TeamPhase::kDefend, sp);
  }
  const MarkAssignment marks = assigner.Assign(probe, homes, /*chaser_unum=*/3, sp);
  int marker = 0;
  for (int u = 2; u <= 11; ++u) {
    if (marks.opponent[static_cast<size_t>(u)] == 1) marker = u;
  }
  ASSERT_GT(marker, 0);
  const Vector2D spot = marks.spot[static_cast<size_t>(marker)];
  const Vector2D home = homes[static_cast<size_t>(marker)];
  ASSERT_GT(home.Dist(spot), 3.0);
  // 20 cycles from his home (the ball and the opponents stay).
  auto run = [&](bool option, const Vector2D& ball) {
    StrategyConfig config;
    config.mark_at_by_line = option;
    config.press_x = -60.0;  // one chaser (teammate 3), not a second one
    auto strategy = MakeStrategy("rules", config);
    std::string intent;
    return RunWithTheBallHeld(strategy.get(), mp, world_for(ball, marker, home), ball, 20, &intent);
  };
  EXPECT_LT(run(true, corner_ball).Dist(spot), 1.0);
  EXPECT_GT(run(false, corner_ball).Dist(spot), 2.0);
  // The ball in midfield: no marking, the option changes nothing.
  const Vector2D mid_ball(-10.0, 22.0);
  EXPECT_LT(run(true, mid_ball).Dist(run(false, mid_ball)), 1e-9);
}

TEST(ChainStrategyTest, RunsToTheCutbackSpotWhileOurBallIsWideAtTheirByLine) {
  // Our winger 9 holds the ball wide at their by-line; midfielder 8 is the
  // nearest to the cut-back spot. With support.cutback_min_ball_x he runs
  // there in 15 cycles (intent support_cutback); without it he does not.
  const MatchParams mp = DefaultParams();
  const Vector2D ball(45.0, 24.0);
  auto run = [&](double min_ball_x, std::string* intent) {
    StrategyConfig config;
    config.support.cutback_min_ball_x = min_ball_x;
    config.support.cutback_back_dist = 10.0;  // the cut-back spot of session 20
    config.support.cutback_y_share = 0.3;
    auto strategy = MakeStrategy("rules", config);
    WorldState w = PlayOn(8, {28.0, 12.0}, 0.0, ball);
    w.offside_line_x = 48.0;
    w.teammates.push_back(Player(true, 9, ball + Vector2D(-0.5, 0.0), 0.0));
    w.opponents.push_back(Player(false, 1, {51.0, 0.0}, 180.0));
    return RunWithTheBallHeld(strategy.get(), mp, w, ball, 15, intent);
  };
  const Vector2D spot(35.0, 24.0 * 0.3);
  std::string on_intent, off_intent;
  EXPECT_LT(run(30.0, &on_intent).Dist(spot), 1.0);
  EXPECT_EQ(on_intent, "support_cutback");
  EXPECT_GT(run(1000.0, &off_intent).Dist(spot), 2.0);
  EXPECT_EQ(off_intent, "position");
}

TEST(ChainStrategyTest, FormationFollowsTheBallToWhereItIsControlled) {
  // Our pass along y = 10 from (-10, 10) at 2.5 m/cycle reaches midfielder 8
  // near (8, 10) in about 9 cycles. Forward 11 (at (0, -20), not the
  // receiver) runs to his home; with team.formation_reach_max_step the home
  // is placed for the ball at the receiver (front_x_share 0.55 of 18 m:
  // about 10 m further up), without it for the ball at (-10, 10). The
  // decision trace says where the run goes (DecisionStats::target).
  const MatchParams mp = DefaultParams();
  auto target = [&](int max_step, Vector2D ball_vel) {
    StrategyConfig config;
    config.formation_reach_max_step = max_step;
    auto strategy = MakeStrategy("rules", config);
    WorldState w = PlayOn(11, {0.0, -20.0}, 0.0, {-10.0, 10.0}, ball_vel);
    w.offside_line_x = 30.0;
    w.teammates.push_back(Player(true, 8, {10.0, 10.5}, 180.0));
    w.opponents.push_back(Player(false, 1, {51.0, 0.0}, 180.0));
    DecisionStats stats;
    strategy->Decide(w, mp, {}, &stats);
    EXPECT_STREQ(stats.intent, "position");
    EXPECT_TRUE(stats.target.has_value());
    return stats.target.value_or(Vector2D(-1000.0, -1000.0));
  };
  const Vector2D pass(2.5, 0.0);
  const Vector2D now = target(0, pass);
  const Vector2D at_reach = target(1000, pass);
  EXPECT_GT(at_reach.x - now.x, 7.0);
  EXPECT_LT(at_reach.x - now.x, 13.0);
  // A capped look-ahead moves it less; a ball at rest not at all.
  const Vector2D capped = target(3, pass);
  EXPECT_GT(capped.x, now.x + 1.0);
  EXPECT_LT(capped.x, at_reach.x - 1.0);
  EXPECT_LT(target(1000, Vector2D()).Dist(target(0, Vector2D())), 1e-9);
}

TEST(ChainStrategyTest, SideBackGuardsTheWingerInHisChannel) {
  // Their midfielder has the ball at (-15, 18); their winger waits in our
  // side back 5's channel at (-29, 27), level with our back line. With
  // marking.channel_min_abs_y the side back runs goal-side of him (intent
  // mark_channel) in 20 cycles; without it he keeps his home.
  const MatchParams mp = DefaultParams();
  const Vector2D ball(-15.0, 18.0);
  const Vector2D winger(-29.0, 27.0);
  auto run = [&](double min_abs_y, std::string* intent) {
    StrategyConfig config;
    config.marking.channel_min_abs_y = min_abs_y;
    auto strategy = MakeStrategy("rules", config);
    WorldState w = PlayOn(5, {-28.0, 18.0}, 180.0, ball);
    w.opponents.push_back(Player(false, 8, ball + Vector2D(-0.6, 0.0), 180.0));
    w.opponents.push_back(Player(false, 11, winger, 180.0));
    w.opponents.push_back(Player(false, 1, {50.0, 0.0}, 180.0));
    // 8 presses, 7 blocks the dribble lane.
    w.teammates.push_back(Player(true, 8, ball + Vector2D(-1.5, -1.5), 0.0));
    w.teammates.push_back(Player(true, 7, ball + Vector2D(-3.0, 1.0), 0.0));
    return RunWithTheBallHeld(strategy.get(), mp, w, ball, 20, intent);
  };
  const Vector2D spot = winger + Vector2D(-ProximityAssignerOptions().channel_goal_side_dist,
                                          -ProximityAssignerOptions().channel_inside_dist);
  std::string on_intent, off_intent;
  EXPECT_LT(run(14.0, &on_intent).Dist(spot), 1.0);
  EXPECT_EQ(on_intent, "mark_channel");
  EXPECT_GT(run(1000.0, &off_intent).Dist(spot), 3.0);
  EXPECT_EQ(off_intent, "position");
}

TEST(ChainStrategyTest, SideBackGuardsTheChannelAtTheirKickIn) {
  // Their kick-in at (-15, 34); their winger waits in side back 5's channel
  // at (-29, 27). With marking.channel_at_kick_ins the side back stands
  // goal-side of him (intent mark_channel); without it he keeps his home.
  const MatchParams mp = DefaultParams();
  const Vector2D ball(-15.0, 34.0);
  const Vector2D winger(-29.0, 27.0);
  auto decide = [&](bool at_kick_ins, std::string* intent) {
    StrategyConfig config;
    config.marking.channel_min_abs_y = 14.0;
    config.marking.channel_at_kick_ins = at_kick_ins;
    auto strategy = MakeStrategy("rules", config);
    WorldState w = PlayOn(5, {-31.0, 26.0}, 180.0, ball);
    w.play_mode = PlayMode{GameMode::kKickIn, ModeSide::kTheirs};
    w.opponents.push_back(Player(false, 8, ball + Vector2D(0.0, 0.6), -90.0));
    w.opponents.push_back(Player(false, 11, winger, 180.0));
    DecisionStats stats;
    const PlayerCommands c = strategy->Decide(w, mp, {}, &stats);
    *intent = stats.intent;
    return c;
  };
  std::string on_intent, off_intent;
  const PlayerCommands on = decide(true, &on_intent);
  EXPECT_EQ(on_intent, "mark_channel");
  // Already at the spot (-31, 26): no dash away from it.
  EXPECT_FALSE(std::holds_alternative<DashCmd>(on.body));
  const PlayerCommands off = decide(false, &off_intent);
  EXPECT_EQ(off_intent, "position");
  EXPECT_TRUE(std::holds_alternative<DashCmd>(off.body) ||
              std::holds_alternative<TurnCmd>(off.body));
}

TEST(ChainStrategyTest, SecondChaserOnlyWithinPressMaxAbsY) {
  // Their winger has the ball at our by-line corner and teammate 3 presses
  // him. Below press_x a second of ours goes too; with press_max_abs_y at
  // the penalty area's width he does not while the ball is wider, and
  // still does with the ball inside that width.
  const MatchParams mp = DefaultParams();
  auto intent = [&](double max_abs_y, const Vector2D& ball) {
    WorldState w = PlayOn(2, {-44.0, 4.4}, 180.0, ball);
    w.opponents.push_back(Player(false, 9, ball + Vector2D(-0.6, 0.4), -90.0));
    w.opponents.push_back(Player(false, 1, {50.0, 0.0}, 180.0));
    w.teammates.push_back(Player(true, 3, ball + Vector2D(1.0, -1.0), 90.0));
    StrategyConfig config;
    config.press_max_abs_y = max_abs_y;
    DecisionStats stats;
    MakeStrategy("rules", config)->Decide(w, mp, {}, &stats);
    return std::string(stats.intent);
  };
  const Vector2D corner(-50.0, 22.0);
  ASSERT_EQ(intent(1000.0, corner), "intercept");
  EXPECT_NE(intent(20.16, corner), "intercept");
  EXPECT_EQ(intent(20.16, Vector2D(-47.0, 12.0)), "intercept");
}

TEST(ChainStrategyTest, HolderLooksAtAStaleOpponentBeforeDeciding) {
  // Self holds a still ball at (0, 0) facing their goal; opponent 6, unseen
  // for 5 cycles, stands 8 m to the left, the others far away (nobody
  // reaches the ball within 4 cycles). With look_first.max_looks 1 the
  // first decision keeps the ball (no kick away) and turns the neck toward
  // him; the next cycle of the same possession decides as before.
  const MatchParams mp = DefaultParams();
  WorldState w = PlayOn(7, {0.0, 0.0}, 0.0, {0.6, 0.0}, {0.0, 0.0});
  PlayerState stale = Player(false, 6, {0.0, 8.0}, 0.0);
  stale.pos_count = 5;
  w.opponents.push_back(stale);
  w.opponents.push_back(Player(false, 1, {50.0, 0.0}, 180.0));
  w.teammates.push_back(Player(true, 9, {15.0, -5.0}, 0.0));
  StrategyConfig config;
  config.look_first.max_looks = 1;
  auto strategy = MakeStrategy("rules", config);
  DecisionStats stats;
  const PlayerCommands first = strategy->Decide(w, mp, {}, &stats);
  EXPECT_STREQ(stats.intent, "on_ball_look");
  if (const KickCmd* k = std::get_if<KickCmd>(&first.body)) {
    EXPECT_LT(k->power, 30.0);  // a touch that keeps the ball, not a pass
  }
  ASSERT_TRUE(first.turn_neck.has_value());
  EXPECT_GT(w.self.neck + *first.turn_neck, 50.0);  // to the left, toward him
  w.cycle += 1;
  strategy->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "on_ball_look");
  // Seen this cycle: no look, the default decides at once.
  w.cycle += 20;
  w.opponents[0].pos_count = 0;
  strategy->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "on_ball_look");
  // Unseen again, but an opponent at the ball: no time to look.
  w.cycle += 20;
  w.opponents[0].pos_count = 5;
  w.opponents.push_back(Player(false, 8, {1.8, 0.8}, 180.0));
  strategy->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "on_ball_look");
  // The default (max_looks 0) never looks.
  w.opponents.pop_back();
  w.cycle += 20;
  MakeStrategy("rules")->Decide(w, mp, {}, &stats);
  EXPECT_STRNE(stats.intent, "on_ball_look");
}

}  // namespace
}  // namespace ss2d
