// Proxy statistics: the round trip of every decision (the triggering server
// message in -> the commands datagram out, on the monotonic clock) and
// counts of decisions, brain answers, fallbacks, late answers, skipped
// real-time cycles and brain reconnects. Summarized at exit as JSON (p50/p95/p99 in ms) and as one
// stderr line. Not thread-safe: the UDP loop owns it.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_STATS_H_
#define SS2D_CLIENT_AGENT_RUNTIME_STATS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::agent {

// Milliseconds on a monotonic clock (std::chrono::steady_clock).
double MonotonicMs();

// Counters that the brain client keeps on its own threads, copied in at exit.
struct BrainCounters {
  int64_t streams_opened = 0;  // sessions started (first one + resumes)
  int64_t reconnects = 0;      // streams opened after the first one
  int64_t resumed_acks = 0;    // HelloAcks that said resumed = true
  int64_t late_dropped = 0;    // decisions that came after their deadline
};

class Stats {
 public:
  // One decision point handled. `from_brain` = the brain's Decision was sent;
  // otherwise the fallback's. `after_reconnect` = the brain stream that
  // answered (if any) was not the first one.
  void RecordDecision(double round_trip_ms, bool from_brain, bool after_reconnect,
                      brain::v1::DecisionTrigger trigger);
  // Real-time mode: a sense_body came before the previous cycle was decided
  // (its see-wait had not run out), so that cycle got no commands.
  void RecordSkippedCycle() { ++skipped_cycles_; }
  // Real-time mode: a decision finished after the next cycle began and was
  // not sent.
  void RecordStaleDecision() { ++stale_decisions_; }
  void SetBrainCounters(const BrainCounters& counters) { brain_ = counters; }

  int64_t decisions() const { return decisions_; }
  int64_t fallbacks() const { return fallbacks_; }
  int64_t brain_decisions() const { return decisions_ - fallbacks_; }

  // Percentile q in [0, 1] of the round trips (nearest rank), 0 when empty.
  double Percentile(double q) const;
  std::string SummaryJson() const;
  std::string SummaryLine() const;
  absl::Status WriteJson(const std::string& path) const;

 private:
  std::vector<double> round_trips_ms_;
  int64_t decisions_ = 0;
  int64_t fallbacks_ = 0;
  int64_t brain_after_reconnect_ = 0;
  int64_t by_think_ = 0;
  int64_t by_see_ = 0;
  int64_t by_sense_body_timeout_ = 0;
  int64_t skipped_cycles_ = 0;
  int64_t stale_decisions_ = 0;
  double max_ms_ = 0;
  BrainCounters brain_;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_STATS_H_
