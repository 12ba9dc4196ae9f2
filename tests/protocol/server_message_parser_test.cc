// The parser on hand-written messages: the forms the recordings lack
// (reconnect, score, goalies, close-by objects, partial hearing, coaches,
// fullstate goalie/arm/cards, unknown parameters) and rejected shapes.
#include "client-agent/protocol/server_message_parser.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ss2d::agent {
namespace {

using brain::v1::ServerMessage;
using ::testing::HasSubstr;

ServerMessage MustParse(const std::string& text) {
  absl::StatusOr<ServerMessage> parsed = ParseServerMessage(text);
  EXPECT_TRUE(parsed.ok()) << parsed.status() << " for " << text;
  return parsed.ok() ? *parsed : ServerMessage();
}

TEST(ServerMessageParserTest, ReconnectScoreAndReplies) {
  const ServerMessage reconnect = MustParse("(reconnect r play_on)");
  ASSERT_TRUE(reconnect.has_init());
  EXPECT_TRUE(reconnect.init().reconnect());
  EXPECT_EQ(reconnect.init().side(), brain::v1::SIDE_RIGHT);
  EXPECT_EQ(reconnect.init().play_mode(), "play_on");

  const ServerMessage score = MustParse("(score 3000 2 1)");
  EXPECT_EQ(score.score().time(), 3000);
  EXPECT_EQ(score.score().our(), 2);
  EXPECT_EQ(score.score().their(), 1);

  const ServerMessage warning = MustParse("(warning moving_to_opponent_field)");
  EXPECT_EQ(warning.reply().kind(), brain::v1::ServerReply::KIND_WARNING);
  EXPECT_EQ(warning.reply().text(), "moving_to_opponent_field");
  const ServerMessage error = MustParse("(error no team with name X)\0");
  EXPECT_EQ(error.reply().kind(), brain::v1::ServerReply::KIND_ERROR);
  EXPECT_EQ(error.reply().text(), "no team with name X");
  EXPECT_EQ(MustParse("(ok clang (ver 7 8))").reply().text(), "clang (ver 7 8)");

  const ServerMessage change = MustParse("(change_player_type 5 12)");
  EXPECT_EQ(change.change_player_type().unum(), 5);
  EXPECT_EQ(change.change_player_type().type(), 12);
  EXPECT_TRUE(MustParse("(think)").has_think());
}

TEST(ServerMessageParserTest, SeeWithEveryObjectForm) {
  const ServerMessage message = MustParse(
      "(see 145 ((f c) 12.2 -30 0 0) ((f p r t) 45.6 12) ((g r) 55.1 20) ((G) 2 170)"
      " ((b) 5.5 -10 -0.11 2.3) ((p \"Opp\" 5) 20.1 5 0.4 -1.2 -90 -40 k)"
      " ((p \"Our\" 1 goalie) 30 4 0 0 10 20 45 t) ((p \"Opp\") 45 -20 33) ((p) 50 1)"
      " ((P) 1.5 -78) ((l r) 50.2 -78))");
  const brain::v1::See& see = message.see();
  EXPECT_EQ(see.time(), 145);
  ASSERT_EQ(see.markers_size(), 4);
  EXPECT_EQ(see.markers(1).name(), "f p r t");
  EXPECT_EQ(see.markers(3).name(), "G");
  EXPECT_EQ(see.markers(3).kind(), brain::v1::MARKER_KIND_GOAL);
  EXPECT_FALSE(see.markers(3).in_view());
  EXPECT_DOUBLE_EQ(see.ball().dir_change(), 2.3);
  ASSERT_EQ(see.players_size(), 5);

  const brain::v1::SeenPlayer& opp5 = see.players(0);
  EXPECT_EQ(opp5.unum(), 5);
  EXPECT_DOUBLE_EQ(opp5.body_direction(), -90);
  EXPECT_DOUBLE_EQ(opp5.head_direction(), -40);
  EXPECT_TRUE(opp5.kicking());

  const brain::v1::SeenPlayer& goalie = see.players(1);
  EXPECT_TRUE(goalie.goalie());
  EXPECT_EQ(goalie.team(), "Our");
  EXPECT_DOUBLE_EQ(goalie.pointing_direction(), 45);
  EXPECT_TRUE(goalie.tackling());

  const brain::v1::SeenPlayer& far = see.players(2);
  EXPECT_EQ(far.unum(), 0);
  EXPECT_DOUBLE_EQ(far.pointing_direction(), 33);
  EXPECT_FALSE(far.has_dist_change());

  EXPECT_EQ(see.players(3).team(), "");
  EXPECT_FALSE(see.players(4).in_view());
  EXPECT_EQ(see.lines(0).name(), "r");
}

TEST(ServerMessageParserTest, HearForms) {
  const ServerMessage teammate = MustParse("(hear 120 -45 our 7 \"pass7\")");
  ASSERT_TRUE(teammate.hear().has_teammate());
  EXPECT_DOUBLE_EQ(teammate.hear().teammate().direction(), -45);
  EXPECT_EQ(teammate.hear().teammate().unum(), 7);
  EXPECT_EQ(teammate.hear().teammate().message(), "pass7");

  const ServerMessage partial = MustParse("(hear 120 our 7)");
  EXPECT_FALSE(partial.hear().teammate().has_direction());
  EXPECT_EQ(partial.hear().teammate().unum(), 7);
  EXPECT_EQ(partial.hear().teammate().message(), "");
  const ServerMessage partial_opp = MustParse("(hear 120 opp)");
  ASSERT_TRUE(partial_opp.hear().has_opponent());
  EXPECT_FALSE(partial_opp.hear().opponent().has_direction());

  EXPECT_EQ(MustParse("(hear 5 self \"a)b\")").hear().self(), "a)b");
  EXPECT_EQ(MustParse("(hear 0 referee goal_l_1)").hear().referee(), "goal_l_1");
  const ServerMessage coach = MustParse("(hear 9 coach \"go go\")");
  EXPECT_EQ(coach.hear().coach().who(), "coach");
  EXPECT_EQ(coach.hear().coach().message(), "go go");
  const ServerMessage clang = MustParse("(hear 9 online_coach_right (define (d1 (true))))");
  EXPECT_EQ(clang.hear().coach().who(), "online_coach_right");
  EXPECT_EQ(clang.hear().coach().message(), "(define (d1 (true)))");
  EXPECT_EQ(MustParse("(hear 9 online_coach_left \"x\")").hear().coach().who(),
            "online_coach_left");
}

TEST(ServerMessageParserTest, SenseBodyFocusCollisionAndCard) {
  const ServerMessage message = MustParse(
      "(sense_body 66 (view_mode low wide) (stamina 7503.4 0.9 129000) (speed 0.42 -8)"
      " (head_angle 30) (kick 4) (dash 20) (turn 24) (say 3) (turn_neck 28) (catch 1) (move 1)"
      " (change_view 3) (change_focus 5) (arm (movable 2) (expires 17) (target 12.5 -30)"
      " (count 1)) (focus (target r 7) (count 2)) (tackle (expires 9) (count 4))"
      " (collision (player) (post)) (foul (charged 3) (card yellow)) (focus_point 10.5 -20))");
  const brain::v1::SenseBody& body = message.sense_body();
  EXPECT_EQ(body.view_quality(), brain::v1::VIEW_QUALITY_LOW);
  EXPECT_EQ(body.view_width(), brain::v1::VIEW_WIDTH_WIDE);
  EXPECT_DOUBLE_EQ(body.stamina(), 7503.4);
  EXPECT_DOUBLE_EQ(body.speed_direction(), -8);
  EXPECT_EQ(body.kick_count(), 4);
  EXPECT_EQ(body.say_count(), 3);
  EXPECT_EQ(body.catch_count(), 1);
  EXPECT_EQ(body.change_focus_count(), 5);
  EXPECT_EQ(body.arm().movable(), 2);
  EXPECT_EQ(body.arm().expires(), 17);
  EXPECT_DOUBLE_EQ(body.arm().target_distance(), 12.5);
  EXPECT_DOUBLE_EQ(body.arm().target_direction(), -30);
  EXPECT_EQ(body.arm().count(), 1);
  EXPECT_EQ(body.focus().target_side(), brain::v1::SIDE_RIGHT);
  EXPECT_EQ(body.focus().target_unum(), 7);
  EXPECT_EQ(body.focus().count(), 2);
  EXPECT_EQ(body.tackle_expires(), 9);
  EXPECT_EQ(body.tackle_count(), 4);
  EXPECT_FALSE(body.collision_ball());
  EXPECT_TRUE(body.collision_player());
  EXPECT_TRUE(body.collision_post());
  EXPECT_EQ(body.foul_charged(), 3);
  EXPECT_EQ(body.card(), brain::v1::CARD_YELLOW);
  EXPECT_DOUBLE_EQ(body.focus_point_distance(), 10.5);
  EXPECT_DOUBLE_EQ(body.focus_point_direction(), -20);
}

TEST(ServerMessageParserTest, FullStateGoalieArmAndCards) {
  const ServerMessage message = MustParse(
      "(fullstate 120 (pmode goalie_catch_ball_l) (vmode high wide) (count 1 2 3 4 5 6 7 8 9)"
      " (arm (movable 0) (expires 3) (target 4 5) (count 1)) (score 2 1) ((b) 1 2 3 4)"
      " ((p l 1 g 3) -50 0 0.1 0 90 -10 3.5 20 (focus_point 1 2) (stamina 7000 0.9 0.8 1000)"
      " t f y) ((p r 7 12) 10 -5 0 0 180 0 (focus_point 0 0) (stamina 8000 1 1 130600) r))");
  const brain::v1::FullState& fs = message.fullstate();
  EXPECT_EQ(fs.play_mode(), "goalie_catch_ball_l");
  EXPECT_EQ(fs.view_width(), brain::v1::VIEW_WIDTH_WIDE);
  EXPECT_EQ(fs.counts_size(), 9);
  EXPECT_EQ(fs.counts(8), 9);
  EXPECT_EQ(fs.arm().expires(), 3);
  EXPECT_EQ(fs.score_our(), 2);
  EXPECT_EQ(fs.score_their(), 1);
  ASSERT_EQ(fs.players_size(), 2);
  const brain::v1::FullStatePlayer& goalie = fs.players(0);
  EXPECT_TRUE(goalie.goalie());
  EXPECT_EQ(goalie.type(), 3);
  EXPECT_DOUBLE_EQ(goalie.point_distance(), 3.5);
  EXPECT_DOUBLE_EQ(goalie.point_direction(), 20);
  EXPECT_DOUBLE_EQ(goalie.focus_point_direction(), 2);
  EXPECT_DOUBLE_EQ(goalie.effort(), 0.9);
  EXPECT_TRUE(goalie.tackling());
  EXPECT_TRUE(goalie.foul_charged());
  EXPECT_EQ(goalie.card(), brain::v1::CARD_YELLOW);
  const brain::v1::FullStatePlayer& opponent = fs.players(1);
  EXPECT_EQ(opponent.side(), brain::v1::SIDE_RIGHT);
  EXPECT_EQ(opponent.unum(), 7);
  EXPECT_EQ(opponent.type(), 12);
  EXPECT_DOUBLE_EQ(opponent.body(), 180);
  EXPECT_EQ(opponent.card(), brain::v1::CARD_RED);
  EXPECT_FALSE(opponent.has_point_distance());
}

TEST(ServerMessageParserTest, ParametersByNameWithUnknowns) {
  const ServerMessage message = MustParse(
      "(server_param (ball_decay 0.94)(synch_mode 1)(game_log_dir \"./a b\")"
      "(dist_noise_rate 0.0125)(synch_offset oops)(fixed_teamname_l \"\"))");
  const brain::v1::ServerParam& sp = message.server_param();
  EXPECT_DOUBLE_EQ(sp.ball_decay(), 0.94);
  EXPECT_TRUE(sp.synch_mode());
  EXPECT_EQ(sp.game_log_dir(), "./a b");
  EXPECT_TRUE(sp.has_fixed_teamname_l());
  EXPECT_EQ(sp.fixed_teamname_l(), "");
  EXPECT_FALSE(sp.has_synch_offset());
  EXPECT_FALSE(sp.has_ball_rand());
  ASSERT_EQ(sp.unknown().size(), 2u);
  EXPECT_EQ(sp.unknown().at("dist_noise_rate"), "0.0125");
  EXPECT_EQ(sp.unknown().at("synch_offset"), "oops");

  const ServerMessage type = MustParse("(player_type (id 17)(kick_rand 0.1)(id_extra 1))");
  EXPECT_EQ(type.player_type().id(), 17);
  EXPECT_EQ(type.player_type().unknown().at("id_extra"), "1");
  // A non-integer id does not fit the int32 field.
  EXPECT_EQ(MustParse("(player_type (id 1.5))").player_type().unknown().at("id"), "1.5");
}

TEST(ServerMessageParserTest, RejectsMalformedMessages) {
  const char* const kBad[] = {
      "",
      "think",
      "(think)(think)",
      "(unknown_kind 1)",
      "((see) 1)",
      "(see x)",
      "(see 1 (f c))",
      "(see 1 ((f c) 1))",
      "(see 1 ((f c) 1 2 3))",
      "(see 1 ((b) a b))",
      "(see 1 ((p \"T\" 5) 1 2 3 4 5))",
      "(see 1 ((p \"T\" 5 keeper) 1 2))",
      "(see 1 ((x) 1 2))",
      "(sense_body 1 (stamina 1 2))",
      "(sense_body 1 (view_mode high huge))",
      "(sense_body 1 (collision (wall)))",
      "(hear 1)",
      "(hear 1 -45 our)",
      "(hear 1 -45 them \"x\")",
      "(init x 1 play_on)",
      "(init l one play_on)",
      "(fullstate 1 ((p l 1 0) 1 2 3))",
      "(fullstate 1 ((b) 1 2 3))",
      "(server_param (ball_decay))",
      "(server_param ball_decay)",
      "(change_player_type)",
      "(score 1 2)",
  };
  for (const char* text : kBad) {
    absl::StatusOr<ServerMessage> parsed = ParseServerMessage(text);
    EXPECT_FALSE(parsed.ok()) << text;
    if (!parsed.ok()) {
      EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument) << text;
    }
  }
  absl::StatusOr<ServerMessage> bad = ParseServerMessage("(see 1 ((f c) 1 x))");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), HasSubstr("offset 16"));
}

}  // namespace
}  // namespace ss2d::agent
