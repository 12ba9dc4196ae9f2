#include "service/strategy/strategy_store.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace ss2d {

StrategyStore::StrategyStore(Options options) : options_(std::move(options)) {
  std::vector<DefinitionPtr> compiled = options_.compiled_in;
  if (compiled.empty()) compiled = CompiledInDefinitions();
  for (DefinitionPtr& definition : compiled) {
    const std::string name = definition->name;
    compiled_in_[name] = std::move(definition);
  }
}

StrategyStore::DefinitionPtr StrategyStore::FindLocked(const std::string& name) const {
  if (auto it = overlay_.find(name); it != overlay_.end()) return it->second;
  if (auto it = compiled_in_.find(name); it != compiled_in_.end()) return it->second;
  return nullptr;
}

StrategyStore::DefinitionPtr StrategyStore::Find(const std::string& name) const {
  absl::ReaderMutexLock lock(&mu_);
  return FindLocked(name);
}

std::vector<StrategyStore::DefinitionPtr> StrategyStore::List() const {
  absl::ReaderMutexLock lock(&mu_);
  std::map<std::string, DefinitionPtr> visible = compiled_in_;
  for (const auto& [name, definition] : overlay_) visible[name] = definition;
  std::vector<DefinitionPtr> all;
  all.reserve(visible.size());
  for (auto& [name, definition] : visible) all.push_back(std::move(definition));
  return all;
}

StrategyStore::Resolved StrategyStore::Resolve(const Who& who) const {
  absl::ReaderMutexLock lock(&mu_);
  auto named = [this](const std::string& name) {
    return name.empty() ? nullptr : FindLocked(name);
  };
  if (!who.session_id.empty()) {
    if (auto it = session_.find(who.session_id); it != session_.end()) {
      if (DefinitionPtr d = named(it->second)) return {std::move(d), "session"};
    }
  }
  if (auto it = team_.find({who.match_id, who.team}); it != team_.end()) {
    if (DefinitionPtr d = named(it->second)) return {std::move(d), "team"};
  }
  if (auto it = team_.find({"*", who.team}); it != team_.end()) {
    if (DefinitionPtr d = named(it->second)) return {std::move(d), "team(*)"};
  }
  if (DefinitionPtr d = named(who.hello_strategy)) return {std::move(d), "hello"};
  if (DefinitionPtr d = named(options_.default_name)) return {std::move(d), "default"};
  // The default name is always compiled in unless a test replaced the
  // compiled-in layer; then any definition will do.
  if (!compiled_in_.empty()) return {compiled_in_.begin()->second, "default"};
  return {CompiledInDefinition("rules"), "default"};
}

absl::Status StrategyStore::CheckNameLocked(const std::string& name) const {
  if (name.empty() || FindLocked(name) != nullptr) return absl::OkStatus();
  std::vector<std::string> names;
  for (const auto& [n, d] : compiled_in_) names.push_back(n);
  for (const auto& [n, d] : overlay_) {
    if (compiled_in_.count(n) == 0) names.push_back(n);
  }
  return absl::NotFoundError(
      absl::StrCat("no strategy named '", name, "'; known: ", absl::StrJoin(names, ", ")));
}

absl::StatusOr<std::string> StrategyStore::AssignTeam(const std::string& match_id,
                                                      const std::string& team,
                                                      const std::string& name) {
  if (team.empty()) return absl::InvalidArgumentError("a team assignment needs a team name");
  absl::MutexLock lock(&mu_);
  if (absl::Status status = CheckNameLocked(name); !status.ok()) return status;
  std::string previous;
  const auto key = std::make_pair(match_id, team);
  if (auto it = team_.find(key); it != team_.end()) {
    previous = it->second;
    if (name.empty()) team_.erase(it);
  }
  if (!name.empty()) team_[key] = name;
  BumpLocked();
  return previous;
}

absl::StatusOr<std::string> StrategyStore::AssignSession(const std::string& session_id,
                                                         const std::string& name) {
  if (session_id.empty()) return absl::InvalidArgumentError("a session assignment needs its id");
  absl::MutexLock lock(&mu_);
  if (absl::Status status = CheckNameLocked(name); !status.ok()) return status;
  std::string previous;
  if (auto it = session_.find(session_id); it != session_.end()) {
    previous = it->second;
    if (name.empty()) session_.erase(it);
  }
  if (!name.empty()) session_[session_id] = name;
  BumpLocked();
  return previous;
}

std::string StrategyStore::TeamAssignment(const std::string& match_id,
                                          const std::string& team) const {
  absl::ReaderMutexLock lock(&mu_);
  auto it = team_.find({match_id, team});
  return it == team_.end() ? "" : it->second;
}

std::string StrategyStore::SessionAssignment(const std::string& session_id) const {
  absl::ReaderMutexLock lock(&mu_);
  auto it = session_.find(session_id);
  return it == session_.end() ? "" : it->second;
}

std::vector<StrategyStore::Assignment> StrategyStore::Assignments() const {
  absl::ReaderMutexLock lock(&mu_);
  std::vector<Assignment> all;
  for (const auto& [key, name] : team_) all.push_back({key.first, key.second, "", name});
  for (const auto& [id, name] : session_) all.push_back({"", "", id, name});
  return all;
}

void StrategyStore::ForgetSession(const std::string& session_id) {
  absl::MutexLock lock(&mu_);
  if (session_.erase(session_id) > 0) BumpLocked();
}

void StrategyStore::Put(DefinitionPtr definition) {
  absl::MutexLock lock(&mu_);
  const std::string name = definition->name;
  overlay_[name] = std::move(definition);
  BumpLocked();
}

void StrategyStore::ReplaceOverlay(std::map<std::string, DefinitionPtr> overlay) {
  absl::MutexLock lock(&mu_);
  overlay_.swap(overlay);
  BumpLocked();
  // The old overlay's definitions are released here, outside no decision:
  // sessions still holding one keep it alive until their next decision.
}

std::map<std::string, StrategyStore::DefinitionPtr> StrategyStore::overlay() const {
  absl::ReaderMutexLock lock(&mu_);
  return overlay_;
}

}  // namespace ss2d
