// Histogram buckets and percentiles, series bookkeeping, the Prometheus
// text, the trace line format and the admin token check, as plain units.
#include "service/serving/metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "service/serving/admin_service.h"
#include "service/serving/decision_trace.h"
#include "service/serving/prometheus_text.h"

namespace ss2d::serving {
namespace {

using ::testing::HasSubstr;

TEST(HistogramTest, BucketsAreOneTwoFiveSteps) {
  const auto& bounds = BucketUpperBounds();
  EXPECT_EQ(bounds[0], 1);
  EXPECT_EQ(bounds[1], 2);
  EXPECT_EQ(bounds[2], 5);
  EXPECT_EQ(bounds[3], 10);
  EXPECT_EQ(bounds[kFiniteBuckets - 1], 1e6);
  EXPECT_EQ(BucketOf(0), 0);
  EXPECT_EQ(BucketOf(1), 0);
  EXPECT_EQ(BucketOf(2), 1);
  EXPECT_EQ(BucketOf(3), 2);
  EXPECT_EQ(BucketOf(1000), 9);
  EXPECT_EQ(BucketOf(1001), 10);
  EXPECT_EQ(BucketOf(2'000'000), kFiniteBuckets);
}

TEST(HistogramTest, PercentilesInterpolateWithinBuckets) {
  Histogram h;
  EXPECT_EQ(h.Snapshot().Percentile(0.5), 0);
  for (int i = 0; i < 100; ++i) h.Record(150);  // (100, 200]
  const HistogramSnapshot s = h.Snapshot();
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.sum, 15000);
  EXPECT_EQ(s.max, 150);
  EXPECT_DOUBLE_EQ(s.Mean(), 150);
  // Within (100, min(200, max = 150)].
  EXPECT_DOUBLE_EQ(s.Percentile(0.5), 125);
  EXPECT_DOUBLE_EQ(s.Percentile(1.0), 150);

  Histogram mixed;
  for (int i = 0; i < 99; ++i) mixed.Record(10);
  mixed.Record(5'000'000);  // beyond the last finite bucket
  const HistogramSnapshot m = mixed.Snapshot();
  EXPECT_LE(m.Percentile(0.5), 10);
  EXPECT_EQ(m.Percentile(1.0), 5'000'000);
  HistogramSnapshot merged = s;
  merged.Merge(m);
  EXPECT_EQ(merged.count, 200u);
  EXPECT_EQ(merged.max, 5'000'000);
}

TEST(MetricsRegistryTest, SeriesAreSharedAndUnheldOnesEvicted) {
  MetricsRegistry::Options options;
  options.max_series = 4;
  MetricsRegistry registry(options);
  std::shared_ptr<StageHistograms> held = registry.Series({"m", "A", "chain"});
  EXPECT_EQ(registry.Series({"m", "A", "chain"}), held);
  for (int i = 0; i < 10; ++i) registry.Series({"m", std::to_string(i), "x"});
  const MetricsRegistry::Snapshot snapshot = registry.Take();
  EXPECT_LE(snapshot.series.size(), 4u);
  bool found = false;
  for (const auto& [key, series] : snapshot.series) found |= key.team == "A";
  EXPECT_TRUE(found) << "a held series is never evicted";
}

TEST(PrometheusTextTest, RendersCumulativeBucketsInSeconds) {
  MetricsRegistry registry;
  DecisionProfile profile;
  profile[Stage::kDecide] = 1500;  // 1.5 ms: le 0.002
  profile[Stage::kNodes] = 7;
  registry.Series({"m", "Te\"am", "chain"})->Record(profile);
  registry.CountStreamError("CANCELLED");
  BrainGauges gauges;
  gauges.sessions = 2;
  const std::string text = RenderPrometheus(registry.Take(), gauges);
  const std::string labels = "match=\"m\",team=\"Te\\\"am\",strategy=\"chain\"";
  EXPECT_THAT(text, HasSubstr("ss2d_decision_stage_seconds_bucket{" + labels +
                              ",stage=\"decide\",le=\"0.001\"} 0\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_decision_stage_seconds_bucket{" + labels +
                              ",stage=\"decide\",le=\"0.002\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_decision_stage_seconds_bucket{" + labels +
                              ",stage=\"decide\",le=\"1\"} 1\n"));
  EXPECT_THAT(
      text, HasSubstr("ss2d_decision_stage_seconds_sum{" + labels + ",stage=\"decide\"} 0.0015\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_decision_nodes_bucket{" + labels + ",le=\"10\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_stream_errors_total{code=\"CANCELLED\"} 1\n"));
  EXPECT_THAT(text, HasSubstr("ss2d_sessions 2\n"));
}

TEST(DecisionTraceTest, LineHasEveryField) {
  TraceRecord record;
  record.received = absl::FromUnixMicros(1'765'598'400'123'456);
  record.session_id = "s1";
  record.match_id = "m";
  record.team = "A\nB";
  record.unum = 7;
  record.strategy = "chain";
  record.cycle = 12;
  record.sequence = 13;
  record.profile[Stage::kDecide] = 800;
  record.profile[Stage::kNodes] = 120;
  record.profile[Stage::kDepth] = 3;
  record.profile[Stage::kSearch] = 650;
  EXPECT_EQ(TraceLine(record),
            "{\"t\":1765598400.123456,\"session\":\"s1\",\"match\":\"m\",\"team\":\"A\\u000aB\","
            "\"unum\":7,\"strategy\":\"chain\",\"cycle\":12,\"seq\":13,\"validate_us\":0,"
            "\"queued_us\":0,\"world_update_us\":0,\"decide_us\":800,\"reply_us\":0,"
            "\"send_wait_us\":0,\"write_us\":0,\"total_us\":0,\"nodes\":120,\"depth\":3,"
            "\"search_us\":650}\n");
}

TEST(AdminTokenTest, BearerTokenMustMatch) {
  std::multimap<grpc::string_ref, grpc::string_ref> metadata;
  EXPECT_EQ(CheckAdminToken(metadata, "").code(), absl::StatusCode::kPermissionDenied);
  EXPECT_EQ(CheckAdminToken(metadata, "tok").code(), absl::StatusCode::kUnauthenticated);
  metadata.emplace("authorization", "Bearer tok");
  EXPECT_TRUE(CheckAdminToken(metadata, "tok").ok());
  EXPECT_EQ(CheckAdminToken(metadata, "to").code(), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(CheckAdminToken(metadata, "tokk").code(), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(CheckAdminToken(metadata, "").code(), absl::StatusCode::kPermissionDenied);
}

}  // namespace
}  // namespace ss2d::serving
