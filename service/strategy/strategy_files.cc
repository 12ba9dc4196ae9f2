#include "service/strategy/strategy_files.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace ss2d {
namespace {

struct Seen {
  int64_t mtime_ns = 0;
  int64_t size = 0;
};

// The *.textproto files of `dir`, sorted, with their stat.
std::map<std::string, Seen> ListFiles(const std::string& dir) {
  std::map<std::string, Seen> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string path = entry.path().string();
    if (!absl::EndsWith(path, ".textproto")) continue;
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    files[path] = {static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec,
                   static_cast<int64_t>(st.st_size)};
  }
  return files;
}

}  // namespace

StrategyFiles::StrategyFiles(Options options, std::shared_ptr<StrategyStore> store)
    : options_(std::move(options)), store_(std::move(store)) {}

absl::StatusOr<std::unique_ptr<StrategyFiles>> StrategyFiles::OpenReportingRejects(
    Options options, std::shared_ptr<StrategyStore> store, const std::string& program) {
  absl::StatusOr<std::unique_ptr<StrategyFiles>> opened =
      Open(std::move(options), std::move(store));
  if (opened.ok()) {
    for (const StrategyFileError& error : (*opened)->initial_report().errors) {
      std::fprintf(stderr, "%s: strategy file rejected: %s\n", program.c_str(),
                   error.ToString().c_str());
    }
  }
  return opened;
}

absl::StatusOr<std::unique_ptr<StrategyFiles>> StrategyFiles::Open(
    Options options, std::shared_ptr<StrategyStore> store) {
  std::error_code ec;
  if (!std::filesystem::is_directory(options.dir, ec)) {
    return absl::NotFoundError(
        absl::StrCat("strategy directory ", options.dir, " is not a readable directory"));
  }
  std::unique_ptr<StrategyFiles> files(new StrategyFiles(std::move(options), std::move(store)));
  files->initial_report_ = files->Reload();
  if (files->options_.poll > absl::ZeroDuration()) {
    StrategyFiles* self = files.get();
    files->watcher_ = std::thread([self] { self->Watch(); });
  }
  return files;
}

StrategyFiles::~StrategyFiles() {
  stop_.Notify();
  if (watcher_.joinable()) watcher_.join();
}

StrategyFiles::Report StrategyFiles::Reload() {
  absl::MutexLock lock(&mu_);
  Report report;
  const std::map<std::string, Seen> present = ListFiles(options_.dir);

  // Gone files.
  for (auto it = files_.begin(); it != files_.end();) {
    if (present.count(it->first) == 0) {
      if (it->second.definition != nullptr) report.removed.push_back(it->second.definition->name);
      it = files_.erase(it);
      report.changed = true;
    } else {
      ++it;
    }
  }
  // New and changed files.
  for (const auto& [path, seen] : present) {
    FileState& state = files_[path];
    if (state.mtime_ns == seen.mtime_ns && state.size == seen.size) continue;
    state.mtime_ns = seen.mtime_ns;
    state.size = seen.size;
    state.errors.clear();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) {
      state.errors.push_back({path, 0, 0, "", "cannot be read"});
      continue;
    }
    ParsedStrategyFile parsed;
    if (!ParseStrategyText(path, text.str(), &parsed, &state.errors)) continue;
    std::shared_ptr<const StrategyDefinition> definition =
        DefinitionFromSpec(parsed, options_.dir, &state.errors);
    if (definition == nullptr) continue;
    state.definition = std::move(definition);
    report.loaded.push_back(state.definition->name);
    report.changed = true;
  }

  // The overlay: one definition per name, the first file (by name) wins.
  std::map<std::string, StrategyStore::DefinitionPtr> overlay;
  std::map<std::string, std::string> owner;
  for (auto& [path, state] : files_) {
    for (const StrategyFileError& error : state.errors) report.errors.push_back(error);
    if (state.definition == nullptr) continue;
    const std::string& name = state.definition->name;
    if (auto it = owner.find(name); it != owner.end()) {
      report.errors.push_back({path, 0, 0, "name",
                               absl::StrCat("strategy '", name, "' is already defined in ",
                                            it->second, "; this file is ignored")});
      continue;
    }
    owner[name] = path;
    overlay[name] = state.definition;
  }
  // A removed name that another file still defines is not removed.
  report.removed.erase(std::remove_if(report.removed.begin(), report.removed.end(),
                                      [&](const std::string& n) { return overlay.count(n) > 0; }),
                       report.removed.end());
  if (report.changed) store_->ReplaceOverlay(std::move(overlay));
  return report;
}

bool StrategyFiles::Changed() const {
  const std::map<std::string, Seen> present = ListFiles(options_.dir);
  absl::MutexLock lock(&mu_);
  if (present.size() != files_.size()) return true;
  for (const auto& [path, seen] : present) {
    auto it = files_.find(path);
    if (it == files_.end() || it->second.mtime_ns != seen.mtime_ns ||
        it->second.size != seen.size) {
      return true;
    }
  }
  return false;
}

void StrategyFiles::Watch() {
  while (!stop_.WaitForNotificationWithTimeout(options_.poll)) {
    if (!Changed()) continue;
    const Report report = Reload();
    {
      absl::MutexLock lock(&mu_);
      ++watch_reloads_;
    }
    for (const std::string& name : report.loaded) {
      std::fprintf(stderr, "ss2d-brain: strategy '%s' (re)loaded from %s\n", name.c_str(),
                   options_.dir.c_str());
    }
    for (const std::string& name : report.removed) {
      std::fprintf(stderr, "ss2d-brain: strategy '%s' removed (its file is gone)\n", name.c_str());
    }
    for (const StrategyFileError& error : report.errors) {
      std::fprintf(stderr, "ss2d-brain: strategy file rejected: %s\n", error.ToString().c_str());
    }
  }
}

uint64_t StrategyFiles::watch_reloads() const {
  absl::MutexLock lock(&mu_);
  return watch_reloads_;
}

}  // namespace ss2d
