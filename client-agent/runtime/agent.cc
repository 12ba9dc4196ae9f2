#include "client-agent/runtime/agent.h"

#include <cstdio>
#include <fstream>
#include <memory>

#include "absl/strings/str_cat.h"
#include "client-agent/runtime/fallback_policy.h"
#include "client-agent/runtime/log.h"
#include "client-agent/runtime/stats.h"

namespace ss2d::agent {

int RunAgent(const AgentConfig& config, const std::atomic<bool>& stop) {
  SetLogTag(absl::StrCat("[", config.server.team, "]"));
  // Start connecting to the brain while the server handshake runs; the
  // stream opens once the Hello is known.
  auto brain = std::make_unique<BrainClient>(config.brain);

  ServerConnection server(config.server);
  if (absl::Status connected = server.Connect(); !connected.ok()) {
    brain->Shutdown("no server");
    if (absl::IsUnavailable(connected)) {
      std::fprintf(stderr, "ss2d-agent: %s\n", std::string(connected.message()).c_str());
      return 1;
    }
    std::fprintf(stderr, "ss2d-agent: %s\n", std::string(connected.message()).c_str());
    return 2;
  }
  const brain::v1::InitParams& init = server.init_params();
  SetLogTag(absl::StrCat("[", config.server.team, " ", init.init().unum(), "]"));
  if (!config.ready_file.empty()) {
    const std::string tmp = config.ready_file + ".tmp";
    std::ofstream(tmp) << (init.init().side() == brain::v1::SIDE_RIGHT ? "r" : "l") << " "
                       << init.init().unum() << "\n";
    if (std::rename(tmp.c_str(), config.ready_file.c_str()) != 0) {
      Log(LogLevel::kWarning, absl::StrCat("cannot write ", config.ready_file));
    }
  }

  brain::v1::Hello hello;
  hello.set_match_id(config.match_id);
  hello.set_team_name(config.server.team);
  hello.set_side(init.init().side());
  hello.set_unum(init.init().unum());
  hello.set_goalie(config.server.goalie);
  hello.set_protocol_version(config.server.version);
  *hello.mutable_init() = init;
  hello.set_strategy(config.strategy);
  hello.set_use_fullstate(config.use_fullstate);
  brain->SetHello(hello);

  FallbackPolicy fallback;
  fallback.SetInit(init.init());
  Stats stats;
  DecisionLoop loop(server, *brain, fallback, stats, config.loop);
  const absl::Status ended = loop.Run(stop);
  int code = 0;
  if (!ended.ok()) {
    Log(LogLevel::kWarning, std::string(ended.message()));
    code = absl::IsUnavailable(ended) ? 3 : 2;
  }
  server.Bye();
  brain->Shutdown(ended.ok() ? "end of match" : std::string(ended.message()));
  stats.SetBrainCounters(brain->counters());
  if (!config.stats_file.empty()) {
    if (absl::Status written = stats.WriteJson(config.stats_file); !written.ok()) {
      Log(LogLevel::kError, std::string(written.message()));
    }
  }
  std::fprintf(stderr, "ss2d-agent[%s %d]: %s\n", config.server.team.c_str(), init.init().unum(),
               stats.SummaryLine().c_str());
  return code;
}

}  // namespace ss2d::agent
