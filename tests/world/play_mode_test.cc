#include "service/world/play_mode.h"

#include <gtest/gtest.h>

namespace ss2d {
namespace {

TEST(ParsePlayModeTest, PlainModes) {
  EXPECT_EQ(ParsePlayMode("before_kick_off", true),
            (PlayMode{GameMode::kBeforeKickOff, ModeSide::kNone}));
  EXPECT_EQ(ParsePlayMode("play_on", false), (PlayMode{GameMode::kPlayOn, ModeSide::kNone}));
  EXPECT_EQ(ParsePlayMode("time_over", true), (PlayMode{GameMode::kTimeOver, ModeSide::kNone}));
  EXPECT_EQ(ParsePlayMode("drop_ball", true), (PlayMode{GameMode::kDropBall, ModeSide::kNone}));
}

TEST(ParsePlayModeTest, SideSuffixFollowsOurSide) {
  EXPECT_EQ(ParsePlayMode("kick_off_l", true), (PlayMode{GameMode::kKickOff, ModeSide::kOurs}));
  EXPECT_EQ(ParsePlayMode("kick_off_l", false), (PlayMode{GameMode::kKickOff, ModeSide::kTheirs}));
  EXPECT_EQ(ParsePlayMode("kick_in_r", false), (PlayMode{GameMode::kKickIn, ModeSide::kOurs}));
  EXPECT_EQ(ParsePlayMode("corner_kick_r", true),
            (PlayMode{GameMode::kCornerKick, ModeSide::kTheirs}));
  EXPECT_EQ(ParsePlayMode("goal_kick_l", true), (PlayMode{GameMode::kGoalKick, ModeSide::kOurs}));
}

TEST(ParsePlayModeTest, FreeKickVariantsAreDistinct) {
  EXPECT_EQ(ParsePlayMode("free_kick_l", true).mode, GameMode::kFreeKick);
  EXPECT_EQ(ParsePlayMode("indirect_free_kick_l", true).mode, GameMode::kIndirectFreeKick);
  EXPECT_EQ(ParsePlayMode("free_kick_fault_r", true),
            (PlayMode{GameMode::kFreeKickFault, ModeSide::kTheirs}));
}

TEST(ParsePlayModeTest, GoalsAndGoalieCatch) {
  EXPECT_EQ(ParsePlayMode("goal_l", true), (PlayMode{GameMode::kGoal, ModeSide::kOurs}));
  EXPECT_EQ(ParsePlayMode("goal_r", true), (PlayMode{GameMode::kGoal, ModeSide::kTheirs}));
  EXPECT_EQ(ParsePlayMode("goal_r_3", false), (PlayMode{GameMode::kGoal, ModeSide::kOurs}));
  EXPECT_EQ(ParsePlayMode("goal_kick_r", false).mode, GameMode::kGoalKick);
  EXPECT_EQ(ParsePlayMode("goalie_catch_ball_l", true),
            (PlayMode{GameMode::kGoalieCatch, ModeSide::kOurs}));
  EXPECT_EQ(ParsePlayMode("goalie_catch_ball_r", true),
            (PlayMode{GameMode::kGoalieCatch, ModeSide::kTheirs}));
}

TEST(ParsePlayModeTest, OffencesNameTheOffendingTeam) {
  const char* offences[] = {"offside",     "foul_charge",     "foul_push",      "back_pass",
                            "catch_fault", "illegal_defense", "free_kick_fault"};
  for (const char* base : offences) {
    const std::string l = std::string(base) + "_l";
    const PlayMode ours = ParsePlayMode(l, true);
    EXPECT_EQ(ours.side, ModeSide::kOurs) << l;
    EXPECT_TRUE(ours.IsTheirSetPlay()) << l;
    EXPECT_FALSE(ours.IsOurSetPlay()) << l;
    EXPECT_FALSE(ours.KickAllowed()) << l;
    EXPECT_TRUE(ours.IsStoppage()) << l;
    EXPECT_TRUE(ParsePlayMode(l, false).IsOurSetPlay()) << l;
  }
  EXPECT_EQ(ParsePlayMode("offside_r", true).mode, GameMode::kOffside);
  EXPECT_EQ(ParsePlayMode("illegal_defense_r", true).mode, GameMode::kIllegalDefense);
}

TEST(ParsePlayModeTest, Penalties) {
  EXPECT_EQ(ParsePlayMode("penalty_setup_l", true).mode, GameMode::kPenaltySetup);
  EXPECT_EQ(ParsePlayMode("penalty_ready_r", true),
            (PlayMode{GameMode::kPenaltyReady, ModeSide::kTheirs}));
  EXPECT_EQ(ParsePlayMode("penalty_taken_l", true).mode, GameMode::kPenaltyTaken);
  EXPECT_EQ(ParsePlayMode("penalty_miss_l", true).mode, GameMode::kPenaltyMiss);
  EXPECT_EQ(ParsePlayMode("penalty_score_r", true).mode, GameMode::kPenaltyScore);
}

TEST(ParsePlayModeTest, UnknownStrings) {
  for (const char* s : {"", "foo", "kick_off", "kick_off_x", "foul_l", "yellow_card_l_7", "goal_l_",
                        "goal_l_3x", "_l", "play_on_l", "half_time"}) {
    EXPECT_EQ(ParsePlayMode(s, true), PlayMode{}) << s;
  }
}

TEST(PlayModeTest, Predicates) {
  EXPECT_TRUE(ParsePlayMode("before_kick_off", true).AllowsMove());
  EXPECT_TRUE(ParsePlayMode("goal_r", true).AllowsMove());
  EXPECT_FALSE(ParsePlayMode("play_on", true).AllowsMove());
  EXPECT_FALSE(ParsePlayMode("kick_off_l", true).AllowsMove());

  EXPECT_TRUE(ParsePlayMode("kick_in_l", true).IsOurSetPlay());
  EXPECT_TRUE(ParsePlayMode("kick_in_l", false).IsTheirSetPlay());
  EXPECT_TRUE(ParsePlayMode("goalie_catch_ball_l", true).IsOurSetPlay());
  EXPECT_FALSE(ParsePlayMode("play_on", true).IsOurSetPlay());
  EXPECT_FALSE(ParsePlayMode("goal_l", true).IsOurSetPlay());

  EXPECT_TRUE(ParsePlayMode("play_on", true).KickAllowed());
  EXPECT_TRUE(ParsePlayMode("free_kick_r", true).KickAllowed());
  EXPECT_FALSE(ParsePlayMode("before_kick_off", true).KickAllowed());
  EXPECT_FALSE(ParsePlayMode("goal_l", true).KickAllowed());
  EXPECT_FALSE(ParsePlayMode("time_over", true).KickAllowed());

  EXPECT_TRUE(ParsePlayMode("play_on", true).CatchAllowed());
  EXPECT_FALSE(ParsePlayMode("free_kick_l", true).CatchAllowed());
}

}  // namespace
}  // namespace ss2d
