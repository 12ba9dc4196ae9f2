// Every server -> player datagram of every recorded transcript parses, into
// the oneof case its keyword names; and exact values of each kind.
#include <map>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "gtest/gtest.h"
#include "tests/protocol/transcript.h"

namespace ss2d::agent {
namespace {

using brain::v1::ServerMessage;
using testing::ReadAnnotatedTranscript;
using testing::ReadServerTranscript;
using testing::TranscriptFiles;
using testing::TranscriptLine;

ServerMessage::BodyCase ExpectedCase(const std::string& message) {
  static const std::map<std::string, ServerMessage::BodyCase> kByKeyword = {
      {"init", ServerMessage::kInit},
      {"reconnect", ServerMessage::kInit},
      {"server_param", ServerMessage::kServerParam},
      {"player_param", ServerMessage::kPlayerParam},
      {"player_type", ServerMessage::kPlayerType},
      {"sense_body", ServerMessage::kSenseBody},
      {"see", ServerMessage::kSee},
      {"hear", ServerMessage::kHear},
      {"fullstate", ServerMessage::kFullstate},
      {"change_player_type", ServerMessage::kChangePlayerType},
      {"think", ServerMessage::kThink},
      {"ok", ServerMessage::kReply},
      {"warning", ServerMessage::kReply},
      {"error", ServerMessage::kReply},
      {"score", ServerMessage::kScore},
  };
  const size_t end = message.find_first_of(" )", 1);
  const std::string keyword = message.substr(1, end == std::string::npos ? 0 : end - 1);
  const auto it = kByKeyword.find(keyword);
  return it == kByKeyword.end() ? ServerMessage::BODY_NOT_SET : it->second;
}

// All server -> player lines: plain transcripts and the player socket's
// "<<" lines of the annotated ones.
std::vector<TranscriptLine> AllServerLines() {
  std::vector<TranscriptLine> lines;
  for (const std::string& name : TranscriptFiles(/*annotated=*/false)) {
    for (TranscriptLine& line : ReadServerTranscript(name)) lines.push_back(std::move(line));
  }
  for (const std::string& name : TranscriptFiles(/*annotated=*/true)) {
    for (TranscriptLine& line : ReadAnnotatedTranscript(name)) {
      if (line.socket == "player" && !line.client_to_server) lines.push_back(std::move(line));
    }
  }
  return lines;
}

TEST(TranscriptParseTest, EveryServerLineParsesIntoItsKind) {
  ASSERT_EQ(TranscriptFiles(false).size(), 5u);
  ASSERT_EQ(TranscriptFiles(true).size(), 5u);
  const std::vector<TranscriptLine> lines = AllServerLines();
  ASSERT_GT(lines.size(), 2000u);
  std::map<ServerMessage::BodyCase, int> seen_cases;
  for (const TranscriptLine& line : lines) {
    SCOPED_TRACE(line.file + ":" + std::to_string(line.line));
    const ServerMessage::BodyCase expected = ExpectedCase(line.message);
    ASSERT_NE(expected, ServerMessage::BODY_NOT_SET) << line.message.substr(0, 80);
    // With and without the server's trailing NUL.
    for (const std::string& datagram : {line.message, line.message + std::string(1, '\0')}) {
      absl::StatusOr<ServerMessage> parsed = ParseServerMessage(datagram);
      ASSERT_TRUE(parsed.ok()) << parsed.status() << "\n" << line.message.substr(0, 200);
      EXPECT_EQ(parsed->body_case(), expected);
      EXPECT_EQ(parsed->receive_time_ms(), 0.0);
    }
    ++seen_cases[expected];
  }
  // Every kind the recordings hold was met.
  for (const auto body_case :
       {ServerMessage::kInit, ServerMessage::kServerParam, ServerMessage::kPlayerParam,
        ServerMessage::kPlayerType, ServerMessage::kSenseBody, ServerMessage::kSee,
        ServerMessage::kHear, ServerMessage::kFullstate, ServerMessage::kChangePlayerType,
        ServerMessage::kThink, ServerMessage::kReply}) {
    EXPECT_GT(seen_cases[body_case], 0) << body_case;
  }
  EXPECT_EQ(seen_cases[ServerMessage::kPlayerType], 18 * 10);
}

TEST(TranscriptParseTest, NoParameterOfTheRecordingsIsUnknown) {
  for (const TranscriptLine& line : ReadServerTranscript("player_v18.txt")) {
    absl::StatusOr<ServerMessage> parsed = ParseServerMessage(line.message);
    ASSERT_TRUE(parsed.ok()) << parsed.status();
    if (parsed->has_server_param()) {
      EXPECT_TRUE(parsed->server_param().unknown().empty());
    }
    if (parsed->has_player_param()) {
      EXPECT_TRUE(parsed->player_param().unknown().empty());
    }
    if (parsed->has_player_type()) {
      EXPECT_TRUE(parsed->player_type().unknown().empty());
    }
  }
}

// Line `number` (1-based) of a plain transcript, parsed.
ServerMessage ParseLine(const std::string& file, int number) {
  const std::vector<TranscriptLine> lines = ReadServerTranscript(file);
  for (const TranscriptLine& line : lines) {
    if (line.line != number) continue;
    absl::StatusOr<ServerMessage> parsed = ParseServerMessage(line.message);
    EXPECT_TRUE(parsed.ok()) << parsed.status();
    return parsed.ok() ? *parsed : ServerMessage();
  }
  ADD_FAILURE() << file << " has no line " << number;
  return ServerMessage();
}

TEST(TranscriptParseTest, InitAndParameters) {
  const ServerMessage init = ParseLine("player_v18.txt", 1);
  ASSERT_TRUE(init.has_init());
  EXPECT_EQ(init.init().side(), brain::v1::SIDE_LEFT);
  EXPECT_EQ(init.init().unum(), 1);
  EXPECT_EQ(init.init().play_mode(), "before_kick_off");
  EXPECT_FALSE(init.init().reconnect());

  const ServerMessage server = ParseLine("player_v18.txt", 2);
  ASSERT_TRUE(server.has_server_param());
  const brain::v1::ServerParam& sp = server.server_param();
  ASSERT_TRUE(sp.has_ball_decay());
  EXPECT_DOUBLE_EQ(sp.ball_decay(), 0.94);
  EXPECT_TRUE(sp.synch_mode());
  EXPECT_FALSE(sp.auto_mode());
  ASSERT_TRUE(sp.has_auto_mode());
  EXPECT_DOUBLE_EQ(sp.half_time(), 300);
  EXPECT_DOUBLE_EQ(sp.visible_distance(), 3.0);
  EXPECT_EQ(sp.game_log_dir(), "./logs");
  EXPECT_EQ(sp.landmark_file(), "~/.rcssserver-landmark.xml");

  const ServerMessage realtime = ParseLine("player_v18_realtime.txt", 2);
  ASSERT_TRUE(realtime.server_param().has_synch_mode());
  EXPECT_FALSE(realtime.server_param().synch_mode());

  const ServerMessage player_param = ParseLine("player_v18.txt", 3);
  ASSERT_TRUE(player_param.has_player_param());
  EXPECT_DOUBLE_EQ(player_param.player_param().player_types(), 18);
  EXPECT_DOUBLE_EQ(player_param.player_param().subs_max(), 3);
  EXPECT_DOUBLE_EQ(player_param.player_param().effort_max_delta_factor(), -0.004);
  EXPECT_FALSE(player_param.player_param().allow_mult_default_type());

  const ServerMessage type = ParseLine("player_v18.txt", 5);
  ASSERT_TRUE(type.has_player_type());
  const brain::v1::PlayerType& pt = type.player_type();
  EXPECT_EQ(pt.id(), 1);
  EXPECT_DOUBLE_EQ(pt.stamina_inc_max(), 47.2254);
  EXPECT_DOUBLE_EQ(pt.player_decay(), 0.406295);
  EXPECT_DOUBLE_EQ(pt.dash_power_rate(), 0.00562911);
  EXPECT_DOUBLE_EQ(pt.catchable_area_l_stretch(), 1.26629);
  EXPECT_DOUBLE_EQ(pt.flag_max_observation_length(), 125.096);
  EXPECT_DOUBLE_EQ(pt.unum_too_far_length(), 40);

  const ServerMessage ok = ParseLine("player_v18.txt", 22);
  ASSERT_TRUE(ok.has_reply());
  EXPECT_EQ(ok.reply().kind(), brain::v1::ServerReply::KIND_OK);
  EXPECT_EQ(ok.reply().text(), "synch_see");
}

TEST(TranscriptParseTest, SenseBody) {
  const ServerMessage message = ParseLine("player_v18.txt", 40);
  ASSERT_TRUE(message.has_sense_body());
  const brain::v1::SenseBody& body = message.sense_body();
  EXPECT_EQ(body.time(), 2);
  EXPECT_EQ(body.view_quality(), brain::v1::VIEW_QUALITY_HIGH);
  EXPECT_EQ(body.view_width(), brain::v1::VIEW_WIDTH_NORMAL);
  EXPECT_DOUBLE_EQ(body.stamina(), 7965);
  EXPECT_DOUBLE_EQ(body.effort(), 1);
  EXPECT_DOUBLE_EQ(body.stamina_capacity(), 130555);
  EXPECT_DOUBLE_EQ(body.speed(), 0.02);
  EXPECT_DOUBLE_EQ(body.speed_direction(), 150);
  EXPECT_DOUBLE_EQ(body.head_angle(), 29);
  EXPECT_EQ(body.dash_count(), 1);
  EXPECT_EQ(body.turn_count(), 4);
  EXPECT_EQ(body.turn_neck_count(), 1);
  EXPECT_EQ(body.move_count(), 1);
  EXPECT_EQ(body.change_view_count(), 2);
  EXPECT_TRUE(body.collision_ball());
  EXPECT_FALSE(body.collision_player());
  EXPECT_EQ(body.card(), brain::v1::CARD_NONE);
}

TEST(TranscriptParseTest, SeeBallPlayerAndCloseObjects) {
  const ServerMessage message = ParseLine("player_v18_vs_helios.txt", 343);
  ASSERT_TRUE(message.has_see());
  const brain::v1::See& see = message.see();
  EXPECT_EQ(see.time(), 28);
  ASSERT_TRUE(see.ball_seen());
  EXPECT_TRUE(see.ball().in_view());
  EXPECT_DOUBLE_EQ(see.ball().distance(), 18.2);
  EXPECT_DOUBLE_EQ(see.ball().direction(), -38);
  EXPECT_DOUBLE_EQ(see.ball().dist_change(), 0.728);
  EXPECT_DOUBLE_EQ(see.ball().dir_change(), -2.8);
  const brain::v1::SeenPlayer* helios10 = nullptr;
  for (const auto& player : see.players()) {
    if (player.team() == "HELIOS_R" && player.unum() == 10) helios10 = &player;
  }
  ASSERT_NE(helios10, nullptr);
  EXPECT_DOUBLE_EQ(helios10->distance(), 18.2);
  EXPECT_DOUBLE_EQ(helios10->direction(), -35);
  EXPECT_DOUBLE_EQ(helios10->dir_change(), -0.9);
  EXPECT_DOUBLE_EQ(helios10->body_direction(), -93);
  EXPECT_DOUBLE_EQ(helios10->head_direction(), 177);
  EXPECT_FALSE(helios10->has_pointing_direction());
  EXPECT_TRUE(helios10->kicking());
  EXPECT_FALSE(helios10->tackling());
  EXPECT_FALSE(helios10->goalie());

  const ServerMessage first = ParseLine("player_v18_vs_helios.txt", 53);
  const brain::v1::See& see0 = first.see();
  ASSERT_EQ(see0.markers_size(), 22);
  EXPECT_EQ(see0.markers(0).name(), "f c");
  EXPECT_EQ(see0.markers(0).kind(), brain::v1::MARKER_KIND_FLAG);
  EXPECT_DOUBLE_EQ(see0.markers(0).dist_change(), 0);
  EXPECT_EQ(see0.markers(1).name(), "f r t");
  EXPECT_FALSE(see0.markers(1).has_dist_change());
  EXPECT_EQ(see0.markers(4).name(), "g r");
  EXPECT_EQ(see0.markers(4).kind(), brain::v1::MARKER_KIND_GOAL);
  ASSERT_EQ(see0.players_size(), 1);
  EXPECT_EQ(see0.players(0).team(), "HELIOS_R");
  EXPECT_EQ(see0.players(0).unum(), 0);
  EXPECT_FALSE(see0.players(0).has_body_direction());
  ASSERT_EQ(see0.lines_size(), 1);
  EXPECT_EQ(see0.lines(0).name(), "r");
  EXPECT_DOUBLE_EQ(see0.lines(0).direction(), 90);

  const ServerMessage close_flag = ParseLine("player_v18.txt", 65);
  ASSERT_GT(close_flag.see().markers_size(), 0);
  EXPECT_EQ(close_flag.see().markers(0).name(), "F");
  EXPECT_FALSE(close_flag.see().markers(0).in_view());
  EXPECT_DOUBLE_EQ(close_flag.see().markers(0).direction(), 123);

  const ServerMessage close_player = ParseLine("player_v18_vs_helios.txt", 307);
  bool found = false;
  for (const auto& player : close_player.see().players()) {
    if (!player.in_view()) {
      found = true;
      EXPECT_DOUBLE_EQ(player.distance(), 2.2);
      EXPECT_DOUBLE_EQ(player.direction(), -74);
      EXPECT_EQ(player.team(), "");
    }
  }
  EXPECT_TRUE(found);
}

TEST(TranscriptParseTest, HearAndChangePlayerType) {
  const ServerMessage opponent = ParseLine("player_v18_vs_helios.txt", 306);
  ASSERT_TRUE(opponent.hear().has_opponent());
  EXPECT_EQ(opponent.hear().time(), 18);
  EXPECT_DOUBLE_EQ(opponent.hear().opponent().direction(), 82);
  EXPECT_EQ(opponent.hear().opponent().message(), "RB?6o)Rhbm");

  const ServerMessage change = ParseLine("player_v18_vs_helios.txt", 124);
  ASSERT_TRUE(change.has_change_player_type());
  EXPECT_EQ(change.change_player_type().unum(), 1);
  EXPECT_FALSE(change.change_player_type().has_type());
}

TEST(TranscriptParseTest, FullState) {
  const ServerMessage message = ParseLine("player_v18_fullstate.txt", 109);
  ASSERT_TRUE(message.has_fullstate());
  const brain::v1::FullState& fs = message.fullstate();
  EXPECT_EQ(fs.time(), 19);
  EXPECT_EQ(fs.play_mode(), "play_on");
  EXPECT_EQ(fs.view_width(), brain::v1::VIEW_WIDTH_NORMAL);
  EXPECT_EQ(std::vector<int>(fs.counts().begin(), fs.counts().end()),
            (std::vector<int>{1, 9, 4, 0, 1, 18, 2, 2, 0}));
  EXPECT_DOUBLE_EQ(fs.ball().x(), 10.2993);
  EXPECT_DOUBLE_EQ(fs.ball().y(), -0.195528);
  EXPECT_DOUBLE_EQ(fs.ball().vx(), 0.32371);
  EXPECT_DOUBLE_EQ(fs.ball().vy(), -0.00771971);
  ASSERT_EQ(fs.players_size(), 1);
  const brain::v1::FullStatePlayer& p = fs.players(0);
  EXPECT_EQ(p.side(), brain::v1::SIDE_LEFT);
  EXPECT_EQ(p.unum(), 1);
  EXPECT_EQ(p.type(), 0);
  EXPECT_FALSE(p.goalie());
  EXPECT_DOUBLE_EQ(p.x(), 6.07871);
  EXPECT_DOUBLE_EQ(p.vy(), -9.25841e-05);
  EXPECT_DOUBLE_EQ(p.neck(), 60);
  EXPECT_DOUBLE_EQ(p.stamina(), 8000);
  EXPECT_DOUBLE_EQ(p.recovery(), 1);
  EXPECT_DOUBLE_EQ(p.stamina_capacity(), 129880);
  EXPECT_FALSE(p.has_point_distance());
  EXPECT_TRUE(p.kicking());
}

}  // namespace
}  // namespace ss2d::agent
