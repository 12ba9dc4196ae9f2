#include "client-agent/runtime/brain_client.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <utility>

#include "absl/strings/str_cat.h"
#include "client-agent/runtime/log.h"
#include "grpcpp/grpcpp.h"

namespace ss2d::agent {

using brain::v1::AgentMessage;
using brain::v1::BrainMessage;
using brain::v1::Decision;
using brain::v1::DecisionRequest;

namespace {

// A bounded outbox: a brain that stops reading must not make the proxy
// buffer without limit; old requests are useless anyway.
constexpr size_t kMaxOutbox = 8;
constexpr size_t kMaxInbox = 8;
// How long opening a stream (call started, Hello written) may take.
constexpr int kOpenTimeoutMs = 2000;
// How long a Goodbye may take before the stream is cancelled.
constexpr int kGoodbyeTimeoutMs = 300;
// The background thread's wait steps (Shutdown stays prompt).
constexpr int kStepMs = 50;

// The completion-queue tags of a stream's operations.
enum class Op : intptr_t { kRead = 1, kWrite, kWritesDone, kFinish };

void* TagOf(Op op) { return reinterpret_cast<void*>(static_cast<intptr_t>(op)); }
Op OpOf(void* tag) { return static_cast<Op>(reinterpret_cast<intptr_t>(tag)); }

gpr_timespec ToGpr(BrainClient::Clock::time_point deadline) {
  const int64_t us =
      std::chrono::duration_cast<std::chrono::microseconds>(deadline - BrainClient::Clock::now())
          .count();
  return gpr_time_add(gpr_now(GPR_CLOCK_MONOTONIC),
                      gpr_time_from_micros(std::max<int64_t>(us, 0), GPR_TIMESPAN));
}

}  // namespace

// One PlayerSession call on its own completion queue. Members are destroyed
// in reverse order: the call, then its context, then the queue.
struct BrainClient::Stream {
  grpc::CompletionQueue cq;
  grpc::ClientContext context;
  std::unique_ptr<grpc::ClientAsyncReaderWriter<AgentMessage, BrainMessage>> call;
  uint64_t id = 0;
  BrainMessage incoming;  // the pending Read's target
  std::deque<AgentMessage> outbox;
  std::deque<Decision> inbox;
  bool read_pending = false;
  bool write_pending = false;
  bool writes_done_pending = false;
  bool finish_pending = false;
  bool broken = false;       // an operation failed, or the stream is closing
  bool reads_ended = false;  // a Read failed: the brain closed its side
  grpc::Status status;       // Finish's

  bool AnyPending() const {
    return read_pending || write_pending || writes_done_pending || finish_pending;
  }
  void StartWrite(const AgentMessage& message) {
    call->Write(message, TagOf(Op::kWrite));
    write_pending = true;
  }
  void StartRead() {
    call->Read(&incoming, TagOf(Op::kRead));
    read_pending = true;
  }
};

BrainClient::BrainClient(BrainClientOptions options) : options_(std::move(options)) {
  thread_ = std::thread([this] { Run(); });
}

BrainClient::~BrainClient() { Shutdown("proxy exiting"); }

void BrainClient::Shutdown(const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!stopping_) {
      stopping_ = true;
      goodbye_reason_ = reason;
    }
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void BrainClient::SetHello(const brain::v1::Hello& hello) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    hello_ = hello;
  }
  cv_.notify_all();
}

void BrainClient::AddChange(const brain::v1::ChangePlayerType& change) {
  std::lock_guard<std::mutex> lock(mu_);
  if (hello_) *hello_->mutable_init()->add_changes() = change;
}

bool BrainClient::live() const {
  std::lock_guard<std::mutex> lock(mu_);
  return live_;
}

BrainCounters BrainClient::counters() const {
  std::lock_guard<std::mutex> lock(mu_);
  return counters_;
}

void BrainClient::MarkBroken(Stream& stream) {
  if (stream.broken) return;
  stream.broken = true;
  {
    std::lock_guard<std::mutex> lock(mu_);
    live_ = false;
  }
  cv_.notify_all();
}

void BrainClient::Handle(Stream& stream, void* tag, bool ok) {
  switch (OpOf(tag)) {
    case Op::kRead:
      stream.read_pending = false;
      if (!ok) {
        stream.reads_ended = true;
        MarkBroken(stream);
        break;
      }
      if (stream.incoming.has_decision()) {
        stream.inbox.push_back(std::move(*stream.incoming.mutable_decision()));
        if (stream.inbox.size() > kMaxInbox) {
          stream.inbox.pop_front();
          std::lock_guard<std::mutex> lock(mu_);
          ++counters_.late_dropped;
        }
      } else if (stream.incoming.has_hello_ack()) {
        const brain::v1::HelloAck& ack = stream.incoming.hello_ack();
        if (ack.resumed()) {
          std::lock_guard<std::mutex> lock(mu_);
          ++counters_.resumed_acks;
        }
        Log(LogLevel::kDebug,
            absl::StrCat("hello ack: session ", ack.session_id(), " resumed=", ack.resumed()));
      }
      // Reads go on while the stream closes: the Goodbye waits for the end.
      stream.StartRead();
      break;
    case Op::kWrite:
      stream.write_pending = false;
      if (!ok) {
        MarkBroken(stream);
      } else if (!stream.broken && !stream.outbox.empty()) {
        stream.StartWrite(stream.outbox.front());
        stream.outbox.pop_front();
      }
      break;
    case Op::kWritesDone:
      stream.writes_done_pending = false;
      break;
    case Op::kFinish:
      stream.finish_pending = false;
      break;
  }
}

void BrainClient::Drain(Stream& stream) {
  void* tag = nullptr;
  bool ok = false;
  while (stream.cq.AsyncNext(&tag, &ok, gpr_inf_past(GPR_CLOCK_MONOTONIC)) ==
         grpc::CompletionQueue::GOT_EVENT) {
    Handle(stream, tag, ok);
  }
}

BrainClient::Ticket BrainClient::Submit(DecisionRequest request) {
  Ticket ticket;
  std::unique_lock<std::timed_mutex> stream_lock(stream_mu_, std::try_to_lock);
  if (!stream_lock.owns_lock() || !stream_) return ticket;  // opening or closing
  Stream& stream = *stream_;
  Drain(stream);
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!live_ || stopping_ || stream.broken) return ticket;
    ticket.sent = true;
    ticket.stream = stream.id;
    ticket.sequence = next_sequence_++;
  }
  request.set_sequence(ticket.sequence);
  AgentMessage message;
  *message.mutable_decision() = std::move(request);
  if (!stream.write_pending) {
    stream.StartWrite(message);  // serializes the message now
  } else {
    stream.outbox.push_back(std::move(message));
    while (stream.outbox.size() > kMaxOutbox) stream.outbox.pop_front();
  }
  return ticket;
}

std::optional<Decision> BrainClient::Await(const Ticket& ticket, Clock::time_point deadline) {
  if (!ticket.sent) return std::nullopt;
  std::unique_lock<std::timed_mutex> stream_lock(stream_mu_, std::defer_lock);
  if (!stream_lock.try_lock_until(deadline)) return std::nullopt;
  if (!stream_ || stream_->id != ticket.stream) return std::nullopt;
  Stream& stream = *stream_;
  const gpr_timespec gpr_deadline = ToGpr(deadline);
  while (true) {
    while (!stream.inbox.empty()) {
      Decision decision = std::move(stream.inbox.front());
      stream.inbox.pop_front();
      if (decision.sequence() == ticket.sequence) return decision;
      if (decision.sequence() > ticket.sequence) {
        // From the future: cannot happen with a correct brain; keep it out.
        Log(LogLevel::kWarning,
            absl::StrCat("brain answered unknown sequence ", decision.sequence(), " (awaiting ",
                         ticket.sequence, ")"));
      }
      std::lock_guard<std::mutex> lock(mu_);
      ++counters_.late_dropped;
    }
    if (stream.broken) return std::nullopt;
    void* tag = nullptr;
    bool ok = false;
    if (stream.cq.AsyncNext(&tag, &ok, gpr_deadline) != grpc::CompletionQueue::GOT_EVENT) {
      return std::nullopt;
    }
    Handle(stream, tag, ok);
  }
}

bool BrainClient::SleepOrStop(int ms) {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait_for(lock, std::chrono::milliseconds(ms), [this] { return stopping_; });
  return stopping_;
}

void BrainClient::Run() {
  int backoff_ms = options_.min_backoff_ms;
  grpc::ChannelArguments args;
  // Reconnect quickly when the brain comes back (gRPC's default backoff
  // grows to minutes).
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, options_.min_backoff_ms);
  args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, options_.min_backoff_ms);
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, options_.max_backoff_ms);
  // No bandwidth-delay probing: on a stream of small messages every cycle
  // its pings are extra writes and wake-ups on both ends.
  args.SetInt(GRPC_ARG_HTTP2_BDP_PROBE, 0);
  std::shared_ptr<grpc::Channel> channel;
  bool first_failure_logged = false;
  while (true) {
    if (!channel) {
      channel =
          grpc::CreateCustomChannel(options_.target, grpc::InsecureChannelCredentials(), args);
    }
    // Wait for the connection in short steps so Shutdown() stays prompt.
    bool connected = false;
    const auto give_up = Clock::now() + std::chrono::milliseconds(backoff_ms);
    while (!connected && Clock::now() < give_up) {
      connected = channel->WaitForConnected(
          gpr_time_add(gpr_now(GPR_CLOCK_MONOTONIC), gpr_time_from_millis(kStepMs, GPR_TIMESPAN)));
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) return;
    }
    if (!connected) {
      if (!first_failure_logged) {
        Log(LogLevel::kInfo,
            absl::StrCat("brain at ", options_.target, " not reachable yet; using the fallback"));
        first_failure_logged = true;
      }
      backoff_ms = std::min(backoff_ms * 2, options_.max_backoff_ms);
      continue;
    }
    {
      // Connected early (while the server handshake runs); the stream opens
      // once the Hello is known.
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || hello_.has_value(); });
      if (stopping_) return;
    }
    const bool was_live = RunStream(channel);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stopping_) return;
    }
    if (was_live) {
      backoff_ms = options_.min_backoff_ms;
      first_failure_logged = false;
    } else {
      backoff_ms = std::min(backoff_ms * 2, options_.max_backoff_ms);
    }
    if (SleepOrStop(backoff_ms)) return;
  }
}

bool BrainClient::RunStream(const std::shared_ptr<grpc::Channel>& channel) {
  auto stub = brain::v1::PlayerSession::NewStub(channel);
  uint64_t my_stream = 0;
  {
    std::lock_guard<std::timed_mutex> stream_lock(stream_mu_);
    auto stream = std::make_unique<Stream>();
    AgentMessage hello;
    {
      std::lock_guard<std::mutex> lock(mu_);
      *hello.mutable_hello() = *hello_;
    }
    // Corked: the call's metadata goes out with the Hello, and StartCall
    // queues no operation of its own (it would share the write's slot).
    stream->context.set_initial_metadata_corked(true);
    stream->call = stub->PrepareAsyncPlay(&stream->context, &stream->cq);
    stream->call->StartCall(nullptr);
    stream->StartWrite(hello);
    stream->StartRead();
    // Until the Hello is written.
    const auto give_up = Clock::now() + std::chrono::milliseconds(kOpenTimeoutMs);
    bool stopping = false;
    while (stream->write_pending && !stream->broken && !stopping && Clock::now() < give_up) {
      void* tag = nullptr;
      bool ok = false;
      if (stream->cq.AsyncNext(&tag, &ok,
                               ToGpr(Clock::now() + std::chrono::milliseconds(kStepMs))) ==
          grpc::CompletionQueue::GOT_EVENT) {
        Handle(*stream, tag, ok);
      }
      std::lock_guard<std::mutex> lock(mu_);
      stopping = stopping_;
    }
    if (stream->write_pending || stream->broken || stopping) {
      CloseStream(*stream, /*say_goodbye=*/false);
      if (!stopping) {
        Log(LogLevel::kInfo,
            absl::StrCat("brain stream failed to open: ", stream->status.error_message()));
      }
      return false;
    }
    std::lock_guard<std::mutex> lock(mu_);
    my_stream = ++stream_id_;
    stream->id = my_stream;
    next_sequence_ = 1;
    live_ = true;
    ++counters_.streams_opened;
    if (counters_.streams_opened > 1) ++counters_.reconnects;
    stream_ = std::move(stream);
  }
  Log(LogLevel::kInfo, absl::StrCat("brain session ", my_stream == 1 ? "opened" : "resumed", " at ",
                                    options_.target, " (stream ", my_stream, ")"));

  // The caller's thread drives the stream now; wait until it breaks or the
  // client stops.
  bool say_goodbye = false;
  {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [this] { return stopping_ || !live_; });
    say_goodbye = stopping_ && live_;
    live_ = false;
  }
  std::unique_ptr<Stream> stream;
  {
    std::lock_guard<std::timed_mutex> stream_lock(stream_mu_);
    stream = std::move(stream_);
  }
  CloseStream(*stream, say_goodbye);
  if (!say_goodbye) {
    Log(LogLevel::kWarning,
        absl::StrCat("brain stream ", my_stream, " ended (", stream->status.error_code(), ": ",
                     stream->status.error_message(), "); using the fallback until it is back"));
  }
  return true;
}

void BrainClient::CloseStream(Stream& stream, bool say_goodbye) {
  void* tag = nullptr;
  bool ok = false;
  auto step_until = [&](Clock::time_point until) {
    if (stream.cq.AsyncNext(&tag, &ok, ToGpr(until)) == grpc::CompletionQueue::GOT_EVENT) {
      Handle(stream, tag, ok);
    }
  };
  const bool was_broken = stream.broken;
  stream.broken = true;  // no new writes from here on
  stream.outbox.clear();
  if (say_goodbye && !was_broken) {
    const auto until = Clock::now() + std::chrono::milliseconds(kGoodbyeTimeoutMs);
    while (stream.write_pending && Clock::now() < until) step_until(until);
    if (!stream.write_pending) {
      AgentMessage goodbye;
      {
        std::lock_guard<std::mutex> lock(mu_);
        goodbye.mutable_goodbye()->set_reason(goodbye_reason_);
      }
      stream.StartWrite(goodbye);
      while (stream.write_pending && Clock::now() < until) step_until(until);
      if (!stream.write_pending) {
        stream.call->WritesDone(TagOf(Op::kWritesDone));
        stream.writes_done_pending = true;
      }
      // Give the brain a moment to close its side, then cancel.
      while (!stream.reads_ended && Clock::now() < until) step_until(until);
    }
  }
  // When the brain ended the call (its reads ended), its status is known and
  // the other operations end by themselves; otherwise cancel it. Every
  // operation fails promptly once cancelled. Finish after the reads.
  bool cancelled = false;
  const auto cancel_at = Clock::now() + std::chrono::milliseconds(kGoodbyeTimeoutMs);
  while (true) {
    if (!cancelled && (!stream.reads_ended || Clock::now() >= cancel_at)) {
      stream.context.TryCancel();
      cancelled = true;
    }
    if (!stream.read_pending && !stream.write_pending && !stream.writes_done_pending) break;
    step_until(cancelled ? Clock::now() + std::chrono::seconds(1) : cancel_at);
  }
  stream.call->Finish(&stream.status, TagOf(Op::kFinish));
  stream.finish_pending = true;
  while (stream.AnyPending()) step_until(Clock::now() + std::chrono::seconds(1));
  stream.cq.Shutdown();
  while (stream.cq.Next(&tag, &ok)) {
  }
}

}  // namespace ss2d::agent
