// The brain's gRPC server in-process on 127.0.0.1 (port 0), with real gRPC
// clients: normal sessions, resume, takeover, hostile input, many sessions;
// and the ss2d-brain binary itself (flags, port file, SIGTERM).
#include "service/serving/server.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "grpcpp/grpcpp.h"
#include "tests/serving/fakes.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#include "ss2d/brain/v1/session.grpc.pb.h"
#pragma GCC diagnostic pop

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using ::ss2d::serving::testing::FakeCounters;
using ::ss2d::serving::testing::FakeFactories;
using ::ss2d::serving::testing::MakeHello;
using ::testing::HasSubstr;

std::shared_ptr<grpc::Channel> Connect(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxSendMessageSize(-1);  // the hostile test sends 50 MB
  args.SetMaxReceiveMessageSize(-1);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

// One player's stream, driven synchronously. Every call is bounded by the
// context deadline, so a broken server fails the test instead of hanging it.
class PlayerClient {
 public:
  explicit PlayerClient(const std::shared_ptr<grpc::Channel>& channel)
      : stub_(pb::PlayerSession::NewStub(channel)) {
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    stream_ = stub_->Play(&context_);
  }

  bool Send(const pb::AgentMessage& message) { return stream_->Write(message); }
  bool SendHello(const pb::Hello& hello) {
    pb::AgentMessage message;
    *message.mutable_hello() = hello;
    return Send(message);
  }
  bool SendDecision(const pb::DecisionRequest& request) {
    pb::AgentMessage message;
    *message.mutable_decision() = request;
    return Send(message);
  }
  std::optional<pb::BrainMessage> Read() {
    pb::BrainMessage message;
    if (!stream_->Read(&message)) return std::nullopt;
    return message;
  }

  // Hello -> HelloAck (nullopt when the stream ended instead).
  std::optional<pb::HelloAck> Hello(const pb::Hello& hello) {
    if (!SendHello(hello)) return std::nullopt;
    std::optional<pb::BrainMessage> reply = Read();
    if (!reply.has_value() || !reply->has_hello_ack()) return std::nullopt;
    return reply->hello_ack();
  }

  // One request -> its Decision (nullopt when the stream ended instead).
  std::optional<pb::Decision> Decide(uint64_t sequence, int cycle) {
    if (!SendDecision(Request(sequence, cycle))) return std::nullopt;
    std::optional<pb::BrainMessage> reply = Read();
    if (!reply.has_value() || !reply->has_decision()) return std::nullopt;
    return reply->decision();
  }

  static pb::DecisionRequest Request(uint64_t sequence, int cycle) {
    pb::DecisionRequest request;
    request.set_sequence(sequence);
    request.set_cycle(cycle);
    request.set_trigger(pb::DECISION_TRIGGER_THINK);
    request.set_deadline_ms(80);
    request.add_messages()->mutable_think();
    return request;
  }

  // Half-closes, drains what is left and returns the final status.
  grpc::Status Close() {
    stream_->WritesDone();
    return Drain();
  }
  // For streams the server ends: reads until the end, then the status.
  grpc::Status Drain() {
    pb::BrainMessage ignored;
    while (stream_->Read(&ignored)) {
    }
    return stream_->Finish();
  }

 private:
  std::unique_ptr<pb::PlayerSession::Stub> stub_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<pb::AgentMessage, pb::BrainMessage>> stream_;
};

class BrainServerTest : public ::testing::Test {
 protected:
  void SetUp() override { StartServer(ServerOptions{}); }

  void StartServer(ServerOptions options, const std::string& address = "127.0.0.1:0") {
    server_.reset();
    options.listen_address = address;
    options.workers = 4;
    absl::StatusOr<std::unique_ptr<BrainServer>> server =
        BrainServer::Start(std::move(options), FakeFactories(&counters_));
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    ASSERT_GT(server_->port(), 0);
    channel_ = Connect(server_->address());
  }

  void TearDown() override {
    // A failed gated test must not leave a worker blocked in the strategy.
    if (!gate_release_.HasBeenNotified()) gate_release_.Notify();
    server_.reset();
  }

  // Declared before the counters that point at them (outlive the server).
  absl::Notification gate_entered_;
  absl::Notification gate_release_;
  FakeCounters counters_;
  std::unique_ptr<BrainServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
};

TEST_F(BrainServerTest, ReportsTheBoundPort) {
  EXPECT_EQ(server_->address(), absl::StrCat("127.0.0.1:", server_->port()));
}

// Players on the brain's host may connect over a Unix socket (one kernel
// hop fewer than loopback TCP); the session is the same.
TEST_F(BrainServerTest, UnixSocketSessionIsAnswered) {
  const std::string path = absl::StrCat(::testing::TempDir(), "/ss2d-brain-", getpid(), ".sock");
  StartServer(ServerOptions{}, "unix:" + path);
  EXPECT_EQ(server_->address(), "unix:" + path);
  PlayerClient client(channel_);
  ASSERT_TRUE(client.Hello(MakeHello("m-unix", "Alpha", 3)).has_value());
  for (int i = 1; i <= 5; ++i) {
    std::optional<pb::Decision> decision = client.Decide(static_cast<uint64_t>(i), 10 + i);
    ASSERT_TRUE(decision.has_value()) << "decision " << i;
    EXPECT_EQ(decision->cycle(), 10 + i);
    EXPECT_EQ(decision->commands().body().dash().power(), 10.0 + i);  // the fake's: the cycle
  }
  EXPECT_TRUE(client.Close().ok());
  EXPECT_EQ(counters_.decides.load(), 5);
}

TEST_F(BrainServerTest, NormalSessionIsAnsweredInOrder) {
  PlayerClient client(channel_);
  std::optional<pb::HelloAck> ack = client.Hello(MakeHello("m1", "Alpha", 9));
  ASSERT_TRUE(ack.has_value());
  EXPECT_FALSE(ack->resumed());
  EXPECT_FALSE(ack->session_id().empty());
  EXPECT_EQ(ack->strategy(), "fake");

  for (int i = 1; i <= 20; ++i) {
    std::optional<pb::Decision> decision = client.Decide(static_cast<uint64_t>(i), 100 + i);
    ASSERT_TRUE(decision.has_value()) << "decision " << i;
    EXPECT_EQ(decision->sequence(), static_cast<uint64_t>(i));
    EXPECT_EQ(decision->cycle(), 100 + i);
    ASSERT_TRUE(decision->commands().has_body());
    EXPECT_EQ(decision->commands().body().dash().power(), 100.0 + i);
    EXPECT_GE(decision->timings().total_us(), decision->timings().decide_us());
  }

  // Pipelined requests are still answered one by one, in order.
  for (int i = 21; i <= 30; ++i) {
    ASSERT_TRUE(client.SendDecision(PlayerClient::Request(static_cast<uint64_t>(i), 100 + i)));
  }
  for (int i = 21; i <= 30; ++i) {
    std::optional<pb::BrainMessage> reply = client.Read();
    ASSERT_TRUE(reply.has_value() && reply->has_decision());
    EXPECT_EQ(reply->decision().sequence(), static_cast<uint64_t>(i));
  }
  EXPECT_EQ(counters_.decides.load(), 30);

  pb::AgentMessage goodbye;
  goodbye.mutable_goodbye()->set_reason("match over");
  ASSERT_TRUE(client.Send(goodbye));
  grpc::Status status = client.Drain();
  EXPECT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(server_->registry().size(), 0u);  // goodbye forgets the session
}

TEST_F(BrainServerTest, ClosedStreamKeepsTheSessionForResume) {
  std::string session_id;
  {
    PlayerClient client(channel_);
    std::optional<pb::HelloAck> ack = client.Hello(MakeHello("m1", "Alpha", 4));
    ASSERT_TRUE(ack.has_value());
    session_id = ack->session_id();
    ASSERT_TRUE(client.Decide(1, 10).has_value());
    EXPECT_TRUE(client.Close().ok());
  }
  EXPECT_EQ(server_->registry().size(), 1u);

  PlayerClient again(channel_);
  std::optional<pb::HelloAck> ack = again.Hello(MakeHello("m1", "Alpha", 4));
  ASSERT_TRUE(ack.has_value());
  EXPECT_TRUE(ack->resumed());
  EXPECT_EQ(ack->session_id(), session_id);
  EXPECT_EQ(counters_.world_models_made.load(), 1);
  EXPECT_EQ(counters_.inits.load(), 1);
  // A new stream may start its sequence anew.
  std::optional<pb::Decision> decision = again.Decide(1, 11);
  ASSERT_TRUE(decision.has_value());
  EXPECT_EQ(decision->cycle(), 11);
  EXPECT_TRUE(again.Close().ok());
}

TEST_F(BrainServerTest, NewerStreamTakesOverAndTheOldOneIsAborted) {
  PlayerClient old_stream(channel_);
  ASSERT_TRUE(old_stream.Hello(MakeHello("m1", "Alpha", 2)).has_value());
  PlayerClient new_stream(channel_);
  std::optional<pb::HelloAck> ack = new_stream.Hello(MakeHello("m1", "Alpha", 2));
  ASSERT_TRUE(ack.has_value());
  EXPECT_TRUE(ack->resumed());

  EXPECT_FALSE(old_stream.Decide(1, 1).has_value());
  grpc::Status status = old_stream.Drain();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::ABORTED);
  EXPECT_THAT(status.error_message(), HasSubstr("taken over"));

  EXPECT_TRUE(new_stream.Decide(1, 1).has_value());
  EXPECT_TRUE(new_stream.Close().ok());
}

TEST_F(BrainServerTest, SessionLimitGivesResourceExhausted) {
  ServerOptions options;
  options.registry.max_sessions = 2;
  StartServer(options);
  PlayerClient a(channel_), b(channel_), c(channel_);
  ASSERT_TRUE(a.Hello(MakeHello("m", "T", 1)).has_value());
  ASSERT_TRUE(b.Hello(MakeHello("m", "T", 2)).has_value());
  EXPECT_FALSE(c.Hello(MakeHello("m", "T", 3)).has_value());
  grpc::Status status = c.Drain();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("session limit"));
  EXPECT_TRUE(a.Close().ok());
  EXPECT_TRUE(b.Close().ok());
}

TEST_F(BrainServerTest, OpenStreamLimitGivesResourceExhausted) {
  ServerOptions options;
  options.service.max_open_streams = 1;
  StartServer(options);
  PlayerClient first(channel_);
  ASSERT_TRUE(first.Hello(MakeHello("m", "T", 1)).has_value());  // the stream is open now
  PlayerClient second(channel_);
  EXPECT_FALSE(second.Hello(MakeHello("m", "T", 2)).has_value());
  grpc::Status status = second.Drain();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("too many open streams"));
  EXPECT_TRUE(first.Decide(1, 1).has_value());
  EXPECT_TRUE(first.Close().ok());
}

// One hostile stream: what it sends, and how it must end.
struct HostileCase {
  std::string name;
  std::vector<pb::AgentMessage> messages;
  grpc::StatusCode expected_code;
  std::string expected_reason;  // a substring of the status message
};

pb::AgentMessage HelloMsg(const pb::Hello& hello) {
  pb::AgentMessage message;
  *message.mutable_hello() = hello;
  return message;
}

pb::AgentMessage DecisionMsg(const pb::DecisionRequest& request) {
  pb::AgentMessage message;
  *message.mutable_decision() = request;
  return message;
}

std::vector<HostileCase> HostileCases() {
  const pb::AgentMessage hello = HelloMsg(MakeHello("evil", "Evil", 1));
  std::vector<HostileCase> cases;

  cases.push_back({"no hello first",
                   {DecisionMsg(PlayerClient::Request(1, 1))},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "first message of a stream must be a hello"});

  pb::DecisionRequest nan = PlayerClient::Request(1, 1);
  pb::See* see = nan.add_messages()->mutable_see();
  see->add_players()->set_distance(3.0);
  see->add_players()->set_direction(std::numeric_limits<double>::quiet_NaN());
  cases.push_back({"NaN",
                   {hello, DecisionMsg(nan)},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "decision.messages[1].see.players[1].direction is NaN"});

  pb::DecisionRequest inf = PlayerClient::Request(1, 1);
  inf.add_messages()->mutable_fullstate()->mutable_ball()->set_x(
      std::numeric_limits<double>::infinity());
  cases.push_back({"infinity",
                   {hello, DecisionMsg(inf)},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "decision.messages[1].fullstate.ball.x is +inf"});

  cases.push_back({"unum 99",
                   {HelloMsg(MakeHello("evil", "Evil", 99))},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "hello.unum is 99; must be 1..11"});

  pb::DecisionRequest crowd = PlayerClient::Request(1, 1);
  pb::See* crowded = crowd.add_messages()->mutable_see();
  for (int i = 0; i < 10'000; ++i) crowded->add_players()->set_distance(1.0 + i);
  cases.push_back({"10000 players",
                   {hello, DecisionMsg(crowd)},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "see.players has 10000 entries; at most 64"});

  pb::DecisionRequest huge = PlayerClient::Request(1, 1);
  huge.add_messages()->mutable_hear()->set_referee(std::string(50 * 1000 * 1000, 'x'));
  cases.push_back(
      {"50 MB message", {hello, DecisionMsg(huge)}, grpc::StatusCode::RESOURCE_EXHAUSTED, ""});

  cases.push_back(
      {"sequence going back",
       {hello, DecisionMsg(PlayerClient::Request(5, 1)), DecisionMsg(PlayerClient::Request(4, 2))},
       grpc::StatusCode::INVALID_ARGUMENT,
       "must increase"});

  pb::AgentMessage empty;
  cases.push_back({"empty message", {empty}, grpc::StatusCode::INVALID_ARGUMENT, "no body"});
  return cases;
}

TEST_F(BrainServerTest, HostileStreamsEndAloneWhileOthersAreServed) {
  // A well-behaved session, checked between hostile streams...
  PlayerClient good(channel_);
  ASSERT_TRUE(good.Hello(MakeHello("m1", "Good", 10)).has_value());
  uint64_t good_sequence = 0;

  // ...and another one running concurrently throughout, on its own channel.
  std::atomic<bool> stop{false};
  std::atomic<int> background_answered{0};
  std::atomic<int> background_failed{0};
  std::thread background([&] {
    PlayerClient client(Connect(server_->address()));
    if (!client.Hello(MakeHello("m1", "Good", 11)).has_value()) {
      background_failed.fetch_add(1);
      return;
    }
    for (uint64_t sequence = 1; !stop.load(); ++sequence) {
      std::optional<pb::Decision> decision = client.Decide(sequence, static_cast<int>(sequence));
      if (decision.has_value() && decision->sequence() == sequence) {
        background_answered.fetch_add(1);
      } else {
        background_failed.fetch_add(1);
        break;
      }
    }
    if (!client.Close().ok()) background_failed.fetch_add(1);
  });

  for (const HostileCase& hostile : HostileCases()) {
    SCOPED_TRACE(hostile.name);
    PlayerClient client(Connect(server_->address()));
    for (const pb::AgentMessage& message : hostile.messages) {
      if (!client.Send(message)) break;  // the server may already have ended it
    }
    const grpc::Status status = client.Drain();
    EXPECT_EQ(status.error_code(), hostile.expected_code) << status.error_message();
    EXPECT_FALSE(status.error_message().empty());
    EXPECT_THAT(status.error_message(), HasSubstr(hostile.expected_reason));

    std::optional<pb::Decision> decision = good.Decide(++good_sequence, 1);
    ASSERT_TRUE(decision.has_value()) << "the good session was not answered";
    EXPECT_EQ(decision->sequence(), good_sequence);
  }
  // The background session must have been answered during the hostile run
  // (at least once: it is checked before it is told to stop).
  while (background_answered.load() == 0 && background_failed.load() == 0) {
    std::optional<pb::Decision> decision = good.Decide(++good_sequence, 1);
    ASSERT_TRUE(decision.has_value());
  }
  stop.store(true);
  background.join();
  EXPECT_EQ(background_failed.load(), 0);
  EXPECT_GT(background_answered.load(), 0);
  EXPECT_TRUE(good.Close().ok());
  EXPECT_GE(server_->service().streams_rejected(), 6);
}

// The fake strategy's answer to request `sequence`: the same sequence, a
// dash of power `sequence`.
bool IsFakeAnswer(const pb::Decision& decision, uint64_t sequence) {
  return decision.sequence() == sequence &&
         decision.commands().body().dash().power() == static_cast<double>(sequence);
}

TEST_F(BrainServerTest, ManySessionsFromTwoMatchesAreAllAnswered) {
  constexpr int kDecisions = 10;
  std::vector<std::thread> players;
  std::atomic<int> answered{0};
  std::atomic<int> failures{0};
  for (const char* match : {"match-a", "match-b"}) {
    for (const char* team : {"Left", "Right"}) {
      for (int unum = 1; unum <= 11; ++unum) {
        players.emplace_back([&, match, team, unum] {
          PlayerClient client(channel_);
          const pb::Side side = std::string(team) == "Left" ? pb::SIDE_LEFT : pb::SIDE_RIGHT;
          std::optional<pb::HelloAck> ack = client.Hello(MakeHello(match, team, unum, side));
          if (!ack.has_value() || ack->resumed()) {
            failures.fetch_add(1);
            return;
          }
          for (int i = 1; i <= kDecisions; ++i) {
            std::optional<pb::Decision> decision = client.Decide(static_cast<uint64_t>(i), i);
            if (!decision.has_value() || !IsFakeAnswer(*decision, static_cast<uint64_t>(i))) {
              failures.fetch_add(1);
              return;
            }
            answered.fetch_add(1);
          }
          if (!client.Close().ok()) failures.fetch_add(1);
        });
      }
    }
  }
  for (std::thread& player : players) player.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(answered.load(), 44 * kDecisions);
  EXPECT_EQ(server_->registry().size(), 44u);
  EXPECT_EQ(counters_.world_models_made.load(), 44);
}

// --inline_decisions: decisions run on the gRPC thread that read them; a
// team's streams are still all answered, each in order, pipelined too.
TEST_F(BrainServerTest, InlineDecisionsAreAnsweredInOrder) {
  ServerOptions options;
  options.service.inline_decisions = true;
  StartServer(options);
  std::vector<std::thread> players;
  std::atomic<int> answered{0};
  std::atomic<int> failures{0};
  for (int unum = 1; unum <= 11; ++unum) {
    players.emplace_back([&, unum] {
      PlayerClient client(channel_);
      if (!client.Hello(MakeHello("inline", "Left", unum)).has_value()) {
        failures.fetch_add(1);
        return;
      }
      for (int i = 1; i <= 10; ++i) {
        if (!client.SendDecision(PlayerClient::Request(static_cast<uint64_t>(i), i))) {
          failures.fetch_add(1);
          return;
        }
      }
      for (int i = 1; i <= 10; ++i) {
        std::optional<pb::BrainMessage> reply = client.Read();
        if (!reply.has_value() || !reply->has_decision() ||
            !IsFakeAnswer(reply->decision(), static_cast<uint64_t>(i))) {
          failures.fetch_add(1);
          return;
        }
        answered.fetch_add(1);
      }
      if (!client.Close().ok()) failures.fetch_add(1);
    });
  }
  for (std::thread& player : players) player.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(answered.load(), 110);
  EXPECT_EQ(counters_.decides.load(), 110);
}

TEST_F(BrainServerTest, StuckDecisionDoesNotStallOtherStreams) {
  absl::Notification& entered = gate_entered_;
  absl::Notification& release = gate_release_;
  counters_.gated_unum = 11;
  counters_.gate_entered = &entered;
  counters_.gate = &release;

  PlayerClient stuck(channel_);
  ASSERT_TRUE(stuck.Hello(MakeHello("m1", "Alpha", 11)).has_value());
  for (int i = 1; i <= 10; ++i) {  // one in the strategy, the rest queued or unread
    ASSERT_TRUE(stuck.SendDecision(PlayerClient::Request(static_cast<uint64_t>(i), i)));
  }
  entered.WaitForNotification();

  PlayerClient other(channel_);
  ASSERT_TRUE(other.Hello(MakeHello("m1", "Alpha", 5)).has_value());
  for (int i = 1; i <= 5; ++i) {
    std::optional<pb::Decision> decision = other.Decide(static_cast<uint64_t>(i), i);
    ASSERT_TRUE(decision.has_value());
    EXPECT_EQ(decision->sequence(), static_cast<uint64_t>(i));
  }

  release.Notify();
  for (int i = 1; i <= 10; ++i) {
    std::optional<pb::BrainMessage> reply = stuck.Read();
    ASSERT_TRUE(reply.has_value() && reply->has_decision());
    EXPECT_EQ(reply->decision().sequence(), static_cast<uint64_t>(i));
  }
  EXPECT_TRUE(stuck.Close().ok());
  EXPECT_TRUE(other.Close().ok());
}

TEST_F(BrainServerTest, ShutdownEndsOpenStreams) {
  PlayerClient client(channel_);
  ASSERT_TRUE(client.Hello(MakeHello("m1", "Alpha", 3)).has_value());
  ASSERT_TRUE(client.Decide(1, 1).has_value());
  server_->Shutdown(absl::ZeroDuration());
  EXPECT_FALSE(client.Decide(2, 2).has_value());
  EXPECT_FALSE(client.Drain().ok());
  server_->Shutdown();  // idempotent
}

TEST(BrainBinaryTest, ServesWritesItsPortAndExitsOnSigterm) {
  const std::string port_file = absl::StrCat(::testing::TempDir(), "/ss2d_brain_port_", getpid());
  std::remove(port_file.c_str());
  const std::string binary = std::string(SS2D_BIN_DIR) + "/ss2d-brain";
  const std::string port_flag = "--port_file=" + port_file;

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(binary.c_str(), binary.c_str(), "--listen=127.0.0.1:0", port_flag.c_str(), "--workers=2",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Bounded wait for the port file (the child writes it once it listens).
  int port = 0;
  for (int attempt = 0; attempt < 300 && port == 0; ++attempt) {
    std::ifstream(port_file) >> port;
    if (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_GT(port, 0);
  if (port > 0) {
    PlayerClient client(Connect(absl::StrCat("127.0.0.1:", port)));
    pb::Hello hello = MakeHello("bin", "Binary", 7);
    std::optional<pb::HelloAck> ack = client.Hello(hello);
    ASSERT_TRUE(ack.has_value());
    EXPECT_FALSE(ack->strategy().empty());
    std::optional<pb::Decision> decision = client.Decide(1, 0);
    ASSERT_TRUE(decision.has_value());
    EXPECT_EQ(decision->sequence(), 1u);
    EXPECT_TRUE(decision->commands().has_body());  // the real baseline strategy
    EXPECT_TRUE(client.Close().ok());
  }
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int wait_status = 0;
  ASSERT_EQ(waitpid(pid, &wait_status, 0), pid);
  EXPECT_TRUE(WIFEXITED(wait_status));
  EXPECT_EQ(WEXITSTATUS(wait_status), 0);
  std::remove(port_file.c_str());
}

}  // namespace
}  // namespace ss2d::serving
