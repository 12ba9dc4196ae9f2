#include "service/serving/request_validator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "tests/serving/fakes.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::ss2d::serving::testing::MakeHello;
using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

pb::AgentMessage HelloMessage(const pb::Hello& hello) {
  pb::AgentMessage message;
  *message.mutable_hello() = hello;
  return message;
}

pb::AgentMessage DecisionMessage(uint64_t sequence) {
  pb::AgentMessage message;
  message.mutable_decision()->set_sequence(sequence);
  message.mutable_decision()->set_cycle(1);
  message.mutable_decision()->set_deadline_ms(50);
  return message;
}

// The reason of a rejected message, checked to be INVALID_ARGUMENT.
std::string Reason(const absl::Status& status) {
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  return std::string(status.message());
}

TEST(ValidateHelloTest, AcceptsAPlainHello) {
  EXPECT_TRUE(ValidateHello(MakeHello("m1", "HELIOS_base-2", 11), {}).ok());
}

TEST(ValidateHelloTest, TeamName) {
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "", 1), {})),
              HasSubstr("hello.team_name has 0 characters"));
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", std::string(16, 'a'), 1), {})),
              HasSubstr("hello.team_name has 16 characters; must be 1..15"));
  EXPECT_TRUE(ValidateHello(MakeHello("m", std::string(15, 'a'), 1), {}).ok());
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "bad name", 1), {})),
              HasSubstr("outside [A-Za-z0-9_-]"));
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "a(b)", 1), {})), HasSubstr("team_name"));
}

TEST(ValidateHelloTest, Unum) {
  EXPECT_EQ(Reason(ValidateHello(MakeHello("m", "t", 99), {})), "hello.unum is 99; must be 1..11");
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "t", 0), {})), HasSubstr("hello.unum is 0"));
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "t", 12), {})), HasSubstr("hello.unum is 12"));
  EXPECT_TRUE(ValidateHello(MakeHello("m", "t", 1), {}).ok());
}

TEST(ValidateHelloTest, SideAndProtocol) {
  EXPECT_THAT(Reason(ValidateHello(MakeHello("m", "t", 1, pb::SIDE_UNKNOWN), {})),
              HasSubstr("hello.side is SIDE_UNKNOWN"));
  pb::Hello hello = MakeHello("m", "t", 1);
  hello.set_protocol_version(13);
  EXPECT_THAT(Reason(ValidateHello(hello, {})),
              HasSubstr("hello.protocol_version is 13; must be 14..19"));
  hello.set_protocol_version(20);
  EXPECT_THAT(Reason(ValidateHello(hello, {})), HasSubstr("protocol_version is 20"));
  hello.set_protocol_version(14);
  EXPECT_TRUE(ValidateHello(hello, {}).ok());
}

TEST(ValidateHelloTest, InitReplyMustAgreeWithHello) {
  pb::Hello hello = MakeHello("m", "t", 3, pb::SIDE_LEFT);
  hello.mutable_init()->mutable_init()->set_side(pb::SIDE_RIGHT);
  EXPECT_THAT(Reason(ValidateHello(hello, {})), HasSubstr("hello.init.init.side is SIDE_RIGHT"));
  hello.mutable_init()->mutable_init()->set_side(pb::SIDE_LEFT);
  hello.mutable_init()->mutable_init()->set_unum(4);
  EXPECT_THAT(Reason(ValidateHello(hello, {})), HasSubstr("hello.init.init.unum is 4"));
}

TEST(ValidateHelloTest, MatchIdAndStrategyAreBounded) {
  pb::Hello hello = MakeHello(std::string(65, 'x'), "t", 1);
  EXPECT_THAT(Reason(ValidateHello(hello, {})), HasSubstr("hello.match_id has 65 bytes"));
  hello = MakeHello("has space", "t", 1);
  EXPECT_THAT(Reason(ValidateHello(hello, {})), HasSubstr("hello.match_id"));
}

TEST(ValidateHelloTest, NonFiniteParameterIsNamed) {
  pb::Hello hello = MakeHello("m", "t", 1);
  hello.mutable_init()->mutable_server_param()->set_ball_decay(-kInf);
  EXPECT_EQ(Reason(ValidateHello(hello, {})), "hello.init.server_param.ball_decay is -inf");
  hello = MakeHello("m", "t", 1);
  hello.mutable_init()->add_player_types()->set_player_decay(0.4);
  hello.mutable_init()->add_player_types()->set_kick_rand(kNaN);
  EXPECT_EQ(Reason(ValidateHello(hello, {})), "hello.init.player_types[1].kick_rand is NaN");
}

TEST(ValidateHelloTest, CountsAndStringsAreBounded) {
  pb::Hello hello = MakeHello("m", "t", 1);
  for (int i = 0; i < 65; ++i) hello.mutable_init()->add_player_types()->set_id(i);
  EXPECT_THAT(Reason(ValidateHello(hello, {})),
              HasSubstr("hello.init.player_types has 65 entries; at most 64"));

  hello = MakeHello("m", "t", 1);
  (*hello.mutable_init()->mutable_server_param()->mutable_unknown())["x"] =
      std::string(8 * 1024 + 1, 'v');
  EXPECT_THAT(Reason(ValidateHello(hello, {})),
              HasSubstr("hello.init.server_param.unknown[0].value has 8193 bytes"));
}

TEST(ValidateDecisionTest, NaNDeepInsideIsNamedExactly) {
  pb::DecisionRequest request;
  for (int i = 0; i < 4; ++i) request.add_messages()->mutable_sense_body()->set_stamina(8000);
  pb::See* see = request.mutable_messages(3)->mutable_see();
  for (int i = 0; i < 3; ++i) see->add_players()->set_distance(10.0 + i);
  see->mutable_players(2)->set_distance(kNaN);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[3].see.players[2].distance is NaN");
}

TEST(ValidateDecisionTest, InfinityInOptionalAndRepeatedFields) {
  pb::DecisionRequest request;
  request.add_messages()->mutable_see()->add_players()->set_body_direction(kInf);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[0].see.players[0].body_direction is +inf");

  request.Clear();
  request.add_messages()->mutable_fullstate()->mutable_ball()->set_vy(-kInf);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[0].fullstate.ball.vy is -inf");

  request.Clear();
  request.add_messages()->set_receive_time_ms(kNaN);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[0].receive_time_ms is NaN");

  request.Clear();
  request.mutable_previous_sent()->mutable_body()->mutable_kick()->set_power(kNaN);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.previous_sent.body.kick.power is NaN");
}

TEST(ValidateDecisionTest, CountLimits) {
  pb::DecisionRequest request;
  for (int i = 0; i < 64; ++i) request.add_messages()->mutable_think();
  EXPECT_TRUE(ValidateDecisionRequest(request, {}).ok());
  request.add_messages()->mutable_think();
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages has 65 entries; at most 64");

  request.Clear();
  pb::See* see = request.add_messages()->mutable_see();
  for (int i = 0; i < 10'000; ++i) see->add_players()->set_distance(1.0);
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[0].see.players has 10000 entries; at most 64");

  request.Clear();
  request.add_messages()->mutable_hear()->set_referee(std::string(9000, 'r'));
  EXPECT_EQ(Reason(ValidateDecisionRequest(request, {})),
            "decision.messages[0].hear.referee has 9000 bytes; at most 8192");
}

TEST(ValidateDecisionTest, CycleAndDeadline) {
  pb::DecisionRequest request;
  request.set_deadline_ms(-1);
  EXPECT_THAT(Reason(ValidateDecisionRequest(request, {})),
              HasSubstr("decision.deadline_ms is -1"));
  request.set_deadline_ms(0);
  request.set_cycle(-5);
  EXPECT_THAT(Reason(ValidateDecisionRequest(request, {})), HasSubstr("decision.cycle is -5"));
}

TEST(StreamValidatorTest, FirstMessageMustBeHello) {
  StreamValidator validator;
  EXPECT_THAT(Reason(validator.Check(DecisionMessage(1))), HasSubstr("must be a hello"));
  pb::AgentMessage goodbye;
  goodbye.mutable_goodbye();
  EXPECT_THAT(Reason(validator.Check(goodbye)), HasSubstr("must be a hello"));
  EXPECT_THAT(Reason(validator.Check(pb::AgentMessage{})), HasSubstr("no body"));
  EXPECT_FALSE(validator.hello_seen());
}

TEST(StreamValidatorTest, RejectedHelloDoesNotOpenTheStream) {
  StreamValidator validator;
  EXPECT_FALSE(validator.Check(HelloMessage(MakeHello("m", "t", 99))).ok());
  EXPECT_FALSE(validator.Check(DecisionMessage(1)).ok());
}

TEST(StreamValidatorTest, SequencesMustIncrease) {
  StreamValidator validator;
  ASSERT_TRUE(validator.Check(HelloMessage(MakeHello("m", "t", 5))).ok());
  EXPECT_TRUE(validator.Check(DecisionMessage(7)).ok());
  EXPECT_TRUE(validator.Check(DecisionMessage(8)).ok());
  EXPECT_EQ(Reason(validator.Check(DecisionMessage(8))),
            "decision.sequence is 8; must increase (previous 8)");
  EXPECT_THAT(Reason(validator.Check(DecisionMessage(3))), HasSubstr("previous 8"));
  EXPECT_TRUE(validator.Check(DecisionMessage(10)).ok());
}

TEST(StreamValidatorTest, OneHelloPerStream) {
  StreamValidator validator;
  ASSERT_TRUE(validator.Check(HelloMessage(MakeHello("m", "t", 5))).ok());
  EXPECT_THAT(Reason(validator.Check(HelloMessage(MakeHello("m", "t", 5)))),
              HasSubstr("one hello"));
}

}  // namespace
}  // namespace ss2d::serving
