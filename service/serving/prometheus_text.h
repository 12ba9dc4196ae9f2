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
// Per team state (labels match, team; team_state.h):
//   ss2d_team_sessions           gauge, sessions of the team alive
//   ss2d_team_decisions_total    counter, decisions of the team's sessions
//   ss2d_team_cycles_total       counter, distinct cycles they fell in
//   ss2d_team_decisions_per_cycle  histogram over finished cycles
//   ss2d_team_marking_total      counter by result: computed, reused,
//                                waited (a subset of reused), published
// Pure function; thread-safe.
#ifndef SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_
#define SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/serving/metrics.h"
#include "service/serving/team_state.h"

namespace ss2d::serving {

// Brain-wide values that are not in the MetricsRegistry.
struct BrainGauges {
  uint64_t sessions = 0;
  int64_t open_streams = 0;
  // SessionRegistry::TeamSnapshots.
  std::vector<TeamState::Snapshot> teams;
};

std::string RenderPrometheus(const MetricsRegistry::Snapshot& snapshot, const BrainGauges& gauges);

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_PROMETHEUS_TEXT_H_
