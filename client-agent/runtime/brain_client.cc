#include "client-agent/runtime/brain_client.h"

#include <algorithm>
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

}  // namespace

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
  NotifyAll();
  if (thread_.joinable()) thread_.join();
}

void BrainClient::SetHello(const brain::v1::Hello& hello) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    hello_ = hello;
  }
  NotifyAll();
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

BrainClient::Ticket BrainClient::Submit(DecisionRequest request) {
  Ticket ticket;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!live_ || stopping_) return ticket;
    ticket.sent = true;
    ticket.stream = stream_id_;
    ticket.sequence = next_sequence_++;
    request.set_sequence(ticket.sequence);
    AgentMessage message;
    *message.mutable_decision() = std::move(request);
    outbox_.push_back(std::move(message));
    while (outbox_.size() > kMaxOutbox) outbox_.pop_front();
  }
  cv_.notify_all();
  return ticket;
}

std::optional<Decision> BrainClient::Await(const Ticket& ticket, Clock::time_point deadline) {
  if (!ticket.sent) return std::nullopt;
  std::unique_lock<std::mutex> lock(mu_);
  while (true) {
    while (!inbox_.empty()) {
      auto [stream, decision] = std::move(inbox_.front());
      inbox_.pop_front();
      if (stream == ticket.stream && decision.sequence() == ticket.sequence) return decision;
      if (stream == ticket.stream && decision.sequence() > ticket.sequence) {
        // From the future: cannot happen with a correct brain; keep it out.
        Log(LogLevel::kWarning,
            absl::StrCat("brain answered unknown sequence ", decision.sequence(), " (awaiting ",
                         ticket.sequence, ")"));
      }
      ++counters_.late_dropped;
    }
    if (stopping_ || !live_ || stream_id_ != ticket.stream) return std::nullopt;
    if (decision_cv_.wait_until(lock, deadline) == std::cv_status::timeout && inbox_.empty()) {
      return std::nullopt;
    }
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
          gpr_time_add(gpr_now(GPR_CLOCK_MONOTONIC), gpr_time_from_millis(50, GPR_TIMESPAN)));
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
  grpc::ClientContext context;
  std::unique_ptr<grpc::ClientReaderWriter<AgentMessage, BrainMessage>> stream =
      stub->Play(&context);
  AgentMessage hello;
  {
    std::lock_guard<std::mutex> lock(mu_);
    *hello.mutable_hello() = *hello_;
  }
  if (!stream->Write(hello)) {
    context.TryCancel();
    grpc::Status status = stream->Finish();
    Log(LogLevel::kInfo, absl::StrCat("brain stream failed to open: ", status.error_message()));
    return false;
  }
  uint64_t my_stream = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    my_stream = ++stream_id_;
    next_sequence_ = 1;
    outbox_.clear();
    inbox_.clear();
    live_ = true;
    ++counters_.streams_opened;
    if (counters_.streams_opened > 1) ++counters_.reconnects;
  }
  Log(LogLevel::kInfo, absl::StrCat("brain session ", my_stream == 1 ? "opened" : "resumed", " at ",
                                    options_.target, " (stream ", my_stream, ")"));
  NotifyAll();

  bool reader_done = false;
  std::thread reader([&] {
    BrainMessage message;
    while (stream->Read(&message)) {
      std::lock_guard<std::mutex> lock(mu_);
      if (message.has_decision()) {
        inbox_.emplace_back(my_stream, std::move(*message.mutable_decision()));
        while (inbox_.size() > kMaxInbox) {
          inbox_.pop_front();
          ++counters_.late_dropped;
        }
      } else if (message.has_hello_ack()) {
        if (message.hello_ack().resumed()) ++counters_.resumed_acks;
        Log(LogLevel::kDebug, absl::StrCat("hello ack: session ", message.hello_ack().session_id(),
                                           " resumed=", message.hello_ack().resumed()));
      }
      decision_cv_.notify_all();
    }
    std::lock_guard<std::mutex> lock(mu_);
    live_ = false;
    reader_done = true;
    NotifyAll();
  });

  // Writer: this thread.
  std::unique_lock<std::mutex> lock(mu_);
  while (true) {
    cv_.wait(lock, [this] { return stopping_ || !live_ || !outbox_.empty(); });
    if (stopping_ || !live_) break;
    AgentMessage message = std::move(outbox_.front());
    outbox_.pop_front();
    lock.unlock();
    const bool ok = stream->Write(message);
    lock.lock();
    if (!ok) {
      live_ = false;
      NotifyAll();
      break;
    }
  }
  const bool say_goodbye = stopping_ && live_;
  live_ = false;
  const std::string reason = goodbye_reason_;
  lock.unlock();
  NotifyAll();
  if (say_goodbye) {
    AgentMessage goodbye;
    goodbye.mutable_goodbye()->set_reason(reason);
    stream->Write(goodbye);
    stream->WritesDone();
    // Give the brain a moment to close its side, then cancel.
    std::unique_lock<std::mutex> wait_lock(mu_);
    cv_.wait_for(wait_lock, std::chrono::milliseconds(300), [&] { return reader_done; });
  }
  context.TryCancel();
  reader.join();
  const grpc::Status status = stream->Finish();
  if (!say_goodbye) {
    Log(LogLevel::kWarning,
        absl::StrCat("brain stream ", my_stream, " ended (", status.error_code(), ": ",
                     status.error_message(), "); using the fallback until it is back"));
  }
  return true;
}

}  // namespace ss2d::agent
