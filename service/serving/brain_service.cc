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

int64_t Micros(SteadyClock::duration d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
}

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
    const SteadyClock::time_point read_at = SteadyClock::now();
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
      pending_.push_back({std::move(read_buffer_), read_at, Micros(SteadyClock::now() - read_at)});
      read_buffer_.Clear();
    }
    Pump();
  }

  void OnWriteDone(bool ok) override {
    std::optional<InFlight> written;
    {
      absl::MutexLock lock(&mu_);
      writing_ = false;
      written = std::move(in_flight_);
      in_flight_.reset();
      if (!ok) FailLocked(absl::UnavailableError("writing to the stream failed"));
    }
    if (ok && written.has_value()) Record(*std::move(written));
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
    // When its read completed.
    SteadyClock::time_point received;
    int64_t validate_us = 0;
  };

  // A decision on its way out, measured until its write is done.
  struct InFlight {
    DecisionProfile profile;
    SteadyClock::time_point received;
    SteadyClock::time_point built;
    SteadyClock::time_point write_started;
    std::shared_ptr<StageHistograms> session_metrics;
    std::shared_ptr<StageHistograms> series_metrics;
    TraceRecord trace;  // filled only when there is a trace
  };

  struct Outgoing {
    pb::BrainMessage message;
    std::optional<InFlight> decision;
  };

  ~Stream() override { service_->open_streams_.fetch_sub(1); }

  // Ends the stream with `status` (the first failure wins); queued work is
  // dropped.
  void FailLocked(const absl::Status& status) ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
    if (!finish_status_.has_value()) finish_status_ = ToGrpcStatus(status);
    pending_.clear();
    outbox_.clear();
  }

  // A decision's answer was written: its last stages, then the histograms
  // and the trace.
  void Record(InFlight done) {
    const SteadyClock::time_point now = SteadyClock::now();
    done.profile[Stage::kSendWait] = Micros(done.write_started - done.built);
    done.profile[Stage::kWrite] = Micros(now - done.write_started);
    done.profile[Stage::kTotal] = Micros(now - done.received);
    if (done.session_metrics != nullptr) done.session_metrics->Record(done.profile);
    if (done.series_metrics != nullptr) done.series_metrics->Record(done.profile);
    if (service_->trace_ != nullptr) {
      done.trace.profile = done.profile;
      service_->trace_->Write(done.trace);
    }
  }

  // The stream ends with an error: counted by code, and against its session
  // and series.
  void CountError(const grpc::Status& status) {
    if (service_->metrics_ == nullptr) return;
    service_->metrics_->CountStreamError(
        absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code())));
    absl::MutexLock lock(&mu_);
    if (attached_.has_value()) attached_->session->metrics()->CountError();
    if (series_ != nullptr) series_->CountError();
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
              write_buffer_ = std::move(outbox_.front().message);
              in_flight_ = std::move(outbox_.front().decision);
              if (in_flight_.has_value()) in_flight_->write_started = SteadyClock::now();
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
      if (schedule) {
        if (service_->options_.inline_decisions) {
          RunNext();  // its own Pump sees pumping_ and asks us to repump
        } else {
          service_->executor_->Submit([this] { RunNext(); });
        }
      }
      if (finish.has_value()) {
        if (!finish->ok()) {
          CountError(*finish);
          if (service_->options_.log_stream_errors) LogEnd(*finish);
        }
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

  // On the executor (or inline, Options::inline_decisions): handles the
  // oldest queued message.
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
    absl::StatusOr<Outgoing> reply;
    if (next.has_value()) reply = Handle(*next, attached);
    {
      absl::MutexLock lock(&mu_);
      task_scheduled_ = false;
      if (next.has_value()) {
        if (!reply.ok()) {
          FailLocked(reply.status());
        } else if (!finish_status_.has_value() &&
                   reply->message.body_case() != pb::BrainMessage::BODY_NOT_SET) {
          outbox_.push_back(*std::move(reply));
        }
      }
    }
    Pump();
    Unref();
  }

  // A reply to send (or an empty one for nothing to send), or why the stream
  // must end.
  absl::StatusOr<Outgoing> Handle(const Queued& queued,
                                  std::optional<SessionRegistry::Attached>& attached) {
    Outgoing out;
    pb::BrainMessage& reply = out.message;
    const pb::AgentMessage& message = queued.message;
    switch (message.body_case()) {
      case pb::AgentMessage::kHello: {
        absl::StatusOr<SessionRegistry::Attached> joined =
            service_->registry_->Attach(message.hello());
        if (!joined.ok()) return joined.status();
        pb::HelloAck* ack = reply.mutable_hello_ack();
        ack->set_session_id(joined->session->id());
        ack->set_resumed(joined->resumed);
        const std::string strategy = joined->session->strategy_name();
        ack->set_strategy(strategy);
        std::shared_ptr<StageHistograms> series = SeriesFor(joined->session->key(), strategy);
        absl::MutexLock lock(&mu_);
        attached_ = *std::move(joined);
        series_ = std::move(series);
        series_strategy_ = strategy;
        return out;
      }
      case pb::AgentMessage::kDecision: {
        if (!attached.has_value()) {  // the validator makes this unreachable
          return absl::FailedPreconditionError("decision before the session was set up");
        }
        const Session& session = *attached->session;
        DecisionInfo info;
        absl::StatusOr<pb::Decision> decision = attached->session->Decide(
            attached->token, message.decision(), queued.received, service_->options_.timing, &info);
        if (!decision.ok()) return decision.status();
        const SteadyClock::time_point built = SteadyClock::now();
        pb::DecisionTimings* timings = decision->mutable_timings();
        timings->set_validate_us(queued.validate_us);
        if (service_->metrics_ != nullptr || service_->trace_ != nullptr) {
          InFlight& flight = out.decision.emplace();
          flight.received = queued.received;
          flight.built = built;
          DecisionProfile& p = flight.profile;
          p[Stage::kValidate] = timings->validate_us();
          p[Stage::kQueued] = timings->queued_us();
          p[Stage::kWorldUpdate] = timings->world_update_us();
          p[Stage::kDecide] = timings->decide_us();
          p[Stage::kReply] = timings->reply_us();
          p[Stage::kNodes] = timings->nodes_expanded();
          p[Stage::kDepth] = timings->depth_reached();
          p[Stage::kSearch] = timings->search_us();
          flight.session_metrics = session.metrics();
          flight.series_metrics = CurrentSeries(session.key(), info.strategy);
          if (service_->trace_ != nullptr) {
            TraceRecord& t = flight.trace;
            t.received = absl::Now() - absl::FromChrono(built - queued.received);
            t.session_id = session.id();
            t.match_id = session.key().match_id;
            t.team = session.key().team_name;
            t.unum = session.key().unum;
            t.strategy = info.strategy;
            t.cycle = message.decision().cycle();
            t.sequence = message.decision().sequence();
          }
        }
        *reply.mutable_decision() = *std::move(decision);
        service_->decisions_answered_.fetch_add(1);
        return out;
      }
      case pb::AgentMessage::kGoodbye: {
        if (attached.has_value()) service_->registry_->Remove(*attached);
        return out;
      }
      case pb::AgentMessage::BODY_NOT_SET:
        break;
    }
    return absl::InvalidArgumentError("message has no body");
  }

  std::shared_ptr<StageHistograms> SeriesFor(const SessionKey& key, const std::string& strategy) {
    if (service_->metrics_ == nullptr) return nullptr;
    return service_->metrics_->Series({key.match_id, key.team_name, strategy});
  }

  // The series of this stream's decisions: the one found at the Hello, or a
  // new one when the session's strategy has changed since.
  std::shared_ptr<StageHistograms> CurrentSeries(const SessionKey& key,
                                                 const std::string& strategy) {
    {
      absl::MutexLock lock(&mu_);
      if (strategy == series_strategy_) return series_;
    }
    std::shared_ptr<StageHistograms> series = SeriesFor(key, strategy);
    absl::MutexLock lock(&mu_);
    series_ = series;
    series_strategy_ = strategy;
    return series;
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
  std::deque<Outgoing> outbox_ ABSL_GUARDED_BY(mu_);
  // The decision whose answer is being written.
  std::optional<InFlight> in_flight_ ABSL_GUARDED_BY(mu_);
  std::optional<SessionRegistry::Attached> attached_ ABSL_GUARDED_BY(mu_);
  std::shared_ptr<StageHistograms> series_ ABSL_GUARDED_BY(mu_);
  std::string series_strategy_ ABSL_GUARDED_BY(mu_);
};

BrainService::BrainService(Options options, SessionRegistry* registry, Executor* executor,
                           MetricsRegistry* metrics, DecisionTraceWriter* trace)
    : options_(std::move(options)),
      registry_(registry),
      executor_(executor),
      metrics_(metrics),
      trace_(trace) {}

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
