// ss2d-agent: the thin per-player proxy between rcssserver (UDP, protocol
// v18) and the ss2d-brain decision service (gRPC).
//
// Exit codes: 0 at the end of the match or on SIGINT/SIGTERM; 1 when no
// rcssserver answered the init (one line on stderr says so); 2 on bad flags
// or when the server refused the init; 3 when the server went away.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "client-agent/runtime/agent.h"
#include "client-agent/runtime/log.h"

ABSL_FLAG(std::string, host, "127.0.0.1", "rcssserver host");
ABSL_FLAG(int, port, 6000, "rcssserver player port");
ABSL_FLAG(std::string, team, "ss2d", "team name ([A-Za-z0-9_-], at most 15 characters)");
ABSL_FLAG(int, unum_hint, 0, "uniform number to reclaim with --reconnect; 0 = none");
ABSL_FLAG(bool, reconnect, false, "send (reconnect TEAM UNUM_HINT) instead of init");
ABSL_FLAG(bool, goalie, false, "connect as the goalie");
ABSL_FLAG(std::string, brain, "127.0.0.1:50051", "the brain's gRPC address HOST:PORT");
ABSL_FLAG(std::string, match_id, "", "match id shared by the players of one match");
ABSL_FLAG(std::string, strategy, "", "named brain strategy to start with (empty = default)");
ABSL_FLAG(int, decision_deadline_ms, 40,
          "how long to wait for the brain after the triggering server message, ms");
ABSL_FLAG(int, see_wait_ms, 30,
          "real-time mode: decide this long after sense_body when no see came, ms");
ABSL_FLAG(int, server_timeout_ms, 5000,
          "exit when the server has been silent this long (it went away), ms");
ABSL_FLAG(bool, hear_opponents, false,
          "keep the opponents' say messages (default: (ear (off opp)) after init; the brain "
          "does not read them)");
ABSL_FLAG(bool, use_fullstate, false, "ask the brain to use fullstate when the server sends it");
ABSL_FLAG(std::string, stats_file, "", "write a JSON summary of the proxy's stats here at exit");
ABSL_FLAG(std::string, ready_file, "",
          "write 'SIDE UNUM' here once the server answered the init (for launchers)");
ABSL_FLAG(std::string, log_level, "warning", "error, warning, info or debug");

namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "ss2d-agent --team T [--goalie] [--host H --port P] [--brain HOST:PORT]: one player "
      "proxy between rcssserver and ss2d-brain");
  absl::ParseCommandLine(argc, argv);
  // absl::Mutex (gRPC's locks) checks every lock for deadlock cycles when
  // the library was built without NDEBUG, as Debian's is: a global graph
  // update per lock, a few percent of the proxy's CPU. Off.
  absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);

  auto level = ss2d::agent::ParseLogLevel(absl::GetFlag(FLAGS_log_level));
  if (!level.ok()) {
    std::fprintf(stderr, "ss2d-agent: %s\n", std::string(level.status().message()).c_str());
    return 2;
  }
  ss2d::agent::SetLogLevel(*level);

  ss2d::agent::AgentConfig config;
  config.server.host = absl::GetFlag(FLAGS_host);
  config.server.port = absl::GetFlag(FLAGS_port);
  config.server.team = absl::GetFlag(FLAGS_team);
  config.server.goalie = absl::GetFlag(FLAGS_goalie);
  config.server.hear_opponents = absl::GetFlag(FLAGS_hear_opponents);
  config.server.reconnect_unum =
      absl::GetFlag(FLAGS_reconnect) ? absl::GetFlag(FLAGS_unum_hint) : 0;
  config.unum_hint = absl::GetFlag(FLAGS_unum_hint);
  config.brain.target = absl::GetFlag(FLAGS_brain);
  config.match_id = absl::GetFlag(FLAGS_match_id);
  config.strategy = absl::GetFlag(FLAGS_strategy);
  config.use_fullstate = absl::GetFlag(FLAGS_use_fullstate);
  config.loop.deadline_ms = absl::GetFlag(FLAGS_decision_deadline_ms);
  config.loop.see_wait_ms = absl::GetFlag(FLAGS_see_wait_ms);
  config.loop.server_silence_ms = absl::GetFlag(FLAGS_server_timeout_ms);
  config.stats_file = absl::GetFlag(FLAGS_stats_file);
  config.ready_file = absl::GetFlag(FLAGS_ready_file);
  if (absl::GetFlag(FLAGS_reconnect) && config.unum_hint <= 0) {
    std::fprintf(stderr, "ss2d-agent: --reconnect needs --unum_hint N (1..11)\n");
    return 2;
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);
  return ss2d::agent::RunAgent(config, g_stop);
}
