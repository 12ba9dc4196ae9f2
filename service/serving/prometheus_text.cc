#include "service/serving/prometheus_text.h"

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
