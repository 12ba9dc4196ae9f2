// The ss2d-coach binary against a scripted server on 127.0.0.1: the init
// retried after "(error no_such_team)", the dedicated port the init reply
// comes from, (eye on), (done) for every (think), the substitutions before
// the kick-off, and the exit after the last think at time_over. The server side replays the
// coach's lines of a real rcssserver 19 transcript.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/e2e/child_process.h"
#include "tests/e2e/test_udp_socket.h"
#include "tests/protocol/transcript.h"

namespace ss2d::e2e {
namespace {

const std::string kBin = SS2D_BIN_DIR;

// The recorded server -> coach parameter lines (server_param, player_param,
// player_type).
std::vector<std::string> RecordedParams() {
  std::vector<std::string> out;
  for (const ss2d::agent::testing::TranscriptLine& line :
       ss2d::agent::testing::ReadAnnotatedTranscript("coach_run_player_v18.annotated.txt")) {
    if (line.socket != "coach" || line.client_to_server) continue;
    if (line.message.rfind("(server_param", 0) == 0 ||
        line.message.rfind("(player_param", 0) == 0 || line.message.rfind("(player_type", 0) == 0)
      out.push_back(line.message);
  }
  return out;
}

// The test's directory for the coach's output, removed at the end.
struct ScopedTempDir {
  std::string path = MakeTempDir("ss2d-coach-test");
  ~ScopedTempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

TEST(CoachProcessTest, SubstitutesAnswersThinksAndExitsAtTimeOver) {
  const ScopedTempDir tmp;
  const std::string& dir = tmp.path;
  TestSocket init_port;
  TestSocket coach_port;  // the server's port for this coach
  auto coach =
      ChildProcess::Spawn({kBin + "/ss2d-coach", "--port=" + std::to_string(init_port.port()),
                           "--team=E2E", "--log_level=info"},
                          dir + "/coach.out", dir + "/coach.err");
  ASSERT_TRUE(coach.ok()) << coach.status();

  // The team has no player yet: refused, then asked again.
  sockaddr_in client{};
  std::optional<std::string> init = init_port.Receive(5000, &client);
  ASSERT_TRUE(init.has_value());
  EXPECT_EQ(*init, "(init E2E (version 18))");
  init_port.Send("(error no_such_team)", client);
  init = init_port.Receive(5000, &client);
  ASSERT_TRUE(init.has_value()) << ReadFile(dir + "/coach.err");
  EXPECT_EQ(*init, "(init E2E (version 18))");

  // Accepted from the dedicated port; everything after goes there.
  coach_port.Send("(init l ok)", client);
  std::optional<std::string> eye = coach_port.Receive(5000);
  ASSERT_TRUE(eye.has_value());
  EXPECT_EQ(*eye, "(eye on)");
  for (const std::string& m : RecordedParams()) coach_port.Send(m, client);

  std::vector<std::string> got;
  constexpr int kThinks = 3;
  for (int i = 0; i < kThinks; ++i) {
    coach_port.Send("(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0))", client);
    coach_port.Send("(think)", client);
    // Everything up to this think's (done).
    while (true) {
      std::optional<std::string> m = coach_port.Receive(5000);
      ASSERT_TRUE(m.has_value()) << "think " << i << ": " << ReadFile(dir + "/coach.err");
      got.push_back(*m);
      if (*m == "(done)") break;
    }
  }
  int dones = 0;
  int subs = 0;
  for (const std::string& m : got) {
    dones += m == "(done)" ? 1 : 0;
    subs += m.rfind("(change_player_type ", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(dones, kThinks);
  EXPECT_EQ(subs, 11);  // one round (the next is retry_cycles thinks later)
  EXPECT_EQ(got.front().rfind("(change_player_type 1 ", 0), 0u) << got.front();
  EXPECT_FALSE(init_port.Receive(100).has_value());

  coach_port.Send("(hear 6000 referee time_over)", client);
  coach_port.Send("(think)", client);
  EXPECT_EQ(coach_port.Receive(5000).value_or("nothing"), "(done)");
  const std::optional<int> code = (*coach)->WaitFor(5000);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0);
  EXPECT_NE(ReadFile(dir + "/coach.err").find("player types planned: 1:"), std::string::npos)
      << ReadFile(dir + "/coach.err");
}

TEST(CoachProcessTest, NoServerExitsWithOne) {
  const ScopedTempDir tmp;
  const std::string& dir = tmp.path;
  TestSocket silent;
  auto coach = ChildProcess::Spawn({kBin + "/ss2d-coach", "--port=" + std::to_string(silent.port()),
                                    "--team=E2E", "--init_timeout_ms=300"},
                                   dir + "/coach.out", dir + "/coach.err");
  ASSERT_TRUE(coach.ok()) << coach.status();
  const std::optional<int> code = (*coach)->WaitFor(5000);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 1);
  EXPECT_EQ(ReadFile(dir + "/coach.err"), "ss2d-coach: no rcssserver answered at 127.0.0.1:" +
                                              std::to_string(silent.port()) + "\n");
}

}  // namespace
}  // namespace ss2d::e2e
