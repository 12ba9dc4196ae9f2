#include "service/serving/prometheus_text.h"

#include <cstddef>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ss2d::serving {
namespace {

std::string Escaped(absl::string_view value) {
  std::string out;
  out.reserve(value.size());
  for (const char c : value) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '"') {
      out += "\\\"";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::string SeriesLabels(const SeriesKey& key) {
  return absl::StrCat("match=\"", Escaped(key.match_id), "\",team=\"", Escaped(key.team),
                      "\",strategy=\"", Escaped(key.strategy), "\"");
}

std::string TeamLabels(const TeamKey& key) {
  return absl::StrCat("match=\"", Escaped(key.match_id), "\",team=\"", Escaped(key.team_name),
                      "\"");
}

// The decisions-per-cycle distribution as a histogram: buckets le 1..11,
// 22 (one and two teams' worth of players per cycle), +Inf.
void AppendTeamDecisionsPerCycle(std::string* out, const TeamState::Snapshot& team) {
  const std::string labels = TeamLabels(team.key);
  uint64_t count = 0;
  uint64_t sum = 0;
  for (size_t n = 0; n < team.cycles_by_decisions.size(); ++n) {
    count += team.cycles_by_decisions[n];
    sum += n * team.cycles_by_decisions[n];
  }
  static constexpr size_t kUpperBounds[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 22};
  for (const size_t le : kUpperBounds) {
    uint64_t cumulative = 0;
    for (size_t n = 0; n <= le && n < team.cycles_by_decisions.size(); ++n) {
      cumulative += team.cycles_by_decisions[n];
    }
    absl::StrAppend(out, "ss2d_team_decisions_per_cycle_bucket{", labels, ",le=\"", le, "\"} ",
                    cumulative, "\n");
  }
  absl::StrAppend(out, "ss2d_team_decisions_per_cycle_bucket{", labels, ",le=\"+Inf\"} ", count,
                  "\n");
  absl::StrAppend(out, "ss2d_team_decisions_per_cycle_sum{", labels, "} ", sum, "\n");
  absl::StrAppend(out, "ss2d_team_decisions_per_cycle_count{", labels, "} ", count, "\n");
}

void AppendTeams(std::string* out, const std::vector<TeamState::Snapshot>& teams) {
  absl::StrAppend(out,
                  "# HELP ss2d_team_sessions Sessions of a team alive.\n"
                  "# TYPE ss2d_team_sessions gauge\n");
  for (const TeamState::Snapshot& team : teams) {
    absl::StrAppend(out, "ss2d_team_sessions{", TeamLabels(team.key), "} ", team.sessions, "\n");
  }
  absl::StrAppend(out,
                  "# HELP ss2d_team_decisions_total Decisions of a team's sessions.\n"
                  "# TYPE ss2d_team_decisions_total counter\n");
  for (const TeamState::Snapshot& team : teams) {
    absl::StrAppend(out, "ss2d_team_decisions_total{", TeamLabels(team.key), "} ", team.decisions,
                    "\n");
  }
  absl::StrAppend(out,
                  "# HELP ss2d_team_cycles_total Distinct cycles a team's decisions fell in.\n"
                  "# TYPE ss2d_team_cycles_total counter\n");
  for (const TeamState::Snapshot& team : teams) {
    absl::StrAppend(out, "ss2d_team_cycles_total{", TeamLabels(team.key), "} ", team.cycles, "\n");
  }
  absl::StrAppend(out,
                  "# HELP ss2d_team_decisions_per_cycle Decisions of a team in each finished "
                  "cycle.\n"
                  "# TYPE ss2d_team_decisions_per_cycle histogram\n");
  for (const TeamState::Snapshot& team : teams) AppendTeamDecisionsPerCycle(out, team);
  absl::StrAppend(out,
                  "# HELP ss2d_team_marking_total Shared marking assignments by result.\n"
                  "# TYPE ss2d_team_marking_total counter\n");
  for (const TeamState::Snapshot& team : teams) {
    const std::string labels = TeamLabels(team.key);
    const std::pair<const char*, uint64_t> results[] = {{"computed", team.marking_computed},
                                                        {"reused", team.marking_reused},
                                                        {"waited", team.marking_waited},
                                                        {"published", team.marking_published}};
    for (const auto& [result, n] : results) {
      absl::StrAppend(out, "ss2d_team_marking_total{", labels, ",result=\"", result, "\"} ", n,
                      "\n");
    }
  }
}

std::string Number(double value) { return absl::StrFormat("%.9g", value); }

// One histogram's _bucket/_sum/_count lines; values are divided by `scale`
// (1e6 turns microseconds into seconds).
void AppendHistogram(std::string* out, absl::string_view name, const std::string& labels,
                     const HistogramSnapshot& h, double scale) {
  const std::array<double, kFiniteBuckets>& bounds = BucketUpperBounds();
  uint64_t cumulative = 0;
  for (int i = 0; i < kFiniteBuckets; ++i) {
    cumulative += h.buckets[i];
    absl::StrAppend(out, name, "_bucket{", labels, ",le=\"", Number(bounds[i] / scale), "\"} ",
                    cumulative, "\n");
  }
  absl::StrAppend(out, name, "_bucket{", labels, ",le=\"+Inf\"} ", h.count, "\n");
  absl::StrAppend(out, name, "_sum{", labels, "} ", Number(static_cast<double>(h.sum) / scale),
                  "\n");
  absl::StrAppend(out, name, "_count{", labels, "} ", h.count, "\n");
}

}  // namespace

std::string RenderPrometheus(const MetricsRegistry::Snapshot& snapshot, const BrainGauges& gauges) {
  std::string out;
  absl::StrAppend(&out,
                  "# HELP ss2d_decision_stage_seconds Brain-side time of each decision stage.\n"
                  "# TYPE ss2d_decision_stage_seconds histogram\n");
  for (const auto& [key, series] : snapshot.series) {
    const std::string labels = SeriesLabels(key);
    for (int i = 0; i < kLatencyStageCount; ++i) {
      AppendHistogram(&out, "ss2d_decision_stage_seconds",
                      absl::StrCat(labels, ",stage=\"", StageName(StageAt(i)), "\""),
                      series.stages[i], 1e6);
    }
  }
  absl::StrAppend(&out,
                  "# HELP ss2d_decision_nodes Search nodes expanded per decision.\n"
                  "# TYPE ss2d_decision_nodes histogram\n");
  for (const auto& [key, series] : snapshot.series) {
    AppendHistogram(&out, "ss2d_decision_nodes", SeriesLabels(key),
                    series.stages[static_cast<int>(Stage::kNodes)], 1);
  }
  absl::StrAppend(&out,
                  "# HELP ss2d_decision_depth Search depth reached per decision.\n"
                  "# TYPE ss2d_decision_depth histogram\n");
  for (const auto& [key, series] : snapshot.series) {
    AppendHistogram(&out, "ss2d_decision_depth", SeriesLabels(key),
                    series.stages[static_cast<int>(Stage::kDepth)], 1);
  }
  absl::StrAppend(&out,
                  "# HELP ss2d_decisions_total Decisions answered and sent.\n"
                  "# TYPE ss2d_decisions_total counter\n");
  for (const auto& [key, series] : snapshot.series) {
    absl::StrAppend(&out, "ss2d_decisions_total{", SeriesLabels(key), "} ", series.decisions, "\n");
  }
  absl::StrAppend(&out,
                  "# HELP ss2d_series_stream_errors_total Streams of a team that ended with an "
                  "error.\n"
                  "# TYPE ss2d_series_stream_errors_total counter\n");
  for (const auto& [key, series] : snapshot.series) {
    absl::StrAppend(&out, "ss2d_series_stream_errors_total{", SeriesLabels(key), "} ",
                    series.errors, "\n");
  }
  absl::StrAppend(&out,
                  "# HELP ss2d_stream_errors_total Streams that ended with an error, by code.\n"
                  "# TYPE ss2d_stream_errors_total counter\n");
  for (const auto& [code, n] : snapshot.errors_by_code) {
    absl::StrAppend(&out, "ss2d_stream_errors_total{code=\"", Escaped(code), "\"} ", n, "\n");
  }
  AppendTeams(&out, gauges.teams);
  absl::StrAppend(&out, "# HELP ss2d_sessions Player sessions alive.\n# TYPE ss2d_sessions gauge\n",
                  "ss2d_sessions ", gauges.sessions, "\n");
  absl::StrAppend(&out,
                  "# HELP ss2d_open_streams Player streams open.\n# TYPE ss2d_open_streams gauge\n",
                  "ss2d_open_streams ", gauges.open_streams, "\n");
  absl::StrAppend(&out,
                  "# HELP ss2d_uptime_seconds Seconds since the brain started.\n"
                  "# TYPE ss2d_uptime_seconds gauge\n",
                  "ss2d_uptime_seconds ", Number(absl::ToDoubleSeconds(snapshot.uptime)), "\n");
  return out;
}

}  // namespace ss2d::serving
