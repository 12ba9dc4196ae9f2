// End-to-end tests of the proxy: a fake rcssserver (replaying recorded
// transcripts over UDP on 127.0.0.1), a real ss2d-brain process and a real
// ss2d-agent process. Every process is stopped by its pid.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "absl/strings/str_join.h"
#include "gtest/gtest.h"
#include "tests/e2e/child_process.h"
#include "tests/e2e/command_checker.h"
#include "tests/e2e/fake_brain.h"
#include "tests/e2e/fake_rcssserver.h"

namespace ss2d::e2e {
namespace {

const std::string kData = SS2D_TEST_DATA_DIR;
const std::string kBin = SS2D_BIN_DIR;

// A number from the agent's stats JSON, -1 when absent.
long StatValue(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": ([0-9]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern)) return -1;
  return std::atol(match[1].str().c_str());
}

int CountThinks(const Transcript& t) {
  return static_cast<int>(std::count(t.datagrams.begin(), t.datagrams.end(), "(think)"));
}

std::unique_ptr<ChildProcess> StartAgent(const std::string& dir, int server_port, int brain_port,
                                         std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {kBin + "/ss2d-agent",
                                   "--host=127.0.0.1",
                                   "--port=" + std::to_string(server_port),
                                   "--team=E2E",
                                   "--brain=127.0.0.1:" + std::to_string(brain_port),
                                   "--match_id=e2e",
                                   "--stats_file=" + dir + "/agent_stats.json",
                                   "--log_level=info"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto agent = ChildProcess::Spawn(argv, dir + "/agent.out", dir + "/agent.err");
  EXPECT_TRUE(agent.ok()) << agent.status();
  return agent.ok() ? std::move(*agent) : nullptr;
}

// Every decision point answered with well-formed commands, at most one body
// command, and (done) in synch mode.
// `require_body`: also exactly one body command per decision point (our
// fake brain and the fallback always send one; the real brain may choose not
// to).
void ExpectAllAnswered(const FakeServerResult& result, bool synch, const std::string& agent_log,
                       bool require_body = false) {
  int answered = 0;
  for (size_t i = 0; i < result.points.size(); ++i) {
    const DecisionPoint& p = result.points[i];
    SCOPED_TRACE("decision point " + std::to_string(i) + " (" + p.trigger + ")");
    int body = 0;
    for (const std::string& d : p.received) {
      const CheckedCommands checked = CheckCommands(d);
      EXPECT_TRUE(checked.ok) << checked.error;
      body += checked.body_commands;
      if (!synch) {
        EXPECT_FALSE(checked.done) << d;
      }
    }
    EXPECT_LE(body, 1) << "more than one body command in one cycle";
    if (synch) {
      EXPECT_TRUE(p.done) << "no (done); agent log:\n" << agent_log;
      if (require_body) {
        EXPECT_EQ(body, 1) << "a think without a body command";
      }
    }
    if (!p.received.empty()) ++answered;
  }
  if (synch) {
    EXPECT_EQ(answered, static_cast<int>(result.points.size()));
  }
}

class E2eTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("ss2d_e2e_"); }
  // Logs stay for a failed test (its messages name them).
  void TearDown() override {
    if (!HasFailure()) {
      std::error_code ignored;
      std::filesystem::remove_all(dir_, ignored);
    } else {
      std::printf("e2e files kept in %s\n", dir_.c_str());
    }
  }
  // Runs ss2d-agent against the fake `server` and the brain at `brain_port`
  // until the replay ends, expects the agent to exit with `expected_exit`
  // and returns its log. Callers check HasFatalFailure() afterwards.
  std::string RunAgentToEnd(FakeRcssserver& server, int brain_port, std::vector<std::string> flags,
                            int expected_exit = 0) {
    std::string log;
    RunAgentToEndInto(server, brain_port, std::move(flags), expected_exit, &log);
    return log;
  }
  std::string dir_;

 private:
  void RunAgentToEndInto(FakeRcssserver& server, int brain_port, std::vector<std::string> flags,
                         int expected_exit, std::string* log) {
    auto agent = StartAgent(dir_, server.port(), brain_port, std::move(flags));
    ASSERT_NE(agent, nullptr);
    server.Wait();
    const std::optional<int> code = agent->WaitFor(10000);
    *log = ReadFile(dir_ + "/agent.err");
    ASSERT_TRUE(code.has_value()) << "agent did not exit after the replay; log:\n" << *log;
    EXPECT_EQ(*code, expected_exit) << *log;
  }
};

class SynchReplayTest : public E2eTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(SynchReplayTest, EveryThinkAnsweredByTheBrainWithCommandsAndDone) {
  int brain_port = 0;
  auto brain = StartBrain(dir_, &brain_port);
  ASSERT_TRUE(brain.ok()) << brain.status();

  auto transcript = LoadTranscript(kData + "/" + GetParam());
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  ASSERT_GT(thinks, 50);
  FakeServerOptions options;
  options.synch = true;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();

  const std::string log = RunAgentToEnd(**server, brain_port, {"--decision_deadline_ms=200"});
  if (HasFatalFailure()) return;

  const FakeServerResult& result = (*server)->result();
  ASSERT_TRUE(result.error.empty()) << result.error;
  EXPECT_EQ(result.init, "(init E2E (version 18))");
  EXPECT_EQ(static_cast<int>(result.points.size()), thinks);
  ExpectAllAnswered(result, /*synch=*/true, log);
  EXPECT_TRUE(result.got_bye);
  EXPECT_EQ(result.sent_to_init_port_after_init, 0);
  // The opponents' say is switched off once, before the first think, on
  // the dedicated port.
  EXPECT_EQ(std::count(result.before_first_point.begin(), result.before_first_point.end(),
                       "(ear (off opp))"),
            1)
      << absl::StrJoin(result.before_first_point, " | ");

  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  EXPECT_EQ(StatValue(stats, "decisions"), thinks) << stats;
  EXPECT_EQ(StatValue(stats, "think"), thinks) << stats;
  // The brain, not the fallback, answered (nearly) all of them.
  EXPECT_GE(StatValue(stats, "brain_decisions"), thinks * 9 / 10) << stats << log;
  EXPECT_EQ(StatValue(stats, "reconnects"), 0) << stats;
  EXPECT_NE(log.find("round_trip_ms p50="), std::string::npos) << log;

  (*brain)->Signal(SIGTERM);
  EXPECT_TRUE((*brain)->WaitFor(5000).has_value());
}

INSTANTIATE_TEST_SUITE_P(Transcripts, SynchReplayTest,
                         ::testing::Values("player_v18.txt", "player_v18_vs_helios.txt"));

TEST_F(E2eTest, BrainKilledMidwayFallbackAnswersThenSessionResumes) {
  int brain_port = 0;
  auto first_brain = StartBrain(dir_, &brain_port);
  ASSERT_TRUE(first_brain.ok()) << first_brain.status();
  std::unique_ptr<ChildProcess> brain = std::move(*first_brain);

  auto transcript = LoadTranscript(kData + "/player_v18_vs_helios.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  constexpr int kKillAt = 25;
  constexpr int kRestartAt = 50;
  ASSERT_GT(thinks, kRestartAt + 40);

  bool restarted = false;
  std::string restart_error;
  FakeServerOptions options;
  options.synch = true;
  options.cycle_pause_ms = 25;
  options.after_think = [&](int index) {
    if (index == kKillAt) {
      brain->Signal(SIGKILL);
      brain->WaitFor(5000);
    } else if (index == kRestartAt) {
      int port = brain_port;  // the same address: the agent reconnects there
      auto again = StartBrain(dir_, &port);
      if (again.ok()) {
        brain = std::move(*again);
        restarted = true;
      } else {
        restart_error = again.status().ToString();
      }
    }
  };
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log = RunAgentToEnd(**server, brain_port, {"--decision_deadline_ms=200"});
  if (HasFatalFailure()) return;
  ASSERT_TRUE(restarted) << restart_error;

  const FakeServerResult& result = (*server)->result();
  ASSERT_TRUE(result.error.empty()) << result.error;
  EXPECT_EQ(static_cast<int>(result.points.size()), thinks);
  ExpectAllAnswered(result, /*synch=*/true, log);
  EXPECT_TRUE(result.got_bye);

  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  EXPECT_EQ(StatValue(stats, "decisions"), thinks) << stats;
  // While the brain was dead the fallback answered every think.
  EXPECT_GE(StatValue(stats, "fallbacks"), kRestartAt - kKillAt - 1) << stats << log;
  // Before the kill and after the restart the brain answered.
  EXPECT_GE(StatValue(stats, "brain_decisions"), kKillAt / 2) << stats << log;
  EXPECT_GE(StatValue(stats, "reconnects"), 1) << stats << log;
  EXPECT_GT(StatValue(stats, "brain_decisions_after_reconnect"), 0) << stats << log;

  brain->Signal(SIGTERM);
  EXPECT_TRUE(brain->WaitFor(5000).has_value());
}

TEST_F(E2eTest, RealTimeReplayDecidesOnSeeOrAfterSenseBody) {
  int brain_port = 0;
  auto brain = StartBrain(dir_, &brain_port);
  ASSERT_TRUE(brain.ok()) << brain.status();

  auto transcript = LoadAnnotatedPlayerStream(kData + "/player_v18_realtime.annotated.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  ASSERT_EQ(CountThinks(*transcript), 0);
  FakeServerOptions options;
  options.synch = false;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log = RunAgentToEnd(**server, brain_port, {"--see_wait_ms=30"});
  if (HasFatalFailure()) return;

  const FakeServerResult& result = (*server)->result();
  ASSERT_TRUE(result.error.empty()) << result.error;
  ASSERT_GT(result.points.size(), 100u);
  // Every datagram well-formed, no (done), at most one body command per
  // cycle. The fake files a datagram under the latest sense_body it sent, so
  // on a loaded machine an answer can slide into the next cycle's window
  // (that one then shows two, the previous none): counted, and bounded.
  int with_see = 0, without_see = 0, answered = 0, slid = 0;
  for (size_t i = 0; i < result.points.size(); ++i) {
    const DecisionPoint& p = result.points[i];
    SCOPED_TRACE("decision point " + std::to_string(i) + " (" + p.trigger + ")");
    (p.saw_see ? with_see : without_see)++;
    int body = 0;
    for (const std::string& d : p.received) {
      const CheckedCommands checked = CheckCommands(d);
      EXPECT_TRUE(checked.ok) << checked.error;
      EXPECT_FALSE(checked.done) << d;
      body += checked.body_commands;
    }
    if (body > 1 && i > 0 && result.points[i - 1].received.empty()) {
      ++slid;
      EXPECT_EQ(p.received.size(), 2u);
    } else {
      EXPECT_LE(body, 1) << "more than one body command in one cycle";
    }
    if (!p.received.empty()) ++answered;
  }
  EXPECT_LE(slid, 3);
  ASSERT_GT(with_see, 0);
  ASSERT_GT(without_see, 0);
  EXPECT_TRUE(result.got_bye);

  // One decision per cycle, see or not. A cycle is skipped (and counted)
  // only when the next sense_body came before its see-wait ran out, which a
  // replay on a loaded machine can cause; the replay keeps 100 ms cycles, so
  // that is rare.
  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  const long skipped = StatValue(stats, "skipped_cycles");
  const long stale = StatValue(stats, "stale_decisions_dropped");
  ASSERT_GE(skipped, 0) << stats;
  ASSERT_GE(stale, 0) << stats;
  EXPECT_LE(skipped + stale, 5) << stats;
  EXPECT_EQ(answered + slid + skipped + stale, static_cast<long>(result.points.size()))
      << log << stats;
  EXPECT_EQ(StatValue(stats, "decisions"), answered + slid) << stats;
  EXPECT_EQ(StatValue(stats, "think"), 0) << stats;
  EXPECT_GT(StatValue(stats, "see"), 0) << stats;
  EXPECT_GT(StatValue(stats, "sense_body_timeout"), 0) << stats;
  EXPECT_LE(StatValue(stats, "see"), with_see) << stats;
  EXPECT_LE(StatValue(stats, "sense_body_timeout"), without_see) << stats;
  EXPECT_EQ(StatValue(stats, "see") + StatValue(stats, "sense_body_timeout") + skipped + stale,
            static_cast<long>(result.points.size()))
      << stats;

  (*brain)->Signal(SIGTERM);
  EXPECT_TRUE((*brain)->WaitFor(5000).has_value());
}

TEST_F(E2eTest, LateBrainAnswersAreReplacedByTheFallbackAndDropped) {
  constexpr int kLateEvery = 3;
  FakeBrain brain(kLateEvery, /*late_ms=*/120);
  ASSERT_GT(brain.port(), 0);
  auto transcript = LoadTranscript(kData + "/player_v18.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  FakeServerOptions options;
  options.cycle_pause_ms = 60;  // the fake brain catches up between cycles
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log = RunAgentToEnd(**server, brain.port(), {"--decision_deadline_ms=40"});
  if (HasFatalFailure()) return;

  const FakeServerResult& result = (*server)->result();
  ASSERT_TRUE(result.error.empty()) << result.error;
  ASSERT_EQ(static_cast<int>(result.points.size()), thinks);
  ExpectAllAnswered(result, /*synch=*/true, log, /*require_body=*/true);
  // The brain's answers carry (say "sN") for request N. Late ones (N a
  // multiple of kLateEvery) must never reach the server; the others arrive
  // in order, each in the cycle of its own think.
  const std::regex say("\\(say \"?s([0-9]+)\"?\\)");
  long last = 0;
  int from_brain = 0;
  for (const DecisionPoint& p : result.points) {
    for (const std::string& d : p.received) {
      std::smatch match;
      if (!std::regex_search(d, match, say)) continue;
      const long n = std::atol(match[1].str().c_str());
      EXPECT_NE(n % kLateEvery, 0) << "a late answer was sent: " << d;
      EXPECT_GT(n, last) << d;
      last = n;
      ++from_brain;
    }
  }
  EXPECT_GE(from_brain, thinks / 2) << log;
  EXPECT_EQ(brain.sequence_errors(), 0);
  EXPECT_LE(brain.requests(), thinks);
  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  EXPECT_EQ(StatValue(stats, "brain_decisions"), from_brain) << stats;
  EXPECT_GE(StatValue(stats, "fallbacks"), brain.requests() / kLateEvery) << stats;
  EXPECT_GE(StatValue(stats, "late_decisions_dropped"), brain.requests() / kLateEvery - 1) << stats;

  // The Hello told the brain who this player is, with the init parameters.
  const brain::v1::Hello hello = brain.hello();
  EXPECT_EQ(hello.match_id(), "e2e");
  EXPECT_EQ(hello.team_name(), "E2E");
  EXPECT_EQ(hello.side(), brain::v1::SIDE_LEFT);
  EXPECT_EQ(hello.unum(), 1);
  EXPECT_EQ(hello.protocol_version(), 18);
  EXPECT_EQ(hello.init().player_types_size(), 18);
  EXPECT_TRUE(hello.init().server_param().synch_mode());
  EXPECT_TRUE(brain.got_goodbye());
}

TEST_F(E2eTest, AgentExitsWhenTheServerGoesSilent) {
  FakeBrain brain(0, 0);
  auto transcript = LoadTranscript(kData + "/player_v18.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  FakeServerOptions options;
  options.send_time_up = false;
  options.bye_timeout_ms = 0;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log =
      RunAgentToEnd(**server, brain.port(), {"--server_timeout_ms=1000"}, /*expected_exit=*/3);
  if (HasFatalFailure()) return;
  EXPECT_NE(log.find("went away"), std::string::npos) << log;
  EXPECT_EQ(StatValue(ReadFile(dir_ + "/agent_stats.json"), "decisions"), CountThinks(*transcript));
}

TEST_F(E2eTest, ResumedHelloCarriesThePlayerTypeChangesSeenSince) {
  // The brain refuses request 60 (after the transcript's change_player_type
  // messages): the stream ends, the agent reconnects and resends its Hello.
  FakeBrain brain(0, 0, /*fail_at_request=*/60);
  auto transcript = LoadTranscript(kData + "/player_v18_vs_helios.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  const int changes = static_cast<int>(
      std::count_if(transcript->datagrams.begin(), transcript->datagrams.end(),
                    [](const std::string& d) { return d.rfind("(change_player_type", 0) == 0; }));
  ASSERT_GT(changes, 0);
  FakeServerOptions options;
  options.cycle_pause_ms = 10;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log = RunAgentToEnd(**server, brain.port(), {"--decision_deadline_ms=200"});
  if (HasFatalFailure()) return;
  ExpectAllAnswered((*server)->result(), /*synch=*/true, log, /*require_body=*/true);

  const std::vector<brain::v1::Hello> hellos = brain.hellos();
  ASSERT_GE(hellos.size(), 2u) << log;
  EXPECT_EQ(hellos.front().init().changes_size(), 0);
  EXPECT_EQ(hellos.back().init().changes_size(), changes);
  EXPECT_EQ(hellos.back().unum(), hellos.front().unum());
  EXPECT_EQ(hellos.back().init().player_types_size(), 18);
  EXPECT_EQ(brain.sequence_errors(), 0);
  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  EXPECT_EQ(StatValue(stats, "decisions"), thinks) << stats;
  EXPECT_GE(StatValue(stats, "reconnects"), 1) << stats;
  EXPECT_GT(StatValue(stats, "brain_decisions_after_reconnect"), 0) << stats;
}

TEST_F(E2eTest, ReconnectFlagSendsReconnectAndKeepsTheUnum) {
  FakeBrain brain(0, 0);
  auto transcript = LoadTranscript(kData + "/player_v18.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  auto server = FakeRcssserver::Start(*transcript, FakeServerOptions());
  ASSERT_TRUE(server.ok()) << server.status();
  const std::string log = RunAgentToEnd(
      **server, brain.port(),
      {"--reconnect", "--unum_hint=5", "--decision_deadline_ms=200", "--hear_opponents"});
  if (HasFatalFailure()) return;
  EXPECT_EQ((*server)->result().init, "(reconnect E2E 5)");
  // --hear_opponents keeps the server's default: no ear command.
  for (const std::string& d : (*server)->result().before_first_point) {
    EXPECT_EQ(d.find("(ear"), std::string::npos) << d;
  }
  ExpectAllAnswered((*server)->result(), /*synch=*/true, log, /*require_body=*/true);
  EXPECT_EQ(brain.hello().unum(), 5);
  EXPECT_TRUE(brain.hello().init().init().reconnect());
}

// A UDP port on 127.0.0.1 where nobody answers.
int SilentPort(int* fd) {
  *fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(*fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(*fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return ntohs(addr.sin_port);
}

TEST_F(E2eTest, AgentWithoutServerExitsNonZeroWithOneLine) {
  int fd = -1;
  const int port = SilentPort(&fd);
  auto agent = ChildProcess::Spawn(
      {kBin + "/ss2d-agent", "--port=" + std::to_string(port), "--team=E2E", "--brain=127.0.0.1:1"},
      dir_ + "/agent.out", dir_ + "/agent.err");
  ASSERT_TRUE(agent.ok()) << agent.status();
  const std::optional<int> code = (*agent)->WaitFor(15000);
  close(fd);
  ASSERT_TRUE(code.has_value());
  EXPECT_NE(*code, 0);
  EXPECT_EQ(ReadFile(dir_ + "/agent.err"),
            "ss2d-agent: no rcssserver answered at 127.0.0.1:" + std::to_string(port) + "\n");
}

TEST_F(E2eTest, StartScriptWithoutServerSaysSoAndExitsNonZero) {
  int fd = -1;
  const int port = SilentPort(&fd);
  const std::string script = std::string(SS2D_SOURCE_DIR) + "/client-agent/start.sh";
  setenv("SS2D_BIN_DIR", kBin.c_str(), 1);  // the binaries of this build
  auto start =
      ChildProcess::Spawn({"/bin/bash", script, "-h", "127.0.0.1", "-p", std::to_string(port), "-t",
                           "E2E", "-n", "3", "--brain", "127.0.0.1:1", "--no-replay"},
                          dir_ + "/start.out", dir_ + "/start.err");
  ASSERT_TRUE(start.ok()) << start.status();
  const std::optional<int> code = (*start)->WaitFor(20000);
  close(fd);
  ASSERT_TRUE(code.has_value());
  EXPECT_NE(*code, 0);
  const std::string err = ReadFile(dir_ + "/start.err");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("no rcssserver answered at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << err;
}

// The pid of the local brain that start.sh reports on stdout, 0 if none.
pid_t StartedBrainPid(const std::string& out) {
  const std::regex pattern("started ss2d-brain \\(pid ([0-9]+)\\)");
  std::smatch match;
  if (!std::regex_search(out, match, pattern)) return 0;
  return static_cast<pid_t>(std::atol(match[1].str().c_str()));
}

// Gone, or a zombie nobody reaped yet.
bool ProcessGone(pid_t pid) {
  if (kill(pid, 0) != 0) return true;
  const std::string stat = ReadFile("/proc/" + std::to_string(pid) + "/stat");
  const size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'Z';
}

std::unique_ptr<ChildProcess> StartScript(const std::string& dir, int port,
                                          std::vector<std::string> extra) {
  setenv("SS2D_BIN_DIR", kBin.c_str(), 1);  // the binaries of this build
  std::vector<std::string> argv = {"/bin/bash",
                                   std::string(SS2D_SOURCE_DIR) + "/client-agent/start.sh", "-h",
                                   "127.0.0.1", "-p", std::to_string(port), "-t", "E2E",
                                   // The fake server has no online-coach port; PORT + 2 may be
                                   // another test's.
                                   "--no-coach"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto start = ChildProcess::Spawn(argv, dir + "/start.out", dir + "/start.err");
  EXPECT_TRUE(start.ok()) << start.status();
  return start.ok() ? std::move(*start) : nullptr;
}

TEST_F(E2eTest, StartScriptRunsATeamGoalieFirstWithItsOwnBrain) {
  constexpr int kPlayers = 3;
  auto transcript = LoadTranscript(kData + "/player_v18.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  FakeServerOptions options;
  options.players = kPlayers;
  options.cycle_pause_ms = 5;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  auto start = StartScript(dir_, (*server)->port(),
                           {"-n", std::to_string(kPlayers), "--match-id", "e2e-team", "--stats-dir",
                            dir_ + "/stats", "--", "--decision_deadline_ms=200"});
  ASSERT_NE(start, nullptr);
  (*server)->Wait();
  const std::optional<int> code = start->WaitFor(20000);
  const std::string err = ReadFile(dir_ + "/start.err");
  const std::string out = ReadFile(dir_ + "/start.out");
  ASSERT_TRUE(code.has_value()) << err;
  EXPECT_EQ(*code, 0) << err;

  for (int k = 0; k < kPlayers; ++k) {
    SCOPED_TRACE("player " + std::to_string(k + 1));
    const FakeServerResult& result = (*server)->result(static_cast<size_t>(k));
    ASSERT_TRUE(result.error.empty()) << result.error;
    // The goalie connects first.
    EXPECT_EQ(result.init, k == 0 ? "(init E2E (version 18) (goalie))" : "(init E2E (version 18))");
    EXPECT_EQ(static_cast<int>(result.points.size()), thinks);
    ExpectAllAnswered(result, /*synch=*/true, err);
    EXPECT_TRUE(result.got_bye);
    const std::string stats = ReadFile(dir_ + "/stats/E2E-" + std::to_string(k + 1) + ".json");
    EXPECT_EQ(StatValue(stats, "decisions"), thinks) << stats;
    EXPECT_GT(StatValue(stats, "brain_decisions"), thinks / 2) << stats << err;
  }
  // Its own brain ran, and was stopped when the players ended.
  const pid_t brain = StartedBrainPid(out);
  ASSERT_GT(brain, 0) << out;
  EXPECT_TRUE(ProcessGone(brain));
}

TEST_F(E2eTest, StartScriptStopsAllItsChildrenOnSigterm) {
  constexpr int kPlayers = 2;
  auto transcript = LoadTranscript(kData + "/player_v18_vs_helios.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const int thinks = CountThinks(*transcript);
  std::atomic<pid_t> script_pid{0};
  FakeServerOptions options;
  options.players = kPlayers;
  options.cycle_pause_ms = 20;
  options.after_think = [&](int index) {
    if (index == 20 && script_pid.load() > 0) kill(script_pid.load(), SIGTERM);
  };
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  auto start = StartScript(dir_, (*server)->port(), {"-n", std::to_string(kPlayers)});
  ASSERT_NE(start, nullptr);
  script_pid.store(start->pid());
  const std::optional<int> code = start->WaitFor(20000);
  (*server)->Wait();
  const std::string err = ReadFile(dir_ + "/start.err");
  ASSERT_TRUE(code.has_value()) << err;
  EXPECT_EQ(*code, 143) << err;
  for (int k = 0; k < kPlayers; ++k) {
    const FakeServerResult& result = (*server)->result(static_cast<size_t>(k));
    ASSERT_TRUE(result.error.empty()) << result.error;
    // The player said bye when it was stopped, long before the transcript ended.
    EXPECT_TRUE(result.got_bye) << "player " << k + 1;
    EXPECT_LT(static_cast<int>(result.points.size()), thinks) << "player " << k + 1;
  }
  const pid_t brain = StartedBrainPid(ReadFile(dir_ + "/start.out"));
  ASSERT_GT(brain, 0);
  EXPECT_TRUE(ProcessGone(brain));
}

}  // namespace
}  // namespace ss2d::e2e
