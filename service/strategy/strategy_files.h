// StrategyFiles: the strategy files of one directory (*.textproto, see
// proto/ss2d/brain/v1/strategy.proto) loaded into a StrategyStore's
// overlay, on demand (Reload) and when they change (a polling thread).
//
// Reload reads every *.textproto of the directory (sorted by file name),
// re-parsing only files whose size or modification time changed. A file
// that parses and validates replaces the definition it had before (so
// sessions playing it rebuild at their next decision); a file that does not
// is reported (FILE:LINE:COL, field, reason) and the definition it had
// before stays in use -- a new invalid file loads nothing. Two files with
// one name: the later file (by file name) is rejected. A deleted file
// removes its name (a compiled-in definition of that name shows again).
// The overlay is replaced in one step (StrategyStore::ReplaceOverlay).
//
// Thread-safe: Reload serializes on a mutex; the watcher thread calls
// Reload every `poll` when something changed and stops in the destructor.
#ifndef SS2D_SERVICE_STRATEGY_STRATEGY_FILES_H_
#define SS2D_SERVICE_STRATEGY_STRATEGY_FILES_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "service/strategy/strategy_spec.h"
#include "service/strategy/strategy_store.h"

namespace ss2d {

class StrategyFiles {
 public:
  struct Options {
    std::string dir;
    // How often the watcher looks at the files; zero: no watcher.
    absl::Duration poll = absl::Seconds(2);
  };

  // What a Reload did.
  struct Report {
    // Names loaded from new or changed files.
    std::vector<std::string> loaded;
    // Names whose file is gone.
    std::vector<std::string> removed;
    // Rejected files (their previous definitions stay).
    std::vector<StrategyFileError> errors;
    // The overlay changed (the store's version moved).
    bool changed = false;
  };

  // Loads the directory once; NOT_FOUND if it is not a readable directory.
  // Errors in single files do not fail it (see initial_report()). Starts
  // the watcher when options.poll > 0.
  static absl::StatusOr<std::unique_ptr<StrategyFiles>> Open(Options options,
                                                             std::shared_ptr<StrategyStore> store);
  // Open(), then one line on stderr per rejected file: "<program>: strategy
  // file rejected: FILE:LINE:COL ..." (a bad file does not stop the caller).
  static absl::StatusOr<std::unique_ptr<StrategyFiles>> OpenReportingRejects(
      Options options, std::shared_ptr<StrategyStore> store, const std::string& program);
  ~StrategyFiles();

  StrategyFiles(const StrategyFiles&) = delete;
  StrategyFiles& operator=(const StrategyFiles&) = delete;

  Report Reload() ABSL_LOCKS_EXCLUDED(mu_);
  const Report& initial_report() const { return initial_report_; }
  const std::string& dir() const { return options_.dir; }
  // Reloads done by the watcher that found a change.
  uint64_t watch_reloads() const;

 private:
  struct FileState {
    int64_t mtime_ns = -1;
    int64_t size = -1;
    // The last definition this file gave (null: it never validated).
    std::shared_ptr<const StrategyDefinition> definition;
    // Its errors at the last read (empty: valid).
    std::vector<StrategyFileError> errors;
  };

  StrategyFiles(Options options, std::shared_ptr<StrategyStore> store);
  // Something in the directory changed since the last Reload.
  bool Changed() const ABSL_LOCKS_EXCLUDED(mu_);
  void Watch();

  const Options options_;
  const std::shared_ptr<StrategyStore> store_;
  Report initial_report_;

  mutable absl::Mutex mu_;
  std::map<std::string, FileState> files_ ABSL_GUARDED_BY(mu_);
  uint64_t watch_reloads_ ABSL_GUARDED_BY(mu_) = 0;

  absl::Notification stop_;
  std::thread watcher_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_STRATEGY_STRATEGY_FILES_H_
