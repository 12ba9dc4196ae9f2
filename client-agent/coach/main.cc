// ss2d-coach: our team's online coach. Before the kick-off it gives each
// player a heterogeneous type by its role (CoachSession,
// AssignPlayerTypes); during the match it works out the opponents' types
// (OpponentTypeAnalyzer) and tells our players (freeform say); in synch
// mode it answers every (think) with (done).
//
// The server accepts a coach only for a team with a player on the field;
// until then it answers "(error no_such_team)" and the coach asks again.
//
// Exit codes: 0 after the last think at time_over, when the server went silent after the init,
// or on SIGINT/SIGTERM; 1 when no rcssserver answered the init; 2 on bad
// flags or a refused init.
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "client-agent/coach/coach_session.h"
#include "client-agent/runtime/log.h"
#include "client-agent/runtime/udp_socket.h"

ABSL_FLAG(std::string, host, "127.0.0.1", "rcssserver host");
ABSL_FLAG(int, port, 6002, "rcssserver online-coach port (server::olcoach_port)");
ABSL_FLAG(std::string, team, "ss2d", "our team name (as the players use it)");
ABSL_FLAG(bool, substitute, true, "give our players heterogeneous types before the kick-off");
ABSL_FLAG(bool, tell_opponent_types, true,
          "analyse the opponents' types from see_global and tell our players (freeform say)");
ABSL_FLAG(std::string, type_priority, "2,3,10,9,11,6,4,5,7,8",
          "field players' unums in the order they pick the fastest type left");
ABSL_FLAG(
    int, init_timeout_ms, 10000,
    "give up when the server has not accepted the init within this (it waits for a player), ms");
ABSL_FLAG(bool, late_subs, true,
          "late in the match, outside play_on, replace the players who have spent the most "
          "stamina this half by fresh ones (up to subs_max)");
ABSL_FLAG(int, late_sub_min_time, 4500, "the first cycle of a late substitution");
ABSL_FLAG(double, late_sub_spent_share, 0.75,
          "a late substitution once the player's estimated spend this half is this share of "
          "stamina_capacity + stamina_max");
ABSL_FLAG(int, server_timeout_ms, 5000, "exit when the server has been silent this long, ms");
ABSL_FLAG(std::string, log_level, "warning", "error, warning, info or debug");

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  using namespace ss2d::agent;
  absl::SetProgramUsageMessage("ss2d-coach --team T [--host H --port P]: our online coach");
  absl::ParseCommandLine(argc, argv);
  auto level = ParseLogLevel(absl::GetFlag(FLAGS_log_level));
  if (!level.ok()) {
    std::fprintf(stderr, "ss2d-coach: %s\n", std::string(level.status().message()).c_str());
    return 2;
  }
  SetLogLevel(*level);
  const std::string team = absl::GetFlag(FLAGS_team);
  SetLogProgram("ss2d-coach");
  SetLogTag(absl::StrCat("[", team, "]"));

  CoachOptions options;
  options.team = team;
  options.substitute = absl::GetFlag(FLAGS_substitute);
  options.tell_opponent_types = absl::GetFlag(FLAGS_tell_opponent_types);
  options.late_subs = absl::GetFlag(FLAGS_late_subs);
  options.late_sub_min_time = absl::GetFlag(FLAGS_late_sub_min_time);
  options.late_sub_spent_share = absl::GetFlag(FLAGS_late_sub_spent_share);
  options.assigner.priority.clear();
  for (absl::string_view part :
       absl::StrSplit(absl::GetFlag(FLAGS_type_priority), ',', absl::SkipEmpty())) {
    int unum = 0;
    if (!absl::SimpleAtoi(part, &unum) || unum < 1 || unum > 11) {
      std::fprintf(stderr, "ss2d-coach: --type_priority: '%s' is not a unum 1..11\n",
                   std::string(part).c_str());
      return 2;
    }
    options.assigner.priority.push_back(unum);
  }

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  auto socket = UdpSocket::Open(absl::GetFlag(FLAGS_host), absl::GetFlag(FLAGS_port));
  if (!socket.ok()) {
    std::fprintf(stderr, "ss2d-coach: %s\n", std::string(socket.status().message()).c_str());
    return 2;
  }
  CoachSession session(options);
  const std::string init = CoachSession::InitCommand(team);
  if (absl::Status s = (*socket)->Send(init); !s.ok()) {
    std::fprintf(stderr, "ss2d-coach: %s\n", std::string(s.message()).c_str());
    return 1;
  }

  const auto init_deadline =
      Clock::now() + std::chrono::milliseconds(absl::GetFlag(FLAGS_init_timeout_ms));
  const auto silence = std::chrono::milliseconds(absl::GetFlag(FLAGS_server_timeout_ms));
  auto last_heard = Clock::now();
  while (!g_stop.load() && !session.finished()) {
    auto datagram = (*socket)->Receive(100);
    if (!datagram.ok()) {
      Log(LogLevel::kError, std::string(datagram.status().message()));
      return 3;
    }
    const auto now = Clock::now();
    if (!datagram->has_value()) {
      if (!session.initialized() && now > init_deadline) {
        std::fprintf(stderr, "ss2d-coach: no rcssserver answered at %s:%d\n",
                     absl::GetFlag(FLAGS_host).c_str(), absl::GetFlag(FLAGS_port));
        return 1;
      }
      if (session.initialized() && now - last_heard > silence) {
        Log(LogLevel::kInfo, "the server went silent; exiting");
        break;
      }
      continue;
    }
    last_heard = now;
    const bool was_initialized = session.initialized();
    const std::string& text = (*datagram)->text;
    if (!was_initialized && text.rfind("(error", 0) == 0) {
      // The coach may only join a team that has a player on the field.
      if (text.find("no_such_team") != std::string::npos && now < init_deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        if (absl::Status s = (*socket)->Send(init); !s.ok())
          Log(LogLevel::kWarning, std::string(s.message()));
        continue;
      }
      std::fprintf(stderr, "ss2d-coach: the server refused the init: %s\n", text.c_str());
      return 2;
    }
    const std::vector<std::string> commands = session.OnMessage(text);
    // The init reply comes from the port the server keeps for this coach.
    if (!was_initialized && session.initialized()) (*socket)->UseSenderAsPeer((*datagram)->from);
    for (const std::string& command : commands) {
      if (absl::Status s = (*socket)->Send(command); !s.ok())
        Log(LogLevel::kWarning, std::string(s.message()));
    }
  }
  const std::array<int, 12> opponent_types = session.opponent_types();
  std::string types;
  for (int unum = 1; unum <= 11; ++unum)
    absl::StrAppend(&types, " ", unum, ":", opponent_types[static_cast<size_t>(unum)]);
  Log(LogLevel::kInfo,
      absl::StrCat("done: ", session.confirmed(), " substitutions confirmed, ", session.says(),
                   " opponent-type messages said, ", session.parse_errors(),
                   " messages skipped; opponent types:", types));
  return 0;
}
