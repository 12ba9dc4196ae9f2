// TeamState: what the sessions of one team of one match share -- the
// team's per-cycle decisions (TeamDecisions: the marking assignment) and
// the team's counters.
//
// Lifetime: the SessionRegistry creates a TeamState when the first session
// of a (match_id, team_name) is created, hands the same shared_ptr to every
// session of that team (Session::JoinTeam, which passes it on to the
// strategy), and forgets it when the team's last session is removed or
// dropped as idle; the object is freed when the last session holding it is
// gone. Both teams of a match and every match get their own.
//
// Per cycle: a small window of the latest cycles (kKeptCycles, by first
// use) holds each cycle's decision count and its marking. A cycle that
// falls out of the window is finished: its decision count goes into the
// decisions-per-cycle distribution. Lagging sessions one or two cycles
// behind still find their cycle; a cycle seen again after it fell out
// (the clock went back: a new match under the same id) starts afresh.
//
// Thread-safe: every method may be called from any thread; the marking is
// computed outside the lock (Marking), callers for the same cycle wait on
// the mutex's condition.
#ifndef SS2D_SERVICE_SERVING_TEAM_STATE_H_
#define SS2D_SERVICE_SERVING_TEAM_STATE_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"
#include "service/behavior/team/team_decisions.h"

namespace ss2d::serving {

// A team of a match: the key of its TeamState.
struct TeamKey {
  std::string match_id;
  std::string team_name;

  friend bool operator==(const TeamKey& a, const TeamKey& b) {
    return a.team_name == b.team_name && a.match_id == b.match_id;
  }
  template <typename H>
  friend H AbslHashValue(H h, const TeamKey& key) {
    return H::combine(std::move(h), key.match_id, key.team_name);
  }
};

class TeamState final : public TeamDecisions {
 public:
  // Cycles kept (decision counts and markings).
  static constexpr size_t kKeptCycles = 8;
  // Decisions-per-cycle buckets: 0..22 decisions, the last one 23 or more.
  static constexpr size_t kDecisionBuckets = 24;

  // A copy of the counters.
  struct Snapshot {
    TeamKey key;
    // Sessions of the team in the registry now, and ever joined.
    int sessions = 0;
    uint64_t sessions_joined = 0;
    // Decisions of all its sessions, and the distinct cycles they were in.
    uint64_t decisions = 0;
    uint64_t cycles = 0;
    // cycles_by_decisions[n]: finished cycles in which the team's sessions
    // decided n times (the last bucket: kDecisionBuckets - 1 or more).
    std::array<uint64_t, kDecisionBuckets> cycles_by_decisions{};
    // Markings computed by a session and published; reused from the
    // published one (of which `marking_waited` had to wait for a session
    // still computing it); published through PublishMarking.
    uint64_t marking_computed = 0;
    uint64_t marking_reused = 0;
    uint64_t marking_waited = 0;
    uint64_t marking_published = 0;
  };

  explicit TeamState(TeamKey key) : key_(std::move(key)) {}
  TeamState(const TeamState&) = delete;
  TeamState& operator=(const TeamState&) = delete;

  const TeamKey& key() const { return key_; }

  // Membership, kept by the SessionRegistry (under its own lock). Leave
  // returns the sessions left.
  void Join() ABSL_LOCKS_EXCLUDED(mu_);
  int Leave() ABSL_LOCKS_EXCLUDED(mu_);
  int sessions() const ABSL_LOCKS_EXCLUDED(mu_);

  // One decision of a session of this team in `cycle` (Session::Decide,
  // after the strategy).
  void CountDecision(const TeamCycle& cycle) ABSL_LOCKS_EXCLUDED(mu_);

  // TeamDecisions.
  MarkingPtr Marking(const TeamCycle& cycle, absl::FunctionRef<TeamMarking()> compute) override
      ABSL_LOCKS_EXCLUDED(mu_);
  MarkingPtr PublishMarking(TeamMarking marking) override ABSL_LOCKS_EXCLUDED(mu_);
  MarkingPtr FindMarking(const TeamCycle& cycle) const override ABSL_LOCKS_EXCLUDED(mu_);

  Snapshot Take() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  // One cycle in the window. `computing` while a session computes the
  // marking (then `marking` is null until it is done).
  struct Slot {
    TeamCycle cycle;
    uint64_t decisions = 0;
    bool computing = false;
    MarkingPtr marking;
  };

  // The slot of `cycle`, created (and the oldest one finished) if needed.
  std::shared_ptr<Slot> SlotLocked(const TeamCycle& cycle) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // Waits until no session computes `slot`'s marking.
  void AwaitComputedLocked(Slot* slot) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void FinishLocked(const Slot& slot) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);

  const TeamKey key_;

  mutable absl::Mutex mu_;
  // Oldest first. Slots are shared_ptrs so a session computing or waiting
  // keeps its slot while newer cycles push it out of the window.
  std::deque<std::shared_ptr<Slot>> slots_ ABSL_GUARDED_BY(mu_);
  int sessions_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t sessions_joined_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t decisions_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t cycles_ ABSL_GUARDED_BY(mu_) = 0;
  std::array<uint64_t, kDecisionBuckets> cycles_by_decisions_ ABSL_GUARDED_BY(mu_){};
  uint64_t marking_computed_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t marking_reused_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t marking_waited_ ABSL_GUARDED_BY(mu_) = 0;
  uint64_t marking_published_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_TEAM_STATE_H_
