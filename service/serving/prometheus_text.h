// RenderPrometheus: the brain's metrics in the Prometheus text exposition
// format (version 0.0.4), for GET /metrics.
//
// Families (labels match, team, strategy on the per-series ones):
//   ss2d_decision_stage_seconds  histogram, one per stage (label stage)
//   ss2d_decision_nodes          histogram of DecisionStats::nodes_expanded
//   ss2d_decision_depth          histogram of DecisionStats::depth_reached
//   ss2d_decisions_total         counter, decisions answered and sent
//   ss2d_series_stream_errors_total  counter, streams ended with an error
//   ss2d_stream_errors_total     counter by code (all streams)
//   ss2d_sessions, ss2d_open_streams, ss2d_uptime_seconds  gauges
// Pure function; thread-safe.
#ifndef SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_
#define SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_

#include <cstdint>
#include <string>

#include "service/serving/metrics.h"

namespace ss2d::serving {

// Brain-wide values that are not in the MetricsRegistry.
struct BrainGauges {
  uint64_t sessions = 0;
  int64_t open_streams = 0;
};

std::string RenderPrometheus(const MetricsRegistry::Snapshot& snapshot, const BrainGauges& gauges);

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_
