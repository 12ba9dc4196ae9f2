// BrainService: the PlayerSession gRPC service (callback API), one
// ServerBidiReactor per player stream.
//
// Per stream: the reactor validates each message as it is read
// (StreamValidator), queues it (read-ahead of at most
// `max_queued_messages`, then gRPC flow control pushes back), and runs the
// messages one at a time, in order, on our Executor: Hello -> the registry's
// session (HelloAck), DecisionRequest -> Session::Decide (Decision),
// Goodbye -> the session is forgotten and the stream ends OK. So there is
// at most one decision in flight per stream, and no gRPC thread ever runs a
// world model or strategy or waits for one.
//
// A message that fails validation ends only its stream, with
// INVALID_ARGUMENT and the reason; other failures carry their own code
// (RESOURCE_EXHAUSTED when the registry is full, ABORTED when a newer stream
// took the session over). A stream that closes leaves its session in the
// registry, so a reconnecting proxy resumes it.
//
// Profiling: every decision's stages (metrics.h) are measured from the read
// of its request to the end of the write of its answer, then recorded into
// its session's histograms and its series' (match_id, team, strategy), and
// written to the decision trace when there is one. Streams that end with an
// error are counted by code.
//
// Ownership: the registry, the executor, the metrics and the trace are not
// owned and must outlive the service and every stream it started (shut the
// grpc::Server down, then destroy the executor, then the service). Thread-safe.
#ifndef SS2D_SERVICE_SERVING_BRAIN_SERVICE_H_
#define SS2D_SERVICE_SERVING_BRAIN_SERVICE_H_

#include <atomic>
#include <cstdint>

#include "absl/status/status.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/decision_trace.h"
#include "service/serving/executor.h"
#include "service/serving/metrics.h"
#include "service/serving/request_validator.h"
#include "service/serving/session.h"
#include "service/serving/session_registry.h"
// The generated service hides the sync Play overload (-Woverloaded-virtual).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverloaded-virtual"
#include "ss2d/brain/v1/session.grpc.pb.h"
#pragma GCC diagnostic pop

namespace ss2d::serving {

// absl::Status -> grpc::Status (same codes), at the service edge only.
grpc::Status ToGrpcStatus(const absl::Status& status);

class BrainService final : public brain::v1::PlayerSession::CallbackService {
 public:
  struct Options {
    ValidationLimits limits;
    // Strategy deadline: min(request.deadline_ms, timing.max_budget) - margin.
    DecisionTimingOptions timing;
    // Validated messages a stream may read ahead of the one being handled.
    int max_queued_messages = 4;
    // Streams open at once (with or without a session); more are refused
    // with RESOURCE_EXHAUSTED.
    int64_t max_open_streams = 4096;
    // One stderr line per stream that ends with an error (peer, session,
    // code, reason).
    bool log_stream_errors = true;
    // Run each decision on the gRPC callback thread that read its request
    // instead of handing it to the Executor: one thread wake-up fewer per
    // decision (lower latency on a loaded machine), at the cost of
    // occupying a gRPC thread for the decision's duration.
    bool inline_decisions = false;
  };

  // `metrics` may be null (then decisions are not profiled), and so may
  // `trace` (no decision trace).
  BrainService(Options options, SessionRegistry* registry, Executor* executor,
               MetricsRegistry* metrics = nullptr, DecisionTraceWriter* trace = nullptr);

  grpc::ServerBidiReactor<brain::v1::AgentMessage, brain::v1::BrainMessage>* Play(
      grpc::CallbackServerContext* context) override;

  // Streams whose reactor still exists.
  int64_t open_streams() const { return open_streams_.load(); }
  // Decisions answered / streams ended by a bad message, since start.
  int64_t decisions_answered() const { return decisions_answered_.load(); }
  int64_t streams_rejected() const { return streams_rejected_.load(); }

 private:
  class Stream;

  const Options options_;
  SessionRegistry* const registry_;
  Executor* const executor_;
  MetricsRegistry* const metrics_;
  DecisionTraceWriter* const trace_;
  std::atomic<int64_t> open_streams_{0};
  std::atomic<int64_t> decisions_answered_{0};
  std::atomic<int64_t> streams_rejected_{0};
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_BRAIN_SERVICE_H_
