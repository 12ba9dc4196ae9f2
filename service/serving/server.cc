#include "service/serving/server.h"

#include <chrono>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

namespace ss2d::serving {
namespace {

// The host part of "host:port" / "[v6]:port".
std::string HostOf(const std::string& address) {
  const size_t colon = address.rfind(':');
  return colon == std::string::npos ? address : address.substr(0, colon);
}

}  // namespace

absl::StatusOr<std::unique_ptr<BrainServer>> BrainServer::Start(ServerOptions options,
                                                                SessionFactories factories) {
  if (!factories.world_model || !factories.strategy) {
    return absl::InvalidArgumentError(
        "BrainServer needs both a world model and a strategy factory");
  }
  if (options.max_message_bytes <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_message_bytes is ", options.max_message_bytes, "; must be > 0"));
  }
  int workers = options.workers;
  if (workers <= 0) workers = static_cast<int>(std::thread::hardware_concurrency());
  if (workers <= 0) workers = 2;

  std::unique_ptr<BrainServer> server(new BrainServer());
  server->registry_ =
      std::make_unique<SessionRegistry>(std::move(options.registry), std::move(factories));
  server->executor_ = std::make_unique<Executor>(workers);
  server->service_ = std::make_unique<BrainService>(
      std::move(options.service), server->registry_.get(), server->executor_.get());

  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen_address, grpc::InsecureServerCredentials(),
                           &server->port_);
  builder.SetMaxReceiveMessageSize(options.max_message_bytes);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS,
                             static_cast<int>(absl::ToInt64Milliseconds(options.keepalive_time)));
  builder.AddChannelArgument(
      GRPC_ARG_KEEPALIVE_TIMEOUT_MS,
      static_cast<int>(absl::ToInt64Milliseconds(options.keepalive_timeout)));
  builder.RegisterService(server->service_.get());
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || server->port_ == 0) {
    server->server_.reset();
    {
      absl::MutexLock lock(&server->shutdown_mu_);
      server->shutdown_started_ = true;
    }
    server->shut_down_.Notify();
    return absl::UnavailableError(absl::StrCat("cannot listen on ", options.listen_address));
  }
  server->address_ = absl::StrCat(HostOf(options.listen_address), ":", server->port_);

  BrainServer* self = server.get();
  const absl::Duration period = options.janitor_period;
  server->janitor_ = std::thread([self, period] {
    while (!self->stop_janitor_.WaitForNotificationWithTimeout(period)) {
      self->registry_->DropIdle();
    }
  });
  return server;
}

void BrainServer::Shutdown(absl::Duration grace) {
  bool already_started = false;
  {
    absl::MutexLock lock(&shutdown_mu_);
    if (shutdown_started_) already_started = true;
    shutdown_started_ = true;
  }
  if (already_started) {
    Wait();
    return;
  }
  // Streams get `grace` to end, then gRPC cancels them; this returns once
  // every call is over (our reactors finish on cancel without waiting for
  // a running decision).
  server_->Shutdown(std::chrono::system_clock::now() + absl::ToChronoMicroseconds(grace));
  server_->Wait();
  stop_janitor_.Notify();
  if (janitor_.joinable()) janitor_.join();
  // Runs what is still queued; finished streams only drop the results.
  executor_.reset();
  shut_down_.Notify();
}

BrainServer::~BrainServer() {
  Shutdown();
  Wait();
}

}  // namespace ss2d::serving
