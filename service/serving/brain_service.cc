#include "service/serving/brain_service.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "absl/base/thread_annotations.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;
using SteadyClock = std::chrono::steady_clock;

}  // namespace

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), std::string(status.message()));
}

// One player stream. State changes happen under mu_; every gRPC stream
// operation is issued by Pump(), which runs in one thread at a time (a
// re-entrant call just asks the running one to go round again), never under
// mu_, and never after Finish. Lifetime: refs_ counts gRPC (until OnDone),
// a scheduled executor task, and a running Pump; the last Unref deletes.
class BrainService::Stream final
    : public grpc::ServerBidiReactor<pb::AgentMessage, pb::BrainMessage> {
 public:
  // A non-OK `reject` ends the stream at once with that status.
  Stream(BrainService* service, std::string peer, const absl::Status& reject)
      : service_(service), peer_(std::move(peer)), validator_(service->options_.limits) {
    if (!reject.ok()) {
      absl::MutexLock lock(&mu_);
      FailLocked(reject);
    }
    Pump();  // starts the first read (or finishes)
  }

  void OnReadDone(bool ok) override {
    if (!ok) {  // the client half-closed, or the call is over
      absl::MutexLock lock(&mu_);
      reading_ = false;
      read_closed_ = true;
    } else if (absl::Status status = validator_.Check(read_buffer_); !status.ok()) {
      service_->streams_rejected_.fetch_add(1);
      absl::MutexLock lock(&mu_);
      reading_ = false;
      read_closed_ = true;
      FailLocked(status);
    } else {
      absl::MutexLock lock(&mu_);
      reading_ = false;
      // Nothing is read after a goodbye; the stream ends once it is handled.
      if (read_buffer_.has_goodbye()) read_closed_ = true;
      pending_.push_back({std::move(read_buffer_), SteadyClock::now()});
      read_buffer_.Clear();
    }
    Pump();
  }

  void OnWriteDone(bool ok) override {
    {
      absl::MutexLock lock(&mu_);
      writing_ = false;
      if (!ok) FailLocked(absl::UnavailableError("writing to the stream failed"));
    }
    Pump();
  }

  void OnCancel() override {
    {
      absl::MutexLock lock(&mu_);
      FailLocked(absl::CancelledError("the stream was cancelled"));
    }
    Pump();
  }

  void OnDone() override { Unref(); }

 private:
  struct Queued {
    pb::AgentMessage message;
    SteadyClock::time_point received;
  };

  ~Stream() override { service_->open_streams_.fetch_sub(1); }

  // Ends the stream with `status` (the first failure wins); queued work is
  // dropped.
  void FailLocked(const absl::Status& status) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
    if (!finish_status_.has_value()) finish_status_ = ToGrpcStatus(status);
    pending_.clear();
    outbox_.clear();
  }

  void LogEnd(const grpc::Status& status) {
    std::string who;
    {
      absl::MutexLock lock(&mu_);
      who = attached_.has_value() ? attached_->session->key().ToString() : "(no session)";
    }
    const std::string code =
        absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code()));
    std::fprintf(stderr, "ss2d-brain: stream from %s %s ended: %s: %s\n", peer_.c_str(),
                 who.c_str(), code.c_str(), status.error_message().c_str());
  }

  void Unref() {
    bool last = false;
    {
      absl::MutexLock lock(&mu_);
      last = --refs_ == 0;
    }
    if (!last) return;
    std::optional<SessionRegistry::Attached> attached;
    {
      absl::MutexLock lock(&mu_);
      attached = std::move(attached_);
    }
    // The stream is gone; its session stays for a resume.
    if (attached.has_value()) service_->registry_->Detach(*attached);
    delete this;
  }

  // Starts whatever the state calls for: the next write, the next read, the
  // next task, or Finish.
  void Pump() {
    {
      absl::MutexLock lock(&mu_);
      if (pumping_) {
        repump_ = true;
        return;
      }
      pumping_ = true;
      ++refs_;  // an inline OnDone must not delete us mid-pump
    }
    while (true) {
      bool start_read = false;
      bool start_write = false;
      bool schedule = false;
      std::optional<grpc::Status> finish;
      {
        absl::MutexLock lock(&mu_);
        if (!finish_called_) {
          if (finish_status_.has_value()) {
            if (!writing_) finish = *finish_status_;
          } else {
            if (!writing_ && !outbox_.empty()) {
              write_buffer_ = std::move(outbox_.front());
              outbox_.pop_front();
              writing_ = start_write = true;
            }
            if (!reading_ && !read_closed_ &&
                static_cast<int>(pending_.size()) < service_->options_.max_queued_messages) {
              reading_ = start_read = true;
            }
            if (!task_scheduled_ && !pending_.empty()) {
              task_scheduled_ = schedule = true;
              ++refs_;
            }
            if (read_closed_ && pending_.empty() && !task_scheduled_ && outbox_.empty() &&
                !writing_) {
              finish_status_ = grpc::Status::OK;
              finish = grpc::Status::OK;
            }
          }
          if (finish.has_value()) finish_called_ = true;
        }
      }
      if (start_write) StartWrite(&write_buffer_);
      if (start_read) StartRead(&read_buffer_);
      if (schedule) service_->executor_->Submit([this] { RunNext(); });
      if (finish.has_value()) {
        if (!finish->ok() && service_->options_.log_stream_errors) LogEnd(*finish);
        Finish(*std::move(finish));
      }

      absl::MutexLock lock(&mu_);
      if (!repump_) {
        pumping_ = false;
        break;
      }
      repump_ = false;
    }
    Unref();
  }

  // On the executor: handles the oldest queued message.
  void RunNext() {
    std::optional<Queued> next;
    std::optional<SessionRegistry::Attached> attached;
    {
      absl::MutexLock lock(&mu_);
      if (!finish_status_.has_value() && !pending_.empty()) {
        next = std::move(pending_.front());
        pending_.pop_front();
      }
      attached = attached_;
    }
    absl::StatusOr<pb::BrainMessage> reply;
    if (next.has_value()) reply = Handle(*next, attached);
    {
      absl::MutexLock lock(&mu_);
      task_scheduled_ = false;
      if (next.has_value()) {
        if (!reply.ok()) {
          FailLocked(reply.status());
        } else if (!finish_status_.has_value() &&
                   reply->body_case() != pb::BrainMessage::BODY_NOT_SET) {
          outbox_.push_back(*std::move(reply));
        }
      }
    }
    Pump();
    Unref();
  }

  // A reply to send (or an empty one for nothing to send), or why the stream
  // must end.
  absl::StatusOr<pb::BrainMessage> Handle(const Queued& queued,
                                          std::optional<SessionRegistry::Attached>& attached) {
    pb::BrainMessage reply;
    const pb::AgentMessage& message = queued.message;
    switch (message.body_case()) {
      case pb::AgentMessage::kHello: {
        absl::StatusOr<SessionRegistry::Attached> joined =
            service_->registry_->Attach(message.hello());
        if (!joined.ok()) return joined.status();
        pb::HelloAck* ack = reply.mutable_hello_ack();
        ack->set_session_id(joined->session->id());
        ack->set_resumed(joined->resumed);
        ack->set_strategy(joined->session->strategy_name());
        absl::MutexLock lock(&mu_);
        attached_ = *std::move(joined);
        return reply;
      }
      case pb::AgentMessage::kDecision: {
        if (!attached.has_value()) {  // the validator makes this unreachable
          return absl::FailedPreconditionError("decision before the session was set up");
        }
        absl::StatusOr<pb::Decision> decision = attached->session->Decide(
            attached->token, message.decision(), queued.received, service_->options_.timing);
        if (!decision.ok()) return decision.status();
        *reply.mutable_decision() = *std::move(decision);
        service_->decisions_answered_.fetch_add(1);
        return reply;
      }
      case pb::AgentMessage::kGoodbye: {
        if (attached.has_value()) service_->registry_->Remove(*attached);
        return reply;
      }
      case pb::AgentMessage::BODY_NOT_SET:
        break;
    }
    return absl::InvalidArgumentError("message has no body");
  }

  BrainService* const service_;
  const std::string peer_;

  // Read path only (one read outstanding at a time).
  pb::AgentMessage read_buffer_;
  StreamValidator validator_;
  // Stable while a write is outstanding (only Pump touches it).
  pb::BrainMessage write_buffer_;

  absl::Mutex mu_;
  int refs_ ABSL_GUARDED_BY(mu_) = 1;  // gRPC's, released in OnDone
  bool pumping_ ABSL_GUARDED_BY(mu_) = false;
  bool repump_ ABSL_GUARDED_BY(mu_) = false;
  bool reading_ ABSL_GUARDED_BY(mu_) = false;
  bool read_closed_ ABSL_GUARDED_BY(mu_) = false;
  bool writing_ ABSL_GUARDED_BY(mu_) = false;
  bool task_scheduled_ ABSL_GUARDED_BY(mu_) = false;
  bool finish_called_ ABSL_GUARDED_BY(mu_) = false;
  std::optional<grpc::Status> finish_status_ ABSL_GUARDED_BY(mu_);
  std::deque<Queued> pending_ ABSL_GUARDED_BY(mu_);
  std::deque<pb::BrainMessage> outbox_ ABSL_GUARDED_BY(mu_);
  std::optional<SessionRegistry::Attached> attached_ ABSL_GUARDED_BY(mu_);
};

BrainService::BrainService(Options options, SessionRegistry* registry, Executor* executor)
    : options_(std::move(options)), registry_(registry), executor_(executor) {}

grpc::ServerBidiReactor<pb::AgentMessage, pb::BrainMessage>* BrainService::Play(
    grpc::CallbackServerContext* context) {
  // Counted here, released by ~Stream.
  const int64_t open = open_streams_.fetch_add(1) + 1;
  absl::Status reject;
  if (open > options_.max_open_streams) {
    reject = absl::ResourceExhaustedError(absl::StrCat("too many open streams: ", open - 1,
                                                       " of at most ", options_.max_open_streams));
  }
  return new Stream(this, context->peer(), reject);
}

}  // namespace ss2d::serving
