// DecisionLoop: the proxy's single UDP loop, from the first sensation to the
// end of the match.
//
// Contract: Run() reads server messages and, at each decision point, sends
// the brain one DecisionRequest with every message since the previous one,
// waits for the Decision at most `deadline_ms` after the triggering message
// arrived, and sends either the brain's commands or the fallback's that same
// cycle, in one datagram.
// - Synch mode (server_param synch_mode): the decision point is (think); the
//   datagram ends with (done).
// - Real-time mode: the decision point is the see of the cycle, or
//   `see_wait_ms` after sense_body when no see came; one decision per cycle.
// Run() returns OK at the end of the match (referee time_up / time_over) or
// when asked to stop, and UnavailableError when the server went silent for
// `server_silence_ms` (it went away). It never blocks longer than the
// deadline while a decision is pending, nor longer than 100 ms otherwise.
// Not thread-safe.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_DECISION_LOOP_H_
#define SS2D_CLIENT_AGENT_RUNTIME_DECISION_LOOP_H_

#include <atomic>
#include <vector>

#include "absl/status/status.h"
#include "client-agent/runtime/brain_client.h"
#include "client-agent/runtime/fallback_policy.h"
#include "client-agent/runtime/server_connection.h"
#include "client-agent/runtime/stats.h"

namespace ss2d::agent {

struct LoopOptions {
  int deadline_ms = 40;
  int see_wait_ms = 30;
  int server_silence_ms = 5000;
};

class DecisionLoop {
 public:
  DecisionLoop(ServerConnection& server, BrainClient& brain, FallbackPolicy& fallback, Stats& stats,
               LoopOptions options);

  absl::Status Run(const std::atomic<bool>& stop);

 private:
  absl::Status Decide(brain::v1::DecisionTrigger trigger, double trigger_time_ms);

  ServerConnection& server_;
  BrainClient& brain_;
  FallbackPolicy& fallback_;
  Stats& stats_;
  const LoopOptions options_;

  std::vector<brain::v1::ServerMessage> pending_;
  int cycle_ = 0;
  brain::v1::PlayerCommands previous_sent_;
  bool previous_was_fallback_ = false;
  bool have_previous_ = false;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_DECISION_LOOP_H_
