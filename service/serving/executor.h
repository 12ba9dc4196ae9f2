// Executor: a fixed pool of worker threads running submitted tasks in FIFO
// order. The brain's decisions run here, never on gRPC's threads.
//
// Thread-safe. The destructor stops taking work, runs what is queued and
// joins the workers.
#ifndef SS2D_SERVICE_SERVING_EXECUTOR_H_
#define SS2D_SERVICE_SERVING_EXECUTOR_H_

#include <deque>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/functional/any_invocable.h"
#include "absl/synchronization/mutex.h"

namespace ss2d::serving {

class Executor {
 public:
  // `workers` < 1 is taken as 1.
  explicit Executor(int workers);
  ~Executor();

  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  void Submit(absl::AnyInvocable<void() &&> task) ABSL_LOCKS_EXCLUDED(mu_);
  int workers() const { return static_cast<int>(threads_.size()); }

 private:
  void WorkLoop() ABSL_LOCKS_EXCLUDED(mu_);

  absl::Mutex mu_;
  std::deque<absl::AnyInvocable<void() &&>> tasks_ ABSL_GUARDED_BY(mu_);
  bool stopping_ ABSL_GUARDED_BY(mu_) = false;
  std::vector<std::thread> threads_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_EXECUTOR_H_
