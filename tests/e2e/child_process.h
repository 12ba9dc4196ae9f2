// ChildProcess: starts a program with its stdout/stderr in files and stops
// it by its pid (never by name). The destructor SIGKILLs and reaps a child
// that is still running, so a failing test leaves nothing behind.
// Not thread-safe.
#ifndef SS2D_TESTS_E2E_CHILD_PROCESS_H_
#define SS2D_TESTS_E2E_CHILD_PROCESS_H_

#include <sys/types.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ss2d::e2e {

class ChildProcess {
 public:
  // argv[0] is the program's path. Empty paths keep the test's own streams.
  static absl::StatusOr<std::unique_ptr<ChildProcess>> Spawn(const std::vector<std::string>& argv,
                                                             const std::string& stdout_path,
                                                             const std::string& stderr_path);
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  // The exit code (128 + signal when killed) once it ended within
  // timeout_ms; nullopt while it still runs.
  std::optional<int> WaitFor(int timeout_ms);
  void Signal(int signal_number);
  bool running() const { return !exit_code_.has_value(); }

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  std::optional<int> exit_code_;
};

std::string ReadFile(const std::string& path);
// A fresh directory under $TMPDIR (or /tmp) for one test's files.
std::string MakeTempDir(const std::string& prefix);

// Starts build/bin/ss2d-brain on 127.0.0.1:`port` (0 = any) and waits until
// it wrote its port file. `*port` is set to the bound port. `extra_flags`
// are appended to its command line.
absl::StatusOr<std::unique_ptr<ChildProcess>> StartBrain(
    const std::string& dir, int* port, const std::vector<std::string>& extra_flags = {});

}  // namespace ss2d::e2e

#endif  // SS2D_TESTS_E2E_CHILD_PROCESS_H_
