// Unit tests of the proxy runtime's pure parts: the fallback policy, the
// stats summary and the e2e command checker. No sockets, no timing.
#include <string>

#include "client-agent/runtime/fallback_policy.h"
#include "client-agent/runtime/stats.h"
#include "gtest/gtest.h"
#include "tests/e2e/command_checker.h"

namespace ss2d::agent {
namespace {

using brain::v1::ServerMessage;

ServerMessage Referee(const std::string& text) {
  ServerMessage m;
  m.mutable_hear()->set_referee(text);
  return m;
}

ServerMessage SeeBall(double distance, double direction) {
  ServerMessage m;
  m.mutable_see()->set_ball_seen(true);
  m.mutable_see()->mutable_ball()->set_distance(distance);
  m.mutable_see()->mutable_ball()->set_direction(direction);
  return m;
}

FallbackPolicy PolicyFor(int unum, const std::string& play_mode) {
  FallbackPolicy policy;
  brain::v1::InitReply init;
  init.set_unum(unum);
  init.set_play_mode(play_mode);
  policy.SetInit(init);
  return policy;
}

TEST(FallbackPolicyTest, MovesToItsFormationSpotBeforeKickOff) {
  FallbackPolicy policy = PolicyFor(7, "before_kick_off");
  const brain::v1::PlayerCommands c = policy.Decide();
  ASSERT_TRUE(c.body().has_move());
  EXPECT_EQ(c.body().move().x(), FormationSpotFor(7).x);
  EXPECT_EQ(c.body().move().y(), FormationSpotFor(7).y);
  EXPECT_LT(c.body().move().x(), 0);
  EXPECT_EQ(policy.count(), 1);
}

TEST(FallbackPolicyTest, EveryFormationSpotIsInOurHalfAndDistinct) {
  for (int unum = 1; unum <= 11; ++unum) {
    EXPECT_LT(FormationSpotFor(unum).x, -9.15) << unum;  // outside the center circle
    for (int other = 1; other < unum; ++other) {
      EXPECT_FALSE(FormationSpotFor(unum).x == FormationSpotFor(other).x &&
                   FormationSpotFor(unum).y == FormationSpotFor(other).y);
    }
  }
}

TEST(FallbackPolicyTest, MovesAgainAfterAGoalButNotInPlay) {
  FallbackPolicy policy = PolicyFor(3, "before_kick_off");
  policy.Observe(Referee("kick_off_l"));
  EXPECT_FALSE(policy.Decide().body().has_move());
  policy.Observe(Referee("play_on"));
  EXPECT_FALSE(policy.Decide().body().has_move());
  policy.Observe(Referee("goal_l_1"));
  EXPECT_TRUE(policy.Decide().body().has_move());
  policy.Observe(Referee("kick_off_r"));
  EXPECT_FALSE(policy.Decide().body().has_move());
  // A goal kick is not a goal.
  policy.Observe(Referee("goal_kick_l"));
  EXPECT_FALSE(policy.Decide().body().has_move());
  // Events that are not play modes change nothing.
  policy.Observe(Referee("yellow_card_l_3"));
  EXPECT_FALSE(policy.Decide().body().has_move());
}

TEST(FallbackPolicyTest, SearchesWithoutABallAndTurnsOrDashesToASeenOne) {
  FallbackPolicy policy = PolicyFor(9, "play_on");
  brain::v1::PlayerCommands c = policy.Decide();
  ASSERT_TRUE(c.body().has_turn());
  EXPECT_EQ(c.body().turn().moment(), 60);

  // Far to the side: turn toward it (face direction + head angle).
  ServerMessage body;
  body.mutable_sense_body()->set_head_angle(20);
  policy.Observe(body);
  policy.Observe(SeeBall(10, 30));
  c = policy.Decide();
  ASSERT_TRUE(c.body().has_turn());
  EXPECT_DOUBLE_EQ(c.body().turn().moment(), 50);
  policy.NoteSent(c);
  // After that turn it is ahead and close: dash.
  c = policy.Decide();
  ASSERT_TRUE(c.body().has_dash());
  EXPECT_GT(c.body().dash().power(), 0);

  // Seen ahead but far: keep turning toward it rather than dash.
  policy.Observe(SeeBall(40, 0));
  policy.Observe(body);  // head angle 20 again, see below uses it
  policy.Observe(SeeBall(40, -20));
  c = policy.Decide();
  ASSERT_TRUE(c.body().has_turn());
}

TEST(FallbackPolicyTest, ForgetsTheBallAfterAWhile) {
  FallbackPolicy policy = PolicyFor(9, "play_on");
  policy.Observe(SeeBall(5, 0));
  brain::v1::PlayerCommands c;
  for (int i = 0; i < 20; ++i) {
    c = policy.Decide();
    policy.NoteSent(c);
  }
  ASSERT_TRUE(c.body().has_turn());
  EXPECT_EQ(c.body().turn().moment(), 60);
}

TEST(StatsTest, PercentilesAndCounts) {
  Stats stats;
  for (int i = 1; i <= 100; ++i) {
    stats.RecordDecision(i, /*from_brain=*/i % 10 != 0, /*after_reconnect=*/false,
                         brain::v1::DECISION_TRIGGER_THINK);
  }
  EXPECT_EQ(stats.decisions(), 100);
  EXPECT_EQ(stats.fallbacks(), 10);
  EXPECT_EQ(stats.brain_decisions(), 90);
  EXPECT_DOUBLE_EQ(stats.Percentile(0.50), 50);
  EXPECT_DOUBLE_EQ(stats.Percentile(0.95), 95);
  EXPECT_DOUBLE_EQ(stats.Percentile(0.99), 99);
  const std::string json = stats.SummaryJson();
  EXPECT_NE(json.find("\"decisions\": 100"), std::string::npos) << json;
  EXPECT_NE(json.find("\"fallbacks\": 10"), std::string::npos) << json;
  EXPECT_NE(json.find("\"p95\": 95.000"), std::string::npos) << json;
  EXPECT_NE(stats.SummaryLine().find("p50=50.00"), std::string::npos);
}

TEST(StatsTest, EmptyIsZero) {
  Stats stats;
  EXPECT_EQ(stats.Percentile(0.5), 0);
  EXPECT_NE(stats.SummaryJson().find("\"decisions\": 0"), std::string::npos);
}

TEST(CommandCheckerTest, AcceptsWellFormedCommands) {
  const e2e::CheckedCommands c =
      e2e::CheckCommands("(dash 80 -30)(turn_neck 30)(say \"hello1\")(change_view narrow)(done)");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.body_commands, 1);
  EXPECT_TRUE(c.done);
  EXPECT_TRUE(e2e::CheckCommands("(move -0.5 0)").ok);
  EXPECT_TRUE(e2e::CheckCommands("(tackle 30 on)(pointto off)(attentionto our 7)").ok);
  EXPECT_TRUE(e2e::CheckCommands("(change_focus 10 -20)(done)").ok);
  // rcssserver's ear grammar: (ear (on|off TEAM [partial|complete|p|c])).
  EXPECT_TRUE(e2e::CheckCommands("(ear (off opp))").ok);
  EXPECT_TRUE(e2e::CheckCommands("(ear (on our partial))").ok);
}

TEST(CommandCheckerTest, RejectsMalformedCommands) {
  EXPECT_FALSE(e2e::CheckCommands("").ok);
  EXPECT_FALSE(e2e::CheckCommands("(dash)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(dash nan)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(turn 1 2)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(fly 3)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(kick 10 0").ok);
  EXPECT_FALSE(e2e::CheckCommands("(change_view huge)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(say \"far_too_long_message\")").ok);
  EXPECT_FALSE(e2e::CheckCommands("dash 80").ok);
  EXPECT_FALSE(e2e::CheckCommands("(ear off opp)").ok);
  EXPECT_FALSE(e2e::CheckCommands("(ear (off))").ok);
  EXPECT_FALSE(e2e::CheckCommands("(ear (off opp loud))").ok);
  EXPECT_FALSE(e2e::CheckCommands("(dash (80))").ok);
  EXPECT_EQ(e2e::CheckCommands("(dash 80)(kick 10 0)").body_commands, 2);
}

}  // namespace
}  // namespace ss2d::agent
