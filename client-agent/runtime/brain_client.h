// BrainClient: the player's gRPC stream (PlayerSession.Play) to the brain.
//
// Contract:
// - The constructor starts one background thread; nothing here ever blocks
//   the caller for longer than the deadline it passes.
// - Once SetHello() gave the Hello (with InitParams), the thread connects,
//   opens the stream and sends the Hello; when the stream breaks (brain
//   killed, restarted, refused a request) it reconnects with exponential
//   backoff and resumes the session by sending the Hello again, with every
//   change_player_type seen so far (AddChange) in init.changes.
// - Submit() queues one DecisionRequest on the live stream, numbering it
//   (sequence = 1, 2, ... within each stream). When no stream is live it
//   queues nothing and returns a ticket with sent = false: the caller uses
//   its fallback at once.
// - Await() waits until the Decision for that ticket arrives, the stream
//   breaks, or the deadline passes. Decisions for other (older) sequences
//   are dropped and counted as late.
// Thread-safe.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_
#define SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "client-agent/runtime/stats.h"
#include "ss2d/brain/v1/session.grpc.pb.h"

namespace ss2d::agent {

struct BrainClientOptions {
  std::string target = "127.0.0.1:50051";
  int min_backoff_ms = 100;
  int max_backoff_ms = 1000;
};

class BrainClient {
 public:
  using Clock = std::chrono::steady_clock;

  struct Ticket {
    bool sent = false;
    uint64_t stream = 0;  // which stream (1 = the first one)
    uint64_t sequence = 0;
  };

  explicit BrainClient(BrainClientOptions options);
  // Says Goodbye on a live stream and stops the thread (bounded wait).
  ~BrainClient();
  BrainClient(const BrainClient&) = delete;
  BrainClient& operator=(const BrainClient&) = delete;

  void SetHello(const brain::v1::Hello& hello);
  void AddChange(const brain::v1::ChangePlayerType& change);

  Ticket Submit(brain::v1::DecisionRequest request);
  std::optional<brain::v1::Decision> Await(const Ticket& ticket, Clock::time_point deadline);

  bool live() const;
  BrainCounters counters() const;
  // Stops the background thread; `reason` goes into the Goodbye.
  void Shutdown(const std::string& reason);

 private:
  void Run();
  // One stream from open to break. Returns true when the stream was live
  // (the Hello was written).
  bool RunStream(const std::shared_ptr<grpc::Channel>& channel);
  // Sleeps up to `ms`, returns early (true) when shutting down.
  bool SleepOrStop(int ms);
  void NotifyAll() {
    cv_.notify_all();
    decision_cv_.notify_all();
  }

  const BrainClientOptions options_;

  mutable std::mutex mu_;
  // cv_: state changes and the outbox (the writer, Run's waits);
  // decision_cv_: a decision arrived (Await). Apart so that an answer wakes
  // only the thread waiting for it. State changes notify both (NotifyAll).
  std::condition_variable cv_;
  std::condition_variable decision_cv_;
  bool stopping_ = false;
  std::string goodbye_reason_;
  std::optional<brain::v1::Hello> hello_;
  bool live_ = false;
  uint64_t stream_id_ = 0;
  uint64_t next_sequence_ = 1;
  std::deque<brain::v1::AgentMessage> outbox_;
  std::deque<std::pair<uint64_t, brain::v1::Decision>> inbox_;  // (stream, decision)
  BrainCounters counters_;

  std::thread thread_;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_
