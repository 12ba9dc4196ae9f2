// Replayer: re-runs recorded sessions (service/serving/session_recorder.h)
// offline, in this process, through the brain's own decision path: a
// serving::Session made by the same factories as in the brain
// (MakeWorldModelFor, and MakeStrategyFor / MakeStrategy), fed every
// recorded Hello and DecisionRequest in order. For each decision it tells
// whether the commands equal the recorded ones and what each stage took;
// LatencyReport() turns many replays into the summary table.
//
// Determinism: the world models and strategies use no wall clock and no
// unseeded randomness (the perception ball filter's generator has a fixed
// seed per session), so a replay with the recorded strategy reproduces every
// decision unless a search ran into its deadline (the chain search is
// anytime); `nodes` differing is the sign of that.
// Thread-compatible: one Replayer per thread.
#ifndef SS2D_TOOLS_REPLAY_REPLAYER_H_
#define SS2D_TOOLS_REPLAY_REPLAYER_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "service/serving/decision_trace.h"
#include "service/serving/recording_reader.h"
#include "service/strategy/strategy_store.h"
#include "service/world/perception/perception_world_model.h"
#include "tools/rcg_reader.h"

namespace ss2d::replay {

struct ReplayOptions {
  // A strategy by name instead of the recorded one; "" = the one the
  // session had (its Hello's). Looked up in `strategies` when that is set,
  // else among the compiled-in ones (MakeStrategy).
  std::string strategy;
  // The brain's strategy catalog with strategy files loaded into it (as
  // ss2d-brain --strategy_dir), so a recorded match can be replayed
  // against a strategy file: the session resolves its strategy here as it
  // would in the brain (the recorded Hello's name, or `strategy` assigned
  // to the session). null = the compiled-in catalog.
  std::shared_ptr<StrategyStore> strategies;
  // When not empty, an existing directory: every replayed session writes its
  // world-model trace there (as ss2d-brain --world_trace), so a perception
  // change can be scored offline against the recorded match's .rcg with
  // ss2d-world-accuracy. The sensor inputs and the commands the proxy sent
  // are recorded, so the trace does not depend on the replayed decisions.
  std::string world_trace_dir;
  // The perception world model's options (e.g. a tracker change to score
  // offline); the defaults are the brain's.
  PerceptionWorldModel::Options perception;
  // The recorded match's game log, or null. When set, every replayed
  // request gets the fullstate of its cycle from the log's last show of that
  // cycle (FullStateFromShow) appended to its messages, so
  // perception.decide_on_truth applies as in a match with fullstate on. The
  // perception itself and the commands the proxy sent stay the recorded
  // ones: each decision is the one the brain would have taken at that point
  // of the recorded match with those parts true (the strategy's own memory
  // follows its replayed decisions). Borrowed.
  const rcg::Log* truth_log = nullptr;
};

// One replayed decision.
struct ReplayedDecision {
  int cycle = 0;
  uint64_t sequence = 0;
  bool identical = false;
  // The body commands (dash, turn, kick, ...) alone are equal; whether the
  // recorded one is a kick (an on-ball decision).
  bool identical_body = false;
  bool recorded_kick = false;
  // This run (Session::Decide's DecisionTimings).
  int64_t world_update_us = 0;
  int64_t decide_us = 0;
  int64_t total_us = 0;
  int64_t nodes = 0;
  // What the brain measured when the decision was recorded.
  int64_t recorded_world_update_us = 0;
  int64_t recorded_decide_us = 0;
  int64_t recorded_total_us = 0;
  int64_t recorded_nodes = 0;
};

struct SessionReplay {
  std::string path;
  std::string session;            // match/team/unum
  std::string strategy;           // that decided in the replay
  std::string recorded_strategy;  // of the first recorded decision
  std::vector<ReplayedDecision> decisions;
  size_t identical = 0;
  // The first differing decision, in words ("" when all are identical).
  std::string first_difference;
  // ReadRecording's note when the file was cut.
  std::string truncated;
};

// Replays one recording. Errors: the strategy name is unknown, the Hello is
// refused by the world model, a decision fails.
absl::StatusOr<SessionReplay> Replay(const serving::Recording& recording,
                                     const ReplayOptions& options,
                                     serving::DecisionTraceWriter* trace = nullptr);

// The summary: decisions and identical ones (all commands, body commands,
// recorded kicks), then p50/p95/p99/max (ms) per stage (world_update, decide, total) of the replay
// and of the recording.
std::string LatencyReport(const std::vector<SessionReplay>& replays);

// Exact nearest-rank percentile (q in [0, 1]) of `values` (sorted here).
double Percentile(std::vector<int64_t> values, double q);

}  // namespace ss2d::replay

#endif  // SS2D_TOOLS_REPLAY_REPLAYER_H_
