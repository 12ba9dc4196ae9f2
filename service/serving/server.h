// BrainServer: the running brain, a grpc::Server with the BrainService, its
// SessionRegistry, the decision Executor and a janitor thread that drops
// idle sessions; beside them the operations equipment: the BrainAdmin
// service (admin_service.h), gRPC health checking (grpc.health.v1, SERVING
// until Shutdown starts) and server reflection, TLS when a certificate is
// given, decision metrics with an optional Prometheus endpoint
// (metrics_http_server.h) and an optional decision trace file.
//
// Start() binds and serves; port() reports the bound port (useful with
// port 0). Shutdown(grace) stops taking calls, gives open streams `grace` to
// end, then cancels them; it is idempotent and also run by the destructor.
// Thread-safe: Shutdown and Wait may be called from any thread (e.g. a
// signal-handling thread calls Shutdown while main blocks in Wait).
#ifndef SS2D_SERVICE_SERVING_SERVER_H_
#define SS2D_SERVICE_SERVING_SERVER_H_

#include <memory>
#include <string>
#include <thread>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/admin_service.h"
#include "service/serving/brain_service.h"
#include "service/serving/decision_trace.h"
#include "service/serving/executor.h"
#include "service/serving/metrics.h"
#include "service/serving/metrics_http_server.h"
#include "service/serving/session.h"
#include "service/serving/session_registry.h"

namespace ss2d::serving {

struct ServerOptions {
  // host:port; port 0 picks a free port (see BrainServer::port()). Or a
  // Unix socket, "unix:/path/brain.sock" (players on the same host).
  std::string listen_address = "127.0.0.1:50051";
  // Decision worker threads; 0 = the number of hardware threads.
  int workers = 0;
  // Larger incoming messages fail with RESOURCE_EXHAUSTED (by gRPC).
  int max_message_bytes = 4 * 1024 * 1024;
  // HTTP/2 keepalive pings, so streams of vanished proxies end (and their
  // sessions can become idle) even when no FIN ever arrives.
  absl::Duration keepalive_time = absl::Seconds(30);
  absl::Duration keepalive_timeout = absl::Seconds(10);
  // How often the janitor drops idle sessions.
  absl::Duration janitor_period = absl::Seconds(30);
  SessionRegistry::Options registry;
  BrainService::Options service;

  // PEM files of the server's certificate chain and private key: TLS on the
  // listening port when both are set (one without the other is an error);
  // plaintext when neither is.
  std::string tls_cert_file;
  std::string tls_key_file;
  // BrainAdmin; an empty token disables it (PERMISSION_DENIED).
  AdminService::Options admin;
  // grpc.health.v1.Health and grpc.reflection.v1alpha.ServerReflection.
  bool enable_health = true;
  bool enable_reflection = true;
  MetricsRegistry::Options metrics;
  // Prometheus GET /metrics on this "host:port" (or "port", on 127.0.0.1);
  // empty: no endpoint.
  std::string metrics_listen;
  // A JSON-lines file of every decision (decision_trace.h); empty: none.
  std::string decision_trace_file;
  // Strategy files (*.textproto) loaded into SessionFactories::strategies
  // (strategy_files.h); empty: compiled-in strategies only. Watched every
  // strategy_poll (zero: no watcher, ReloadStrategies only).
  std::string strategy_dir;
  absl::Duration strategy_poll = absl::Seconds(2);
};

class BrainServer {
 public:
  static absl::StatusOr<std::unique_ptr<BrainServer>> Start(ServerOptions options,
                                                            SessionFactories factories);
  ~BrainServer();

  BrainServer(const BrainServer&) = delete;
  BrainServer& operator=(const BrainServer&) = delete;

  int port() const { return port_; }
  // "host:port" with the bound port (a Unix socket: listen_address).
  const std::string& address() const { return address_; }

  void Shutdown(absl::Duration grace = absl::Seconds(2)) ABSL_LOCKS_EXCLUDED(shutdown_mu_);
  // Blocks until Shutdown has completed.
  void Wait() { shut_down_.WaitForNotification(); }

  SessionRegistry& registry() { return *registry_; }
  const BrainService& service() const { return *service_; }
  const MetricsRegistry& metrics() const { return *metrics_; }
  // The strategy store (SessionFactories::strategies); may be null.
  const std::shared_ptr<StrategyStore>& strategies() const { return strategies_; }
  // The strategy files (ServerOptions::strategy_dir); may be null.
  StrategyFiles* strategy_files() const { return strategy_files_.get(); }
  // The Prometheus endpoint's bound port, 0 without one.
  int metrics_port() const { return metrics_http_ == nullptr ? 0 : metrics_http_->port(); }
  // The /metrics text right now.
  std::string RenderMetrics() const;

 private:
  BrainServer() = default;

  int port_ = 0;
  std::string address_;
  std::shared_ptr<StrategyStore> strategies_;
  std::unique_ptr<StrategyFiles> strategy_files_;
  std::unique_ptr<SessionRegistry> registry_;
  std::unique_ptr<MetricsRegistry> metrics_;
  std::unique_ptr<DecisionTraceWriter> trace_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<BrainService> service_;
  std::unique_ptr<AdminService> admin_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<MetricsHttpServer> metrics_http_;
  absl::Notification stop_janitor_;
  std::thread janitor_;

  absl::Mutex shutdown_mu_;
  bool shutdown_started_ ABSL_GUARDED_BY(shutdown_mu_) = false;
  absl::Notification shut_down_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_SERVER_H_
