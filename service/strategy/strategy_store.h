// StrategyStore: the brain's strategies by name and who plays which.
//
// Catalog: the compiled-in definitions (strategy_definition.h) plus an
// overlay of loaded ones (strategy files); an overlay definition hides a
// compiled-in one of the same name. Assignments: a strategy name per
// (match_id, team) -- match_id "*" meaning every match of that team -- and
// per session id. A session's strategy is resolved, first match wins:
//   session assignment > (match, team) > ("*", team) > Hello.strategy >
//   the default name,
// skipping names the catalog does not hold (a removed file).
//
// Every change (assignment, overlay) bumps version(). A session compares
// the version at the start of each decision and re-resolves only when it
// moved, so a swap takes effect at the next decision of every session and
// never touches a decision in flight (that one keeps its Strategy and the
// shared_ptr to its definition until it ends).
//
// Thread-safe; Resolve takes a reader lock, never waits for a decision.
#ifndef SS2D_SERVICE_STRATEGY_STRATEGY_STORE_H_
#define SS2D_SERVICE_STRATEGY_STRATEGY_STORE_H_

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "service/strategy/strategy_definition.h"

namespace ss2d {

class StrategyStore {
 public:
  using DefinitionPtr = std::shared_ptr<const StrategyDefinition>;
  struct Options {
    // Used when nothing else names a strategy; must be in the catalog.
    std::string default_name = "rules";
    // The compiled-in layer; CompiledInDefinitions() when empty.
    std::vector<DefinitionPtr> compiled_in;
  };

  // What a session asks for.
  struct Who {
    std::string match_id;
    std::string team;
    std::string session_id;
    // The Hello's strategy name ("" = none).
    std::string hello_strategy;
  };
  struct Resolved {
    DefinitionPtr definition;
    // Which rule chose it: "session", "team", "team(*)", "hello", "default".
    std::string via;
  };

  // An assignment as listed.
  struct Assignment {
    std::string match_id;  // empty for session assignments
    std::string team;      // empty for session assignments
    std::string session_id;
    std::string strategy;
  };

  explicit StrategyStore(Options options);
  StrategyStore() : StrategyStore(Options{}) {}

  uint64_t version() const { return version_.load(std::memory_order_acquire); }

  Resolved Resolve(const Who& who) const ABSL_LOCKS_EXCLUDED(mu_);

  // The definition called `name` (overlay first), or nullptr.
  DefinitionPtr Find(const std::string& name) const ABSL_LOCKS_EXCLUDED(mu_);
  // Every visible definition, by name.
  std::vector<DefinitionPtr> List() const ABSL_LOCKS_EXCLUDED(mu_);
  const std::string& default_name() const { return options_.default_name; }

  // Assigns `name` to (match_id, team) or to a session; "" clears the
  // assignment. Returns the previous assignment ("" if none). NOT_FOUND for
  // a name the catalog does not hold; INVALID_ARGUMENT for an empty team /
  // session id.
  absl::StatusOr<std::string> AssignTeam(const std::string& match_id, const std::string& team,
                                         const std::string& name) ABSL_LOCKS_EXCLUDED(mu_);
  absl::StatusOr<std::string> AssignSession(const std::string& session_id, const std::string& name)
      ABSL_LOCKS_EXCLUDED(mu_);
  // The assignment of (match_id, team) / a session; "" if none.
  std::string TeamAssignment(const std::string& match_id, const std::string& team) const
      ABSL_LOCKS_EXCLUDED(mu_);
  std::string SessionAssignment(const std::string& session_id) const ABSL_LOCKS_EXCLUDED(mu_);
  std::vector<Assignment> Assignments() const ABSL_LOCKS_EXCLUDED(mu_);
  // Forgets a session's assignment (the session is gone).
  void ForgetSession(const std::string& session_id) ABSL_LOCKS_EXCLUDED(mu_);

  // Adds or replaces one overlay definition.
  void Put(DefinitionPtr definition) ABSL_LOCKS_EXCLUDED(mu_);
  // Replaces the whole overlay (a reload of the strategy files).
  void ReplaceOverlay(std::map<std::string, DefinitionPtr> overlay) ABSL_LOCKS_EXCLUDED(mu_);
  std::map<std::string, DefinitionPtr> overlay() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  DefinitionPtr FindLocked(const std::string& name) const ABSL_SHARED_LOCKS_REQUIRED(mu_);
  void BumpLocked() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
    version_.fetch_add(1, std::memory_order_acq_rel);
  }
  absl::Status CheckNameLocked(const std::string& name) const ABSL_SHARED_LOCKS_REQUIRED(mu_);

  const Options options_;
  std::map<std::string, DefinitionPtr> compiled_in_;
  std::atomic<uint64_t> version_{1};

  mutable absl::Mutex mu_;
  std::map<std::string, DefinitionPtr> overlay_ ABSL_GUARDED_BY(mu_);
  std::map<std::pair<std::string, std::string>, std::string> team_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, std::string> session_ ABSL_GUARDED_BY(mu_);
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_STRATEGY_STRATEGY_STORE_H_
