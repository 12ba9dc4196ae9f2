// SessionRegistry: every live Session of the brain, keyed by
// (match_id, team_name, unum).
//
// A Hello for an unknown key creates a session; a Hello for a known key
// resumes it (the world model and strategy are kept, or re-initialized when
// the hello changed, see Session::Resume) and makes the new stream its owner.
// Closing a stream only detaches it; sessions without a stream that stay
// idle longer than `idle_timeout` are dropped by DropIdle (called by the
// server's janitor and whenever the registry is full). At most
// `max_sessions` exist; beyond that Attach fails with RESOURCE_EXHAUSTED.
//
// Teams: the sessions of one (match_id, team_name) share one TeamState
// (team_state.h), created with the team's first session and forgotten when
// its last session is removed or dropped as idle.
//
// Thread-safe. The registry's lock is never held while a world model or
// strategy runs (factories, Init and Resume run outside it).
#ifndef SS2D_SERVICE_SERVING_SESSION_REGISTRY_H_
#define SS2D_SERVICE_SERVING_SESSION_REGISTRY_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "service/serving/session.h"
#include "service/serving/team_state.h"
#include "ss2d/brain/v1/session.pb.h"

namespace ss2d::serving {

class SessionRegistry {
 public:
  struct Options {
    // Sessions alive at once (both teams of several matches: 22 per match).
    size_t max_sessions = 1024;
    // A session with no stream attached for this long is dropped.
    absl::Duration idle_timeout = absl::Minutes(10);
    // Wall clock; tests inject a fake one.
    Session::Clock clock = [] { return absl::Now(); };
  };

  // What Attach hands a stream.
  struct Attached {
    std::shared_ptr<Session> session;
    // Proves the stream's ownership to Session::Decide and Detach.
    uint64_t token = 0;
    bool resumed = false;
  };

  SessionRegistry(Options options, SessionFactories factories);

  // The session for `hello` (validated already), created or resumed.
  absl::StatusOr<Attached> Attach(const brain::v1::Hello& hello) ABSL_LOCKS_EXCLUDED(mu_);

  // The stream holding `token` closed; the session stays for a resume.
  void Detach(const Attached& attached) ABSL_LOCKS_EXCLUDED(mu_);

  // The player said goodbye: forget the session if `token` still owns it.
  void Remove(const Attached& attached) ABSL_LOCKS_EXCLUDED(mu_);

  // Drops sessions without a stream idle for longer than idle_timeout;
  // returns how many.
  int DropIdle() ABSL_LOCKS_EXCLUDED(mu_);

  size_t size() const ABSL_LOCKS_EXCLUDED(mu_);
  // Every session, in no particular order.
  std::vector<std::shared_ptr<Session>> Sessions() const ABSL_LOCKS_EXCLUDED(mu_);
  std::shared_ptr<Session> Find(const SessionKey& key) const ABSL_LOCKS_EXCLUDED(mu_);

  // The state of the team `key` (null when it has no session), and every
  // team's, in no particular order.
  std::shared_ptr<TeamState> FindTeam(const TeamKey& key) const ABSL_LOCKS_EXCLUDED(mu_);
  std::vector<std::shared_ptr<TeamState>> Teams() const ABSL_LOCKS_EXCLUDED(mu_);
  // Every team's counters, sorted by (match_id, team_name).
  std::vector<TeamState::Snapshot> TeamSnapshots() const ABSL_LOCKS_EXCLUDED(mu_);

 private:
  int DropIdleLocked() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  absl::Status CheckCapacityLocked() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // Adds a new session to the registry and to its team (created if new).
  void InsertLocked(SessionKey key, const std::shared_ptr<Session>& session)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  // The session leaves the registry: forgets its strategy assignments, and
  // the team when it was its last session.
  void ForgetLocked(const Session& session) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  absl::StatusOr<Attached> ResumeExisting(std::shared_ptr<Session> session,
                                          const brain::v1::Hello& hello, uint64_t token);

  const Options options_;
  const SessionFactories factories_;

  mutable absl::Mutex mu_;
  absl::flat_hash_map<SessionKey, std::shared_ptr<Session>> sessions_ ABSL_GUARDED_BY(mu_);
  absl::flat_hash_map<TeamKey, std::shared_ptr<TeamState>> teams_ ABSL_GUARDED_BY(mu_);
  uint64_t next_id_ ABSL_GUARDED_BY(mu_) = 1;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_SESSION_REGISTRY_H_
