// RunAgent: one player's whole life: connect to rcssserver, open the brain
// session in the background, run the decision loop, then say bye, write the
// stats and print their summary line. Returns the process exit code (see
// main.cc). `stop` is polled (set from signal handlers).
#ifndef SS2D_CLIENT_AGENT_RUNTIME_AGENT_H_
#define SS2D_CLIENT_AGENT_RUNTIME_AGENT_H_

#include <atomic>
#include <string>

#include "client-agent/runtime/brain_client.h"
#include "client-agent/runtime/decision_loop.h"
#include "client-agent/runtime/server_connection.h"

namespace ss2d::agent {

struct AgentConfig {
  ServerOptions server;
  BrainClientOptions brain;
  LoopOptions loop;
  int unum_hint = 0;
  std::string match_id;
  std::string strategy;
  bool use_fullstate = false;
  std::string stats_file;
  // Written ("l 3\n") once the server answered the init.
  std::string ready_file;
};

int RunAgent(const AgentConfig& config, const std::atomic<bool>& stop);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_AGENT_H_
