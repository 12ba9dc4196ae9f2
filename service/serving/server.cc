#include "service/serving/server.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/health_check_service_interface.h"
#include "service/serving/prometheus_text.h"

namespace ss2d::serving {
namespace {

// The host part of "host:port" / "[v6]:port".
std::string HostOf(const std::string& address) {
  const size_t colon = address.rfind(':');
  return colon == std::string::npos ? address : address.substr(0, colon);
}

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrCat("cannot read ", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> Credentials(const ServerOptions& options) {
  if (options.tls_cert_file.empty() && options.tls_key_file.empty()) {
    return grpc::InsecureServerCredentials();
  }
  if (options.tls_cert_file.empty() || options.tls_key_file.empty()) {
    return absl::InvalidArgumentError("TLS needs both a certificate and a key file");
  }
  absl::StatusOr<std::string> cert = ReadFile(options.tls_cert_file);
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadFile(options.tls_key_file);
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*std::move(key), *std::move(cert)});
  return grpc::SslServerCredentials(ssl);
}

constexpr char kPlayerSessionService[] = "ss2d.brain.v1.PlayerSession";
constexpr char kAdminService[] = "ss2d.brain.v1.BrainAdmin";

}  // namespace

absl::StatusOr<std::unique_ptr<BrainServer>> BrainServer::Start(ServerOptions options,
                                                                SessionFactories factories) {
  if (!factories.world_model || (!factories.strategy && factories.strategies == nullptr)) {
    return absl::InvalidArgumentError(
        "BrainServer needs a world model factory and a strategy factory or store");
  }
  if (options.max_message_bytes <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_message_bytes is ", options.max_message_bytes, "; must be > 0"));
  }
  int workers = options.workers;
  if (workers <= 0) workers = static_cast<int>(std::thread::hardware_concurrency());
  if (workers <= 0) workers = 2;

  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials = Credentials(options);
  if (!credentials.ok()) return credentials.status();

  std::unique_ptr<BrainServer> server(new BrainServer());
  // Until the gRPC server runs, a failed start has nothing to shut down.
  auto abandon = [&server] {
    absl::MutexLock lock(&server->shutdown_mu_);
    server->shutdown_started_ = true;
    server->shut_down_.Notify();
  };
  server->strategies_ = factories.strategies;
  if (!options.strategy_dir.empty()) {
    if (server->strategies_ == nullptr) {
      abandon();
      return absl::InvalidArgumentError("strategy_dir needs SessionFactories::strategies");
    }
    StrategyFiles::Options files;
    files.dir = options.strategy_dir;
    files.poll = options.strategy_poll;
    // A bad file does not stop the brain: its name is simply not loaded.
    absl::StatusOr<std::unique_ptr<StrategyFiles>> opened =
        StrategyFiles::OpenReportingRejects(files, server->strategies_, "ss2d-brain");
    if (!opened.ok()) {
      abandon();
      return opened.status();
    }
    server->strategy_files_ = *std::move(opened);
  }
  server->registry_ =
      std::make_unique<SessionRegistry>(std::move(options.registry), std::move(factories));
  server->metrics_ = std::make_unique<MetricsRegistry>(options.metrics);
  if (!options.decision_trace_file.empty()) {
    absl::StatusOr<std::unique_ptr<DecisionTraceWriter>> trace =
        DecisionTraceWriter::Open(options.decision_trace_file, {});
    if (!trace.ok()) {
      abandon();
      return trace.status();
    }
    server->trace_ = *std::move(trace);
  }
  server->executor_ = std::make_unique<Executor>(workers);
  server->service_ = std::make_unique<BrainService>(
      std::move(options.service), server->registry_.get(), server->executor_.get(),
      server->metrics_.get(), server->trace_.get());
  server->admin_ = std::make_unique<AdminService>(
      options.admin, server->registry_.get(), server->metrics_.get(), server->service_.get(),
      server->strategies_, server->strategy_files_.get());

  // Both are process-wide switches, read by the ServerBuilder.
  grpc::EnableDefaultHealthCheckService(options.enable_health);
  if (options.enable_reflection) grpc::reflection::InitProtoReflectionServerBuilderPlugin();

  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen_address, *credentials, &server->port_);
  builder.SetMaxReceiveMessageSize(options.max_message_bytes);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS,
                             static_cast<int>(absl::ToInt64Milliseconds(options.keepalive_time)));
  builder.AddChannelArgument(
      GRPC_ARG_KEEPALIVE_TIMEOUT_MS,
      static_cast<int>(absl::ToInt64Milliseconds(options.keepalive_timeout)));
  // No bandwidth-delay probe pings on streams of one small message a cycle.
  builder.AddChannelArgument(GRPC_ARG_HTTP2_BDP_PROBE, 0);
  builder.RegisterService(server->service_.get());
  builder.RegisterService(server->admin_.get());
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || server->port_ == 0) {
    server->server_.reset();
    abandon();
    return absl::UnavailableError(absl::StrCat("cannot listen on ", options.listen_address));
  }
  // A Unix socket ("unix:/path", "unix-abstract:name") has no port: its
  // address is the one asked for.
  const bool unix_socket = absl::StartsWith(options.listen_address, "unix:") ||
                           absl::StartsWith(options.listen_address, "unix-abstract:");
  server->address_ = unix_socket ? options.listen_address
                                 : absl::StrCat(HostOf(options.listen_address), ":", server->port_);
  if (grpc::HealthCheckServiceInterface* health = server->server_->GetHealthCheckService()) {
    health->SetServingStatus(true);
    health->SetServingStatus(kPlayerSessionService, true);
    health->SetServingStatus(kAdminService, !options.admin.token.empty());
  }
  if (!options.metrics_listen.empty()) {
    MetricsHttpServer::Options http;
    http.listen = options.metrics_listen;
    BrainServer* self = server.get();
    absl::StatusOr<std::unique_ptr<MetricsHttpServer>> metrics_http =
        MetricsHttpServer::Start(http, [self] { return self->RenderMetrics(); });
    if (!metrics_http.ok()) {
      server->Shutdown(absl::ZeroDuration());
      return metrics_http.status();
    }
    server->metrics_http_ = *std::move(metrics_http);
  }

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
  // Load balancers and probes see NOT_SERVING while the streams drain.
  if (grpc::HealthCheckServiceInterface* health = server_->GetHealthCheckService()) {
    health->SetServingStatus(false);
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
  // Every answer is written or dropped by now: the last lines are final.
  if (metrics_http_ != nullptr) metrics_http_->Stop();
  if (trace_ != nullptr) trace_->Close();
  shut_down_.Notify();
}

std::string BrainServer::RenderMetrics() const {
  BrainGauges gauges;
  gauges.sessions = registry_->size();
  gauges.open_streams = service_->open_streams();
  gauges.teams = registry_->TeamSnapshots();
  return RenderPrometheus(metrics_->Take(), gauges);
}

BrainServer::~BrainServer() {
  Shutdown();
  Wait();
}

}  // namespace ss2d::serving
