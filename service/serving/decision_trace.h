// DecisionTraceWriter: the optional per-decision trace (--decision_trace),
// one JSON object per line:
//   {"t":1765598400.123456,"session":"s1","match":"m","team":"A","unum":7,
//    "strategy":"chain","cycle":12,"seq":13,"validate_us":3,"queued_us":5,
//    ...,"total_us":812,"nodes":120,"depth":3,"search_us":650}
// t is the wall-clock time the request was read (Unix seconds); the stage
// fields are those of metrics.h (<stage>_us), then nodes, depth and the
// on-ball search's wall time (search_us, part of decide_us).
//
// Write() only appends the line to a buffer (never file I/O on the caller's
// thread, which may be gRPC's); a writer thread flushes the buffer to the
// file. At most `max_pending_lines` wait; more are dropped and counted.
// Close() (and the destructor) writes what is pending and closes the file.
// Thread-safe.
#ifndef SS2D_SERVICE_SERVING_DECISION_TRACE_H_
#define SS2D_SERVICE_SERVING_DECISION_TRACE_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "service/serving/metrics.h"

namespace ss2d::serving {

// What a trace line says beside the measurements.
struct TraceRecord {
  absl::Time received;
  std::string session_id;
  std::string match_id;
  std::string team;
  int unum = 0;
  std::string strategy;
  int cycle = 0;
  uint64_t sequence = 0;
  DecisionProfile profile;
};

// The JSON line (with its '\n') for `record`.
std::string TraceLine(const TraceRecord& record);

class DecisionTraceWriter {
 public:
  struct Options {
    // Lines buffered before new ones are dropped.
    size_t max_pending_lines = 100'000;
    // The writer thread flushes at least this often.
    absl::Duration flush_period = absl::Milliseconds(200);
  };

  // Opens (truncates) `path`.
  static absl::StatusOr<std::unique_ptr<DecisionTraceWriter>> Open(const std::string& path,
                                                                   Options options);
  ~DecisionTraceWriter();

  DecisionTraceWriter(const DecisionTraceWriter&) = delete;
  DecisionTraceWriter& operator=(const DecisionTraceWriter&) = delete;

  void Write(const TraceRecord& record) ABSL_LOCKS_EXCLUDED(mu_);
  // Flushes and closes; later writes are dropped. Idempotent.
  void Close() ABSL_LOCKS_EXCLUDED(mu_);
  uint64_t dropped() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  DecisionTraceWriter(std::FILE* file, Options options);
  void Loop() ABSL_LOCKS_EXCLUDED(mu_);

  const Options options_;
  std::FILE* file_;  // only the writer thread (then Close) touches it
  std::thread thread_;

  mutable absl::Mutex mu_;
  std::vector<std::string> pending_ ABSL_GUARDED_BY(mu_);
  bool closing_ ABSL_GUARDED_BY(mu_) = false;
  bool closed_ ABSL_GUARDED_BY(mu_) = false;
  uint64_t dropped_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_DECISION_TRACE_H_
