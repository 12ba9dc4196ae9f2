// Session: one player's brain state (its WorldModel and Strategy) and the
// decision step that runs them.
//
// A Session outlives the streams that use it: the registry keeps it when a
// stream closes, so a proxy that reconnects with the same Hello resumes it.
// Exactly one stream owns a session at a time (the last one attached); a
// decision from a stream that lost ownership is refused with ABORTED.
//
// A session belongs to its team's TeamState (JoinTeam, by the registry):
// it counts its decisions there and hands it to every Strategy instance it
// builds (Strategy::SetTeam).
//
// Thread-safety: all methods are thread-safe. Decide and Resume serialize
// on the session's mutex (the world model and strategy are not
// thread-safe); last_active(), attached(), strategy_name(), use_fullstate()
// and metrics() never wait for a decision. Attach/Detach are meant to be
// called by SessionRegistry under its own lock.
#ifndef SS2D_SERVICE_SERVING_SESSION_H_
#define SS2D_SERVICE_SERVING_SESSION_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "absl/base/thread_annotations.h"
#include "absl/hash/hash.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "service/behavior/strategy.h"
#include "service/serving/metrics.h"
#include "service/serving/session_recorder.h"
#include "service/serving/team_state.h"
#include "service/strategy/strategy_store.h"
#include "service/world/perception/world_trace.h"
#include "service/world/world_model.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::serving {

using WorldModelFactory =
    std::function<absl::StatusOr<std::unique_ptr<WorldModel>>(const brain::v1::Hello&)>;
using StrategyFactory =
    std::function<absl::StatusOr<std::unique_ptr<Strategy>>(const brain::v1::Hello&)>;

// How sessions build their parts; see model_factory.h for the defaults.
struct SessionFactories {
  WorldModelFactory world_model;
  // Used only when `strategies` is null.
  StrategyFactory strategy;
  // The named strategies and their assignments (hot swap): when set, a
  // session resolves its strategy here (StrategyStore::Resolve) at its
  // start and again at the start of every decision after the store's
  // version moved, building a new Strategy instance when the resolved
  // definition changed.
  std::shared_ptr<StrategyStore> strategies;
  // When not empty, every session writes a world-model trace (one JSON line
  // per decision, see service/world/perception/world_trace.h) into this
  // directory as <team>_<unum>.jsonl.
  std::string world_trace_dir;
  // When not empty, an existing directory: every session records its Hello,
  // requests and decisions there (session_recorder.h), one file per session.
  std::string record_dir;
};

// Sessions are keyed by (match_id, team_name, unum).
struct SessionKey {
  std::string match_id;
  std::string team_name;
  int unum = 0;

  static SessionKey Of(const brain::v1::Hello& hello) {
    return {hello.match_id(), hello.team_name(), hello.unum()};
  }
  std::string ToString() const;

  friend bool operator==(const SessionKey& a, const SessionKey& b) {
    return a.unum == b.unum && a.team_name == b.team_name && a.match_id == b.match_id;
  }
  template <typename H>
  friend H AbslHashValue(H h, const SessionKey& key) {
    return H::combine(std::move(h), key.match_id, key.team_name, key.unum);
  }
};

struct DecisionTimingOptions {
  // The most a strategy may take, whatever the request's deadline_ms.
  absl::Duration max_budget = absl::Milliseconds(100);
  // Kept back from the proxy's deadline for the answer's way back.
  absl::Duration margin = absl::Milliseconds(5);
};

// The strategy's deadline: received + min(deadline_ms, max_budget) - margin
// (deadline_ms <= 0 means "not given": max_budget).
std::chrono::steady_clock::time_point DecisionDeadline(
    std::chrono::steady_clock::time_point received, int deadline_ms,
    const DecisionTimingOptions& options);

// What Decide tells its caller beside the Decision.
struct DecisionInfo {
  DecisionStats stats;
  // The strategy that decided (its definition's name with a store).
  std::string strategy;
  // It was swapped in at the start of this decision.
  bool strategy_swapped = false;
};

class Session {
 public:
  using Clock = std::function<absl::Time()>;

  // Builds the world model and the strategy for `hello` and initializes the
  // model. Errors come from the factories or WorldModel::Init.
  static absl::StatusOr<std::unique_ptr<Session>> Create(SessionKey key, std::string id,
                                                         const brain::v1::Hello& hello,
                                                         const SessionFactories& factories,
                                                         Clock clock);

  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // A resuming stream's hello. When it differs from the session's hello, the
  // session re-initializes: a new world model if the hello selects another
  // kind (use_fullstate), WorldModel::Init otherwise; a new strategy if the
  // strategy name changed (with a store: re-resolved, so assignments still
  // win over the hello). Unchanged: world model and strategy kept.
  absl::Status Resume(const brain::v1::Hello& hello) ABSL_LOCKS_EXCLUDED(mu_);

  // One decision: [strategy swap] -> previous_sent -> OnCommandsSent,
  // Update, Decide. With a strategy store, a moved store version first
  // re-resolves the strategy; a changed definition gets a new Strategy
  // instance (its memory starts afresh). A definition that fails to build
  // keeps the running strategy (reported on stderr): a swap never fails a
  // decision. `owner`
  // is the token from Attach; `received` when the request arrived. Fills
  // the Decision's timings (queued, world_update, decide, reply, total,
  // nodes, depth) and, when given, `info`.
  absl::StatusOr<brain::v1::Decision> Decide(uint64_t owner,
                                             const brain::v1::DecisionRequest& request,
                                             std::chrono::steady_clock::time_point received,
                                             const DecisionTimingOptions& timing,
                                             DecisionInfo* info = nullptr) ABSL_LOCKS_EXCLUDED(mu_);

  // Ownership by streams (called by the registry under its lock). Attach
  // makes the caller the owner and returns its token; Detach(token) clears
  // `attached` if the token still owns the session.
  uint64_t Attach();
  void Detach(uint64_t owner);
  bool IsOwner(uint64_t owner) const { return owner_.load() == owner; }

  const SessionKey& key() const { return key_; }
  const std::string& id() const { return id_; }
  std::string strategy_name() const ABSL_LOCKS_EXCLUDED(info_mu_);
  // How the store chose it ("session", "team", "hello", "default", ...;
  // "factory" without a store).
  std::string strategy_via() const ABSL_LOCKS_EXCLUDED(info_mu_);
  bool use_fullstate() const ABSL_LOCKS_EXCLUDED(info_mu_);
  // This session's latency histograms (recorded by the streams using it).
  const std::shared_ptr<StageHistograms>& metrics() const { return metrics_; }
  bool attached() const { return attached_.load(); }
  absl::Time last_active() const { return absl::FromUnixNanos(last_active_ns_.load()); }
  uint64_t decisions() const { return decisions_.load(); }

  // Makes `team` this session's team state and hands it to the strategy
  // (the registry calls it once, before the session is used).
  void JoinTeam(std::shared_ptr<TeamState> team) ABSL_LOCKS_EXCLUDED(mu_, info_mu_);
  // Null until JoinTeam.
  std::shared_ptr<TeamState> team() const ABSL_LOCKS_EXCLUDED(info_mu_);

 private:
  Session(SessionKey key, std::string id, const SessionFactories& factories, Clock clock);
  void Touch() { last_active_ns_.store(absl::ToUnixNanos(clock_())); }
  void SetInfo(const brain::v1::Hello& hello, std::string strategy, std::string via)
      ABSL_LOCKS_EXCLUDED(info_mu_);
  // With a store: resolves the strategy for hello_ and, when the
  // definition differs from definition_, builds and installs it. Returns
  // whether it swapped; `force` re-resolves whatever the version.
  absl::StatusOr<bool> SyncStrategyLocked(bool force) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const SessionKey key_;
  const std::string id_;
  const SessionFactories factories_;
  const Clock clock_;

  std::atomic<uint64_t> owner_{0};
  std::atomic<bool> attached_{false};
  std::atomic<int64_t> last_active_ns_{0};
  std::atomic<uint64_t> decisions_{0};
  const std::shared_ptr<StageHistograms> metrics_ = std::make_shared<StageHistograms>();

  // What admin calls read without waiting for a decision (mu_ is held for
  // a whole decision).
  mutable absl::Mutex info_mu_;
  std::string strategy_name_ ABSL_GUARDED_BY(info_mu_);
  std::string strategy_via_ ABSL_GUARDED_BY(info_mu_);
  bool use_fullstate_ ABSL_GUARDED_BY(info_mu_) = false;
  std::shared_ptr<TeamState> team_ ABSL_GUARDED_BY(info_mu_);

  mutable absl::Mutex mu_;
  brain::v1::Hello hello_ ABSL_GUARDED_BY(mu_);
  std::unique_ptr<WorldModel> world_model_ ABSL_GUARDED_BY(mu_);
  std::unique_ptr<Strategy> strategy_ ABSL_GUARDED_BY(mu_);
  // With a store: what strategy_ was built from, and the store version it
  // was resolved at.
  StrategyStore::DefinitionPtr definition_ ABSL_GUARDED_BY(mu_);
  uint64_t strategy_version_ ABSL_GUARDED_BY(mu_) = 0;
  // Open only with SessionFactories::world_trace_dir.
  WorldTraceWriter trace_ ABSL_GUARDED_BY(mu_);
  // Open only with SessionFactories::record_dir (and until a write fails).
  std::unique_ptr<SessionRecorder> recorder_ ABSL_GUARDED_BY(mu_);
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_SESSION_H_
