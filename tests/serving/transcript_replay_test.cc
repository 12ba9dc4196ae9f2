// Replays the recorded rcssserver transcripts (tests/data/*.txt, parsed by
// the proxy's parser) through the brain the way a proxy would: every real
// message must pass the request checks (no false rejections), and the real
// world model and strategy (DefaultSessionFactories) must answer each
// decision with the right sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "client-agent/protocol/server_message_parser.h"
#include "service/serving/model_factory.h"
#include "service/serving/request_validator.h"
#include "service/serving/session_registry.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

std::vector<std::string> Transcripts() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(SS2D_TEST_DATA_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".txt") == 0 &&
        name.find(".annotated.") == std::string::npos) {
      paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST(TranscriptReplayTest, RealTrafficIsAcceptedAndAnswered) {
  const std::vector<std::string> transcripts = Transcripts();
  ASSERT_FALSE(transcripts.empty());
  int decisions = 0;
  int with_body = 0;
  for (const std::string& path : transcripts) {
    SCOPED_TRACE(path);
    std::ifstream in(path);
    std::string line;
    pb::Hello hello;
    hello.set_match_id("replay");
    hello.set_team_name("ss2d");
    hello.set_protocol_version(18);
    hello.set_use_fullstate(true);
    std::vector<pb::ServerMessage> sensations;
    while (std::getline(in, line)) {
      absl::StatusOr<pb::ServerMessage> message = agent::ParseServerMessage(line);
      if (!message.ok()) continue;  // the parser's own tests cover its failures
      pb::InitParams* init = hello.mutable_init();
      switch (message->body_case()) {
        case pb::ServerMessage::kInit:
          if (hello.unum() == 0) {
            *init->mutable_init() = message->init();
            hello.set_side(message->init().side());
            hello.set_unum(message->init().unum());
          }
          break;
        case pb::ServerMessage::kServerParam:
          *init->mutable_server_param() = message->server_param();
          break;
        case pb::ServerMessage::kPlayerParam:
          *init->mutable_player_param() = message->player_param();
          break;
        case pb::ServerMessage::kPlayerType:
          *init->add_player_types() = message->player_type();
          break;
        default:
          sensations.push_back(*std::move(message));
      }
    }
    ASSERT_GT(hello.unum(), 0) << "no init in the transcript";
    ASSERT_FALSE(sensations.empty());

    StreamValidator validator;
    pb::AgentMessage hello_message;
    *hello_message.mutable_hello() = hello;
    ASSERT_TRUE(validator.Check(hello_message).ok()) << validator.Check(hello_message);

    SessionRegistry registry(SessionRegistry::Options{}, DefaultSessionFactories());
    absl::StatusOr<SessionRegistry::Attached> attached = registry.Attach(hello);
    ASSERT_TRUE(attached.ok()) << attached.status();

    // One request per sensation (what a proxy in real-time mode sends at
    // most), with the previous answer as previous_sent.
    pb::PlayerCommands previous;
    uint64_t sequence = 0;
    for (const pb::ServerMessage& sensation : sensations) {
      pb::AgentMessage message;
      pb::DecisionRequest* request = message.mutable_decision();
      request->set_sequence(++sequence);
      request->set_deadline_ms(80);
      *request->add_messages() = sensation;
      if (sequence > 1) *request->mutable_previous_sent() = previous;
      const absl::Status valid = validator.Check(message);
      ASSERT_TRUE(valid.ok()) << valid << " in " << sensation.ShortDebugString().substr(0, 200);

      absl::StatusOr<pb::Decision> decision = attached->session->Decide(
          attached->token, *request, std::chrono::steady_clock::now(), DecisionTimingOptions{});
      ASSERT_TRUE(decision.ok()) << decision.status();
      EXPECT_EQ(decision->sequence(), sequence);
      previous = decision->commands();
      ++decisions;
      if (previous.has_body()) ++with_body;
    }
  }
  // The transcripts hold ~1,400 datagrams; nearly all are sensations.
  EXPECT_GT(decisions, 1000);
  std::printf("replayed %d decisions, %d with a body command\n", decisions, with_body);
  EXPECT_GT(with_body, 0);
}

}  // namespace
}  // namespace ss2d::serving
