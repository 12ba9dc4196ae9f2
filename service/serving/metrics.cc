#include "service/serving/metrics.h"

#include <algorithm>
#include <utility>

namespace ss2d::serving {

absl::string_view StageName(Stage stage) {
  switch (stage) {
    case Stage::kValidate:
      return "validate";
    case Stage::kQueued:
      return "queued";
    case Stage::kWorldUpdate:
      return "world_update";
    case Stage::kDecide:
      return "decide";
    case Stage::kReply:
      return "reply";
    case Stage::kSendWait:
      return "send_wait";
    case Stage::kWrite:
      return "write";
    case Stage::kTotal:
      return "total";
    case Stage::kNodes:
      return "nodes";
    case Stage::kDepth:
      return "depth";
    case Stage::kSearch:
      return "search";
  }
  return "unknown";
}

const std::array<double, kFiniteBuckets>& BucketUpperBounds() {
  static const std::array<double, kFiniteBuckets> bounds = [] {
    std::array<double, kFiniteBuckets> b{};
    double decade = 1;
    for (int i = 0; i < kFiniteBuckets; ++i) {
      static constexpr double kSteps[] = {1, 2, 5};
      b[i] = decade * kSteps[i % 3];
      if (i % 3 == 2) decade *= 10;
    }
    return b;
  }();
  return bounds;
}

int BucketOf(int64_t value) {
  const std::array<double, kFiniteBuckets>& bounds = BucketUpperBounds();
  const double v = static_cast<double>(value);
  // Few buckets: a linear scan is as fast as a binary search.
  for (int i = 0; i < kFiniteBuckets; ++i) {
    if (v <= bounds[i]) return i;
  }
  return kFiniteBuckets;
}

void HistogramSnapshot::Merge(const HistogramSnapshot& other) {
  for (int i = 0; i < kBuckets; ++i) buckets[i] += other.buckets[i];
  count += other.count;
  sum += other.sum;
  max = std::max(max, other.max);
}

double HistogramSnapshot::Mean() const {
  return count == 0 ? 0.0 : static_cast<double>(sum) / static_cast<double>(count);
}

double HistogramSnapshot::Percentile(double q) const {
  if (count == 0) return 0;
  q = std::clamp(q, 0.0, 1.0);
  const double rank = q * static_cast<double>(count);
  const std::array<double, kFiniteBuckets>& bounds = BucketUpperBounds();
  uint64_t below = 0;
  for (int i = 0; i < kBuckets; ++i) {
    if (buckets[i] == 0) continue;
    const uint64_t through = below + buckets[i];
    if (static_cast<double>(through) >= rank) {
      if (i == kFiniteBuckets) return static_cast<double>(max);
      const double lower = i == 0 ? 0.0 : bounds[i - 1];
      const double upper = std::min(bounds[i], static_cast<double>(max));
      const double fraction = (rank - static_cast<double>(below)) / static_cast<double>(buckets[i]);
      return lower + std::max(0.0, upper - lower) * fraction;
    }
    below = through;
  }
  return static_cast<double>(max);
}

void Histogram::Record(int64_t value) {
  value = std::max<int64_t>(value, 0);
  buckets_[BucketOf(value)].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
  sum_.fetch_add(value, std::memory_order_relaxed);
  int64_t seen = max_.load(std::memory_order_relaxed);
  while (value > seen && !max_.compare_exchange_weak(seen, value, std::memory_order_relaxed)) {
  }
}

HistogramSnapshot Histogram::Snapshot() const {
  // Not one atomic moment: a concurrent Record may show in some fields only.
  // Counts are therefore recomputed from the buckets, so they agree.
  HistogramSnapshot snapshot;
  for (int i = 0; i < kBuckets; ++i) {
    snapshot.buckets[i] = buckets_[i].load(std::memory_order_relaxed);
    snapshot.count += snapshot.buckets[i];
  }
  snapshot.sum = sum_.load(std::memory_order_relaxed);
  snapshot.max = max_.load(std::memory_order_relaxed);
  return snapshot;
}

void StageHistograms::Snapshot::Merge(const Snapshot& other) {
  for (int i = 0; i < kStageCount; ++i) stages[i].Merge(other.stages[i]);
  decisions += other.decisions;
  errors += other.errors;
}

void StageHistograms::Record(const DecisionProfile& profile) {
  for (int i = 0; i < kStageCount; ++i) stages_[i].Record(profile.values[i]);
  decisions_.fetch_add(1, std::memory_order_relaxed);
}

StageHistograms::Snapshot StageHistograms::Take() const {
  Snapshot snapshot;
  for (int i = 0; i < kStageCount; ++i) snapshot.stages[i] = stages_[i].Snapshot();
  snapshot.decisions = decisions_.load(std::memory_order_relaxed);
  snapshot.errors = errors_.load(std::memory_order_relaxed);
  return snapshot;
}

MetricsRegistry::MetricsRegistry(Options options) : options_(options) {}

std::shared_ptr<StageHistograms> MetricsRegistry::Series(const SeriesKey& key) {
  absl::MutexLock lock(&mu_);
  auto it = series_.find(key);
  if (it != series_.end()) return it->second.histograms;
  if (series_.size() >= options_.max_series) EvictUnheldLocked();
  Entry& entry = series_[key];
  entry.histograms = std::make_shared<StageHistograms>();
  entry.created = next_created_++;
  return entry.histograms;
}

void MetricsRegistry::EvictUnheldLocked() {
  std::vector<std::pair<uint64_t, SeriesKey>> unheld;
  for (const auto& [key, entry] : series_) {
    if (entry.histograms.use_count() == 1) unheld.emplace_back(entry.created, key);
  }
  std::sort(unheld.begin(), unheld.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // Down to three quarters, so eviction does not run on every new series.
  const size_t target = options_.max_series * 3 / 4;
  for (const auto& [created, key] : unheld) {
    if (series_.size() <= target) break;
    series_.erase(key);
  }
}

void MetricsRegistry::CountStreamError(absl::string_view code) {
  absl::MutexLock lock(&mu_);
  ++errors_by_code_[std::string(code)];
}

MetricsRegistry::Snapshot MetricsRegistry::Take() const {
  std::vector<std::pair<SeriesKey, std::shared_ptr<StageHistograms>>> held;
  Snapshot snapshot;
  {
    absl::MutexLock lock(&mu_);
    held.reserve(series_.size());
    for (const auto& [key, entry] : series_) held.emplace_back(key, entry.histograms);
    snapshot.errors_by_code = errors_by_code_;
  }
  snapshot.uptime = absl::Now() - started_;
  std::sort(held.begin(), held.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  snapshot.series.reserve(held.size());
  for (const auto& [key, histograms] : held) snapshot.series.emplace_back(key, histograms->Take());
  for (const auto& [code, n] : snapshot.errors_by_code) snapshot.errors += n;
  return snapshot;
}

}  // namespace ss2d::serving
