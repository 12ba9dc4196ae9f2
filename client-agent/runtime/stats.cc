#include "client-agent/runtime/stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "absl/strings/str_format.h"

namespace ss2d::agent {

double MonotonicMs() {
  using std::chrono::duration;
  using std::chrono::steady_clock;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

void Stats::RecordDecision(double round_trip_ms, bool from_brain, bool after_reconnect,
                           brain::v1::DecisionTrigger trigger) {
  ++decisions_;
  if (!from_brain) ++fallbacks_;
  if (from_brain && after_reconnect) ++brain_after_reconnect_;
  switch (trigger) {
    case brain::v1::DECISION_TRIGGER_THINK:
      ++by_think_;
      break;
    case brain::v1::DECISION_TRIGGER_SEE:
      ++by_see_;
      break;
    case brain::v1::DECISION_TRIGGER_SENSE_BODY_TIMEOUT:
      ++by_sense_body_timeout_;
      break;
    default:
      break;
  }
  round_trips_ms_.push_back(round_trip_ms);
  max_ms_ = std::max(max_ms_, round_trip_ms);
}

double Stats::Percentile(double q) const {
  if (round_trips_ms_.empty()) return 0;
  std::vector<double> sorted = round_trips_ms_;
  std::sort(sorted.begin(), sorted.end());
  const double rank = std::ceil(q * static_cast<double>(sorted.size()));
  size_t index = rank < 1 ? 0 : static_cast<size_t>(rank) - 1;
  index = std::min(index, sorted.size() - 1);
  return sorted[index];
}

std::string Stats::SummaryJson() const {
  return absl::StrFormat(
      "{\n"
      "  \"decisions\": %d,\n"
      "  \"brain_decisions\": %d,\n"
      "  \"fallbacks\": %d,\n"
      "  \"brain_decisions_after_reconnect\": %d,\n"
      "  \"triggers\": {\"think\": %d, \"see\": %d, \"sense_body_timeout\": %d},\n"
      "  \"skipped_cycles\": %d,\n"
      "  \"stale_decisions_dropped\": %d,\n"
      "  \"brain_streams_opened\": %d,\n"
      "  \"reconnects\": %d,\n"
      "  \"resumed_acks\": %d,\n"
      "  \"late_decisions_dropped\": %d,\n"
      "  \"round_trip_ms\": {\"p50\": %.3f, \"p95\": %.3f, \"p99\": %.3f, \"max\": %.3f}\n"
      "}\n",
      decisions_, brain_decisions(), fallbacks_, brain_after_reconnect_, by_think_, by_see_,
      by_sense_body_timeout_, skipped_cycles_, stale_decisions_, brain_.streams_opened,
      brain_.reconnects, brain_.resumed_acks, brain_.late_dropped, Percentile(0.50),
      Percentile(0.95), Percentile(0.99), max_ms_);
}

std::string Stats::SummaryLine() const {
  return absl::StrFormat(
      "decisions=%d brain=%d fallbacks=%d reconnects=%d late=%d round_trip_ms p50=%.2f "
      "p95=%.2f p99=%.2f",
      decisions_, brain_decisions(), fallbacks_, brain_.reconnects, brain_.late_dropped,
      Percentile(0.50), Percentile(0.95), Percentile(0.99));
}

absl::Status Stats::WriteJson(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return absl::UnavailableError(absl::StrFormat("cannot write %s", tmp));
    out << SummaryJson();
    if (!out.good()) return absl::UnavailableError(absl::StrFormat("cannot write %s", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return absl::UnavailableError(absl::StrFormat("cannot rename %s to %s", tmp, path));
  }
  return absl::OkStatus();
}

}  // namespace ss2d::agent
