// Decision metrics: fixed log-scale histograms of each decision stage, per
// session, per series (match_id, team, strategy), and the brain's counters.
//
// Recording is lock-free: a Histogram is an array of atomic counters, and a
// stream holds shared_ptrs to the StageHistograms it records into (its
// session's, its series'), found once per Hello in MetricsRegistry (the
// registry's mutex is taken only then, and when a snapshot is taken).
//
// Ownership: MetricsRegistry owns the series; a StageHistograms lives as long
// as anyone holds it. Thread-safe throughout.
#ifndef SS2D_SERVICE_SERVING_METRICS_H_
#define SS2D_SERVICE_SERVING_METRICS_H_

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/container/flat_hash_map.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"

namespace ss2d::serving {

// The stages of one decision, in order, plus the whole of it. Latencies in
// microseconds; kNodes and kDepth are the strategy's counts.
enum class Stage : int {
  kValidate = 0,  // request read -> checked (gRPC thread)
  kQueued,        // checked -> the session's turn on a decision worker
  kWorldUpdate,   // previous_sent and the new messages applied
  kDecide,        // the strategy (search and skills)
  kReply,         // commands -> wire form
  kSendWait,      // reply built -> its write started (earlier writes ahead)
  kWrite,         // write started -> gRPC done with it
  kTotal,         // request read -> write done
  kNodes,         // DecisionStats::nodes_expanded
  kDepth,         // DecisionStats::depth_reached
  kSearch,        // DecisionStats::search_us (inside kDecide)
};
inline constexpr int kStageCount = 11;
inline constexpr int kLatencyStageCount = 8;  // kValidate..kTotal
absl::string_view StageName(Stage stage);
inline Stage StageAt(int index) { return static_cast<Stage>(index); }

// Upper bounds of the buckets: 1-2-5 steps from 1 to 1e6 (microseconds for
// latencies: 1 us .. 1 s), then +Inf.
inline constexpr int kFiniteBuckets = 19;
inline constexpr int kBuckets = kFiniteBuckets + 1;
const std::array<double, kFiniteBuckets>& BucketUpperBounds();
// The bucket of `value` (values <= 0 go to the first).
int BucketOf(int64_t value);

// A copy of one histogram at one moment.
struct HistogramSnapshot {
  std::array<uint64_t, kBuckets> buckets{};  // not cumulative
  uint64_t count = 0;
  int64_t sum = 0;
  int64_t max = 0;

  void Merge(const HistogramSnapshot& other);
  double Mean() const;
  // Estimated q-quantile, q in [0, 1]: linear within the bucket holding the
  // rank; the +Inf bucket answers `max`. 0 when empty.
  double Percentile(double q) const;
};

class Histogram {
 public:
  Histogram() = default;
  Histogram(const Histogram&) = delete;
  Histogram& operator=(const Histogram&) = delete;

  void Record(int64_t value);
  HistogramSnapshot Snapshot() const;

 private:
  std::array<std::atomic<uint64_t>, kBuckets> buckets_{};
  std::atomic<uint64_t> count_{0};
  std::atomic<int64_t> sum_{0};
  std::atomic<int64_t> max_{0};
};

// One decision's measurements.
struct DecisionProfile {
  std::array<int64_t, kStageCount> values{};  // indexed by Stage
  int64_t& operator[](Stage stage) { return values[static_cast<int>(stage)]; }
  int64_t operator[](Stage stage) const { return values[static_cast<int>(stage)]; }
};

// Every stage's histogram, and the decision and error counts, of one series.
class StageHistograms {
 public:
  struct Snapshot {
    std::array<HistogramSnapshot, kStageCount> stages;
    uint64_t decisions = 0;
    uint64_t errors = 0;
    void Merge(const Snapshot& other);
  };

  StageHistograms() = default;
  StageHistograms(const StageHistograms&) = delete;
  StageHistograms& operator=(const StageHistograms&) = delete;

  void Record(const DecisionProfile& profile);
  void CountError() { errors_.fetch_add(1, std::memory_order_relaxed); }
  Snapshot Take() const;

 private:
  std::array<Histogram, kStageCount> stages_;
  std::atomic<uint64_t> decisions_{0};
  std::atomic<uint64_t> errors_{0};
};

// The labels of a series: a team of a match, with the strategy it plays.
struct SeriesKey {
  std::string match_id;
  std::string team;
  std::string strategy;

  friend bool operator==(const SeriesKey& a, const SeriesKey& b) {
    return a.match_id == b.match_id && a.team == b.team && a.strategy == b.strategy;
  }
  friend bool operator<(const SeriesKey& a, const SeriesKey& b) {
    return std::tie(a.match_id, a.team, a.strategy) < std::tie(b.match_id, b.team, b.strategy);
  }
  template <typename H>
  friend H AbslHashValue(H h, const SeriesKey& key) {
    return H::combine(std::move(h), key.match_id, key.team, key.strategy);
  }
};

class MetricsRegistry {
 public:
  struct Options {
    // Series kept at once. Beyond that, a new series first evicts series
    // that no stream holds any more (oldest first); if all are held, it is
    // still created.
    size_t max_series = 512;
  };

  struct Snapshot {
    absl::Duration uptime;
    // Sorted by key.
    std::vector<std::pair<SeriesKey, StageHistograms::Snapshot>> series;
    std::map<std::string, uint64_t> errors_by_code;
    uint64_t errors = 0;
  };

  explicit MetricsRegistry(Options options);
  MetricsRegistry() : MetricsRegistry(Options{}) {}
  MetricsRegistry(const MetricsRegistry&) = delete;
  MetricsRegistry& operator=(const MetricsRegistry&) = delete;

  // The series for `key`, created on first use.
  std::shared_ptr<StageHistograms> Series(const SeriesKey& key) ABSL_LOCKS_EXCLUDED(mu_);
  // A stream ended with a non-OK status of code `code` (an absl code name).
  void CountStreamError(absl::string_view code) ABSL_LOCKS_EXCLUDED(mu_);

  Snapshot Take() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  struct Entry {
    std::shared_ptr<StageHistograms> histograms;
    uint64_t created = 0;  // creation order, for eviction
  };
  void EvictUnheldLocked() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const Options options_;
  const absl::Time started_ = absl::Now();

  mutable absl::Mutex mu_;
  absl::flat_hash_map<SeriesKey, Entry> series_ ABSL_GUARDED_BY(mu_);
  uint64_t next_created_ ABSL_GUARDED_BY(mu_) = 0;
  std::map<std::string, uint64_t> errors_by_code_ ABSL_GUARDED_BY(mu_);
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_METRICS_H_
