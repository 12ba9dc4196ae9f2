#include "service/serving/session_registry.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "absl/strings/str_cat.h"

namespace ss2d::serving {

SessionRegistry::SessionRegistry(Options options, SessionFactories factories)
    : options_(std::move(options)), factories_(std::move(factories)) {}

absl::Status SessionRegistry::CheckCapacityLocked() {
  if (sessions_.size() < options_.max_sessions) return absl::OkStatus();
  DropIdleLocked();
  if (sessions_.size() < options_.max_sessions) return absl::OkStatus();
  return absl::ResourceExhaustedError(absl::StrCat("session limit reached: ", sessions_.size(),
                                                   " of at most ", options_.max_sessions,
                                                   " sessions are in use"));
}

void SessionRegistry::InsertLocked(SessionKey key, const std::shared_ptr<Session>& session) {
  std::shared_ptr<TeamState>& team = teams_[TeamKey{key.match_id, key.team_name}];
  if (team == nullptr) team = std::make_shared<TeamState>(TeamKey{key.match_id, key.team_name});
  team->Join();
  // Not yet visible to any other stream: no decision runs on it.
  session->JoinTeam(team);
  sessions_.emplace(std::move(key), session);
}

void SessionRegistry::ForgetLocked(const Session& session) {
  if (factories_.strategies != nullptr) factories_.strategies->ForgetSession(session.id());
  auto it = teams_.find(TeamKey{session.key().match_id, session.key().team_name});
  if (it != teams_.end() && it->second == session.team() && it->second->Leave() == 0) {
    teams_.erase(it);
  }
}

absl::StatusOr<SessionRegistry::Attached> SessionRegistry::ResumeExisting(
    std::shared_ptr<Session> session, const brain::v1::Hello& hello, uint64_t token) {
  if (absl::Status status = session->Resume(hello); !status.ok()) {
    absl::MutexLock lock(&mu_);
    session->Detach(token);
    return status;
  }
  return Attached{std::move(session), token, /*resumed=*/true};
}

absl::StatusOr<SessionRegistry::Attached> SessionRegistry::Attach(const brain::v1::Hello& hello) {
  SessionKey key = SessionKey::Of(hello);
  std::shared_ptr<Session> existing;
  uint64_t token = 0;
  std::string id;
  {
    absl::MutexLock lock(&mu_);
    if (auto it = sessions_.find(key); it != sessions_.end()) {
      existing = it->second;
      token = existing->Attach();
    } else {
      if (absl::Status status = CheckCapacityLocked(); !status.ok()) return status;
      id = absl::StrCat("s", next_id_++, "-", key.team_name, "-", key.unum);
    }
  }
  // Resume and Create run the world model: not under our lock.
  if (existing != nullptr) return ResumeExisting(std::move(existing), hello, token);

  absl::StatusOr<std::unique_ptr<Session>> created =
      Session::Create(key, std::move(id), hello, factories_, options_.clock);
  if (!created.ok()) return created.status();
  std::shared_ptr<Session> session = *std::move(created);
  {
    absl::MutexLock lock(&mu_);
    if (auto it = sessions_.find(key); it != sessions_.end()) {
      // Another stream of the same player created it meanwhile: join that one.
      existing = it->second;
      token = existing->Attach();
    } else {
      if (absl::Status status = CheckCapacityLocked(); !status.ok()) return status;
      token = session->Attach();
      InsertLocked(std::move(key), session);
      return Attached{std::move(session), token, /*resumed=*/false};
    }
  }
  return ResumeExisting(std::move(existing), hello, token);
}

void SessionRegistry::Detach(const Attached& attached) {
  absl::MutexLock lock(&mu_);
  attached.session->Detach(attached.token);
}

void SessionRegistry::Remove(const Attached& attached) {
  absl::MutexLock lock(&mu_);
  if (!attached.session->IsOwner(attached.token)) return;
  auto it = sessions_.find(attached.session->key());
  if (it != sessions_.end() && it->second == attached.session) {
    sessions_.erase(it);
    ForgetLocked(*attached.session);
  }
  attached.session->Detach(attached.token);
}

int SessionRegistry::DropIdle() {
  absl::MutexLock lock(&mu_);
  return DropIdleLocked();
}

int SessionRegistry::DropIdleLocked() {
  const absl::Time now = options_.clock();
  int dropped = 0;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    const Session& session = *it->second;
    if (!session.attached() && now - session.last_active() > options_.idle_timeout) {
      ForgetLocked(session);
      sessions_.erase(it++);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

size_t SessionRegistry::size() const {
  absl::MutexLock lock(&mu_);
  return sessions_.size();
}

std::vector<std::shared_ptr<Session>> SessionRegistry::Sessions() const {
  absl::MutexLock lock(&mu_);
  std::vector<std::shared_ptr<Session>> all;
  all.reserve(sessions_.size());
  for (const auto& [key, session] : sessions_) all.push_back(session);
  return all;
}

std::shared_ptr<TeamState> SessionRegistry::FindTeam(const TeamKey& key) const {
  absl::MutexLock lock(&mu_);
  auto it = teams_.find(key);
  return it == teams_.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<TeamState>> SessionRegistry::Teams() const {
  absl::MutexLock lock(&mu_);
  std::vector<std::shared_ptr<TeamState>> all;
  all.reserve(teams_.size());
  for (const auto& [key, team] : teams_) all.push_back(team);
  return all;
}

std::vector<TeamState::Snapshot> SessionRegistry::TeamSnapshots() const {
  std::vector<TeamState::Snapshot> snapshots;
  for (const std::shared_ptr<TeamState>& team : Teams()) snapshots.push_back(team->Take());
  std::sort(snapshots.begin(), snapshots.end(), [](const auto& a, const auto& b) {
    return std::tie(a.key.match_id, a.key.team_name) < std::tie(b.key.match_id, b.key.team_name);
  });
  return snapshots;
}

std::shared_ptr<Session> SessionRegistry::Find(const SessionKey& key) const {
  absl::MutexLock lock(&mu_);
  auto it = sessions_.find(key);
  return it == sessions_.end() ? nullptr : it->second;
}

}  // namespace ss2d::serving
