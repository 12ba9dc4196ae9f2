#include "tools/replay/replayer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "google/protobuf/util/message_differencer.h"
#include "service/behavior/strategy_factory.h"
#include "service/serving/model_factory.h"
#include "service/serving/session.h"
#include "tools/replay/rcg_fullstate.h"

namespace ss2d::replay {
namespace {

namespace pb = ::ss2d::brain::v1;
using serving::Session;
using serving::SessionKey;

std::string Clip(const std::string& text, size_t max) {
  return text.size() <= max ? text : text.substr(0, max) + "...";
}

}  // namespace

double Percentile(std::vector<int64_t> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(q * static_cast<double>(values.size()))));
  return static_cast<double>(values[std::min(rank, values.size()) - 1]);
}

absl::StatusOr<SessionReplay> Replay(const serving::Recording& recording,
                                     const ReplayOptions& options,
                                     serving::DecisionTraceWriter* trace) {
  if (recording.entries.empty() || !recording.entries.front().has_hello()) {
    return absl::InvalidArgumentError(absl::StrCat(recording.path, ": no Hello"));
  }
  serving::SessionFactories factories = serving::DefaultSessionFactories(options.strategies);
  factories.world_trace_dir = options.world_trace_dir;
  factories.world_model = serving::WorldModelFactoryWith(options.perception);
  if (options.strategies != nullptr && !options.strategy.empty()) {
    if (options.strategies->Find(options.strategy) == nullptr) {
      std::string known;
      for (const auto& definition : options.strategies->List()) {
        absl::StrAppend(&known, " ", definition->name);
      }
      return absl::InvalidArgumentError(
          absl::StrCat("unknown strategy '", options.strategy, "' (known:", known, ")"));
    }
    absl::StatusOr<std::string> assigned =
        options.strategies->AssignSession(recording.header.session_id(), options.strategy);
    if (!assigned.ok()) {
      return absl::Status(assigned.status().code(),
                          absl::StrCat(recording.path, ": ", assigned.status().message()));
    }
  } else if (!options.strategy.empty()) {
    if (MakeStrategy(options.strategy) == nullptr) {
      std::string known;
      for (const std::string& name : StrategyNames()) absl::StrAppend(&known, " ", name);
      return absl::InvalidArgumentError(
          absl::StrCat("unknown strategy '", options.strategy, "' (known:", known, ")"));
    }
    const std::string name = options.strategy;
    factories.strategy = [name](const pb::Hello&) -> absl::StatusOr<std::unique_ptr<Strategy>> {
      return MakeStrategy(name);
    };
    // The factory is used only without a strategy store (which would pick
    // the recorded Hello's strategy).
    factories.strategies = nullptr;
  }

  const pb::Hello& hello = recording.entries.front().hello();
  absl::StatusOr<std::unique_ptr<Session>> made =
      Session::Create(SessionKey::Of(hello), recording.header.session_id(), hello, factories,
                      [] { return absl::Now(); });
  if (!made.ok()) {
    return absl::Status(made.status().code(),
                        absl::StrCat(recording.path, ": ", made.status().message()));
  }
  Session& session = **made;
  const uint64_t owner = session.Attach();

  SessionReplay result;
  result.path = recording.path;
  result.session = SessionKey::Of(hello).ToString();
  result.strategy = session.strategy_name();
  result.truncated = recording.truncated;
  const serving::DecisionTimingOptions timing;
  for (size_t i = 1; i < recording.entries.size(); ++i) {
    const pb::RecordEntry& entry = recording.entries[i];
    if (entry.has_hello()) {
      if (absl::Status st = session.Resume(entry.hello()); !st.ok()) {
        return absl::Status(st.code(), absl::StrCat(recording.path, ": resume: ", st.message()));
      }
      continue;
    }
    if (!entry.has_decision()) continue;
    const pb::RecordedDecision& recorded = entry.decision();
    if (result.recorded_strategy.empty()) result.recorded_strategy = recorded.strategy();
    serving::DecisionInfo info;
    const pb::DecisionRequest* request = &recorded.request();
    pb::DecisionRequest with_truth;
    if (options.truth_log != nullptr) {
      if (const int show = options.truth_log->LastShowAt(request->cycle()); show >= 0) {
        with_truth = *request;
        *with_truth.add_messages()->mutable_fullstate() =
            FullStateFromShow(options.truth_log->shows[static_cast<size_t>(show)]);
        request = &with_truth;
      }
    }
    const auto received = std::chrono::steady_clock::now();
    absl::StatusOr<pb::Decision> decision =
        session.Decide(owner, *request, received, timing, &info);
    if (!decision.ok()) {
      return absl::Status(decision.status().code(),
                          absl::StrCat(recording.path, ": cycle ", recorded.request().cycle(), ": ",
                                       decision.status().message()));
    }
    ReplayedDecision d;
    d.cycle = recorded.request().cycle();
    d.sequence = recorded.request().sequence();
    d.identical = google::protobuf::util::MessageDifferencer::Equals(
        decision->commands(), recorded.decision().commands());
    d.identical_body = google::protobuf::util::MessageDifferencer::Equals(
        decision->commands().body(), recorded.decision().commands().body());
    d.recorded_kick = recorded.decision().commands().body().has_kick();
    const pb::DecisionTimings& t = decision->timings();
    d.world_update_us = t.world_update_us();
    d.decide_us = t.decide_us();
    d.total_us = t.total_us();
    d.nodes = t.nodes_expanded();
    const pb::DecisionTimings& rt = recorded.decision().timings();
    d.recorded_world_update_us = rt.world_update_us();
    d.recorded_decide_us = rt.decide_us();
    d.recorded_total_us = rt.total_us();
    d.recorded_nodes = rt.nodes_expanded();
    if (d.identical) {
      ++result.identical;
    } else if (result.first_difference.empty()) {
      result.first_difference =
          absl::StrCat("cycle ", d.cycle, " seq ", d.sequence, ": recorded {",
                       Clip(recorded.decision().commands().ShortDebugString(), 160), "} replayed {",
                       Clip(decision->commands().ShortDebugString(), 160), "}");
    }
    if (trace != nullptr) {
      serving::TraceRecord record;
      record.received = absl::Now();
      record.session_id = session.id();
      record.match_id = session.key().match_id;
      record.team = session.key().team_name;
      record.unum = session.key().unum;
      record.strategy = info.strategy;
      record.cycle = d.cycle;
      record.sequence = d.sequence;
      using serving::Stage;
      record.profile[Stage::kQueued] = t.queued_us();
      record.profile[Stage::kWorldUpdate] = t.world_update_us();
      record.profile[Stage::kDecide] = t.decide_us();
      record.profile[Stage::kReply] = t.reply_us();
      record.profile[Stage::kTotal] = t.total_us();
      record.profile[Stage::kNodes] = t.nodes_expanded();
      record.profile[Stage::kDepth] = t.depth_reached();
      trace->Write(record);
    }
    result.decisions.push_back(d);
  }
  result.strategy = session.strategy_name();
  return result;
}

std::string LatencyReport(const std::vector<SessionReplay>& replays) {
  size_t decisions = 0;
  size_t identical = 0;
  size_t identical_body = 0;
  size_t kicks = 0;
  size_t identical_kicks = 0;
  std::vector<int64_t> stages[2][3];  // [replay, recorded][world_update, decide, total]
  std::string strategies;
  std::string recorded_strategies;
  for (const SessionReplay& r : replays) {
    decisions += r.decisions.size();
    identical += r.identical;
    if (strategies.find(r.strategy) == std::string::npos) {
      absl::StrAppend(&strategies, strategies.empty() ? "" : ", ", r.strategy);
    }
    if (!r.recorded_strategy.empty() &&
        recorded_strategies.find(r.recorded_strategy) == std::string::npos) {
      absl::StrAppend(&recorded_strategies, recorded_strategies.empty() ? "" : ", ",
                      r.recorded_strategy);
    }
    for (const ReplayedDecision& d : r.decisions) {
      identical_body += d.identical_body ? 1 : 0;
      kicks += d.recorded_kick ? 1 : 0;
      identical_kicks += d.recorded_kick && d.identical_body ? 1 : 0;
      stages[0][0].push_back(d.world_update_us);
      stages[0][1].push_back(d.decide_us);
      stages[0][2].push_back(d.total_us);
      stages[1][0].push_back(d.recorded_world_update_us);
      stages[1][1].push_back(d.recorded_decide_us);
      stages[1][2].push_back(d.recorded_total_us);
    }
  }
  std::string out =
      absl::StrFormat("replayed %d sessions, %d decisions; strategy %s (recorded: %s)\n",
                      replays.size(), decisions, strategies.empty() ? "-" : strategies,
                      recorded_strategies.empty() ? "-" : recorded_strategies);
  auto share = [](size_t part, size_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  };
  absl::StrAppendFormat(&out, "identical decisions: %d of %d (%.2f %%)\n", identical, decisions,
                        share(identical, decisions));
  absl::StrAppendFormat(&out, "identical body commands: %d of %d (%.2f %%)\n", identical_body,
                        decisions, share(identical_body, decisions));
  absl::StrAppendFormat(&out, "recorded kicks replayed as the same kick: %d of %d (%.2f %%)\n",
                        identical_kicks, kicks, share(identical_kicks, kicks));
  const char* const names[3] = {"world_update", "decide", "total"};
  const char* const titles[2] = {"replayed here (ms)", "recorded in the match (ms)"};
  for (int k = 0; k < 2; ++k) {
    absl::StrAppendFormat(&out, "\n%-28s %8s %8s %8s %8s\n", titles[k], "p50", "p95", "p99", "max");
    for (int s = 0; s < 3; ++s) {
      const std::vector<int64_t>& v = stages[k][s];
      absl::StrAppendFormat(&out, "  %-26s %8.3f %8.3f %8.3f %8.3f\n", names[s],
                            Percentile(v, 0.50) / 1000.0, Percentile(v, 0.95) / 1000.0,
                            Percentile(v, 0.99) / 1000.0, Percentile(v, 1.0) / 1000.0);
    }
  }
  return out;
}

}  // namespace ss2d::replay
