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
// - The live stream is driven on the caller's thread, with gRPC's
//   asynchronous API on a completion queue of the stream's own: Submit()
//   starts the write itself (one in flight; later ones wait in a small
//   bounded outbox) and Await() polls the queue up to the deadline, so a
//   decision costs no hop to another thread. Completions that arrive
//   between calls wait in the queue until the next Submit() (which first
//   handles them without blocking) or Await(). The background thread only
//   connects, opens (Hello), and closes (Goodbye) streams; while it does,
//   Submit() returns sent = false.
// Thread-safe; while one thread is in Await(), another thread's Submit()
// finds the stream busy and returns sent = false.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_
#define SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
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
  struct Stream;

  void Run();
  // One stream from open to break. Returns true when the stream was live
  // (the Hello was written).
  bool RunStream(const std::shared_ptr<grpc::Channel>& channel);
  // Ends `stream` (Goodbye first when `say_goodbye`) and waits for every
  // operation it has in flight.
  void CloseStream(Stream& stream, bool say_goodbye);
  // Handles one completion of `stream`'s queue.
  void Handle(Stream& stream, void* tag, bool ok);
  // Handles the completions already queued, without blocking.
  void Drain(Stream& stream);
  // Marks `stream` broken; the background thread then closes it.
  void MarkBroken(Stream& stream);
  // Sleeps up to `ms`, returns early (true) when shutting down.
  bool SleepOrStop(int ms);

  const BrainClientOptions options_;

  // Whoever holds stream_mu_ drives stream_ (its calls and its completion
  // queue): Submit()/Await() on the caller's thread while it is live, the
  // background thread while it opens or closes it. Locked before mu_.
  std::timed_mutex stream_mu_;
  std::unique_ptr<Stream> stream_;

  mutable std::mutex mu_;
  // State changes (Run's waits): Hello known, stream broken, stopping.
  std::condition_variable cv_;
  bool stopping_ = false;
  std::string goodbye_reason_;
  std::optional<brain::v1::Hello> hello_;
  bool live_ = false;
  uint64_t stream_id_ = 0;
  uint64_t next_sequence_ = 1;
  BrainCounters counters_;

  std::thread thread_;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_BRAIN_CLIENT_H_
