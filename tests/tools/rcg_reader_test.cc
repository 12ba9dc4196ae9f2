// Tests of the .rcg reader on a real excerpt (tests/data/rcg/: header,
// params, two player types and shows of an SS2D vs helios-base match
// under rcssserver 19, including a foul stoppage where cycle 56 repeats).
#include "tools/rcg_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace ss2d {
namespace rcg {
namespace {

const char kExcerpt[] = SS2D_TEST_DATA_DIR "/rcg/ss2d_vs_helios_excerpt.rcg";

TEST(RcgReaderTest, ReadsHeaderTeamsAndParams) {
  absl::StatusOr<Log> log = ReadRcgFile(kExcerpt);
  ASSERT_TRUE(log.ok()) << log.status();
  EXPECT_EQ(log->version, 6);
  EXPECT_EQ(log->left_team, "SS2D");
  EXPECT_EQ(log->right_team, "HELIOS");
  EXPECT_DOUBLE_EQ(log->server_params.at("ball_decay"), 0.94);
  ASSERT_EQ(log->player_types.size(), 2u);
  EXPECT_DOUBLE_EQ(log->player_types[0].at("player_decay"), 0.4);
  EXPECT_EQ(log->player_types[1].at("id"), 1.0);
}

TEST(RcgReaderTest, ReadsShowsAndPlayModes) {
  absl::StatusOr<Log> log = ReadRcgFile(kExcerpt);
  ASSERT_TRUE(log.ok()) << log.status();
  ASSERT_EQ(log->shows.size(), 15u);
  const Show& s1 = log->shows[0];
  EXPECT_EQ(s1.cycle, 1);
  EXPECT_EQ(s1.play_mode, "play_on");
  EXPECT_DOUBLE_EQ(s1.ball.x, 2.6295);
  EXPECT_DOUBLE_EQ(s1.ball.vy, -0.0316);
  EXPECT_EQ(s1.players.size(), 22u);
  const Player* goalie = s1.Find('l', 1);
  ASSERT_NE(goalie, nullptr);
  EXPECT_TRUE(goalie->goalie());
  EXPECT_TRUE(goalie->on_field());
  EXPECT_DOUBLE_EQ(goalie->x, -50.0);
  EXPECT_EQ(goalie->turn_count, 154);
  EXPECT_EQ(goalie->move_count, 7);
  const Player* r11 = s1.Find('r', 11);
  ASSERT_NE(r11, nullptr);  // has an (f r 1) attention member
  EXPECT_EQ(r11->type, 13);
  EXPECT_FALSE(r11->goalie());
  EXPECT_DOUBLE_EQ(r11->body, -169.012);
  EXPECT_DOUBLE_EQ(r11->neck, 80.0);
  EXPECT_EQ(s1.Find('r', 12), nullptr);

  // The foul at 56: one play_on show, then three in foul_charge_r (the excerpt keeps 3 of the 31).
  EXPECT_EQ(log->ShowCount(56), 4);
  EXPECT_EQ(log->LastShowAt(56), 11);
  EXPECT_EQ(log->shows[8].play_mode, "play_on");
  EXPECT_EQ(log->shows[9].play_mode, "foul_charge_r");
  EXPECT_EQ(log->shows[12].play_mode, "free_kick_l");
  EXPECT_EQ(log->shows[13].play_mode, "play_on");
  EXPECT_EQ(log->ShowCount(57), 1);
  EXPECT_EQ(log->LastShowAt(100), -1);
  ASSERT_EQ(log->play_modes.size(), 4u);
  EXPECT_EQ(log->play_modes[1].cycle, 56);
  EXPECT_EQ(log->play_modes[1].mode, "foul_charge_r");
}

TEST(RcgReaderTest, RejectsMalformedShow) {
  EXPECT_FALSE(ParseShowLine("(show 1 ((b) 0 0 0))").ok());
  EXPECT_FALSE(ParseShowLine("(show x ((b) 0 0 0 0))").ok());
  EXPECT_FALSE(ParseShowLine("(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 3").ok());
  EXPECT_FALSE(ParseRcg("ULG6\n(show 3 ((b) 0 0 0 0) ((q 1) 0 0x1 0 0 0 0 0 0))\n").ok());
  absl::StatusOr<Show> ok = ParseShowLine("(show 3 ((b) 1 2 3 4))");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->cycle, 3);
  EXPECT_TRUE(ok->players.empty());
  EXPECT_FALSE(ReadRcgFile("/nonexistent/x.rcg").ok());
}

}  // namespace
}  // namespace rcg
}  // namespace ss2d
