// ss2d-brain: the decision server. Serves PlayerSession (and BrainAdmin,
// health, reflection) on --listen until SIGINT or SIGTERM, then shuts down
// gracefully (--shutdown_grace). Operations flags: --admin_token (or
// SS2D_ADMIN_TOKEN), --tls_cert/--tls_key, --metrics_listen,
// --decision_trace, --record_dir; strategies: --strategy_dir, --strategy_poll;
// see docs/OPERATIONS.md.
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/time.h"
#include "service/serving/model_factory.h"
#include "service/serving/server.h"
#include "service/world/perception/tracker_flags.h"

ABSL_FLAG(std::string, listen, "127.0.0.1:50051", "host:port to serve on; port 0 picks a free one");
ABSL_FLAG(int, workers, 0, "decision worker threads; 0 = one per hardware thread");
ABSL_FLAG(bool, inline_decisions, false,
          "decide on the gRPC thread that read the request (no hand-off to the workers)");
ABSL_FLAG(int, max_sessions, 1024, "most player sessions alive at once");
ABSL_FLAG(int64_t, max_streams, 4096, "most streams open at once (with or without a session)");
ABSL_FLAG(int, max_message_bytes, 4 * 1024 * 1024,
          "largest accepted message; larger ones fail with RESOURCE_EXHAUSTED");
ABSL_FLAG(std::string, port_file, "", "if set, the bound port is written to this file");
ABSL_FLAG(absl::Duration, idle_timeout, absl::Minutes(10),
          "sessions without a stream for this long are dropped");
ABSL_FLAG(absl::Duration, max_decision_time, absl::Milliseconds(100),
          "cap on a decision's budget, whatever the request's deadline_ms");
ABSL_FLAG(std::string, world_trace, "",
          "if set, an existing directory: each session writes <team>_<unum>.jsonl there, one "
          "world-model estimate per decision in server global coordinates");
ABSL_FLAG(std::string, record_dir, "",
          "if set, an existing directory: each session records its Hello, every request (with "
          "its arrival time) and every decision to one .ss2drec file there; replay them with "
          "ss2d-replay");
ABSL_FLAG(std::string, admin_token, "",
          "token the BrainAdmin service requires (metadata 'authorization: Bearer <token>'); "
          "empty: the SS2D_ADMIN_TOKEN environment variable; neither: admin disabled");
ABSL_FLAG(std::string, tls_cert, "", "PEM certificate chain: serve TLS (needs --tls_key)");
ABSL_FLAG(std::string, tls_key, "", "PEM private key for --tls_cert");
ABSL_FLAG(std::string, metrics_listen, "",
          "serve Prometheus GET /metrics on host:port (or port, on 127.0.0.1); empty: off");
ABSL_FLAG(std::string, decision_trace, "",
          "if set, a file: one JSON line per decision (stages in us, nodes, depth); read it "
          "with tools/report/ss2d-report");
ABSL_FLAG(std::string, strategy_dir, "",
          "a directory of strategy files (*.textproto, proto/ss2d/brain/v1/strategy.proto), "
          "loaded at start, on BrainAdmin.ReloadStrategies and when they change; empty: "
          "compiled-in strategies only");
ABSL_FLAG(absl::Duration, strategy_poll, absl::Seconds(2),
          "how often --strategy_dir is checked for changed files; 0: only on ReloadStrategies");
ABSL_FLAG(bool, health, true, "serve grpc.health.v1.Health");
ABSL_FLAG(bool, reflection, true, "serve gRPC server reflection");
ABSL_FLAG(absl::Duration, shutdown_grace, absl::Seconds(2),
          "on SIGINT/SIGTERM, how long open streams get before they are cancelled");

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("ss2d-brain: the RoboCup 2D decision service (gRPC)");
  absl::ParseCommandLine(argc, argv);
  // absl::Mutex (gRPC's locks, ours) checks every lock for deadlock cycles
  // when the library was built without NDEBUG, as Debian's is: a global
  // graph update per lock (GraphCycles::GetId in the gRPC threads' profile
  // of a match). Off, as in ss2d-agent.
  absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);

  // Every thread started from here on inherits the blocked signals; one
  // thread takes them with sigwait.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  ss2d::serving::ServerOptions options;
  options.listen_address = absl::GetFlag(FLAGS_listen);
  options.workers = absl::GetFlag(FLAGS_workers);
  options.max_message_bytes = absl::GetFlag(FLAGS_max_message_bytes);
  options.registry.max_sessions =
      static_cast<size_t>(std::max(1, absl::GetFlag(FLAGS_max_sessions)));
  options.registry.idle_timeout = absl::GetFlag(FLAGS_idle_timeout);
  options.service.max_open_streams = absl::GetFlag(FLAGS_max_streams);
  options.service.inline_decisions = absl::GetFlag(FLAGS_inline_decisions);
  options.service.timing.max_budget = absl::GetFlag(FLAGS_max_decision_time);
  options.admin.token = ss2d::serving::AdminTokenFrom(absl::GetFlag(FLAGS_admin_token));
  options.tls_cert_file = absl::GetFlag(FLAGS_tls_cert);
  options.tls_key_file = absl::GetFlag(FLAGS_tls_key);
  options.metrics_listen = absl::GetFlag(FLAGS_metrics_listen);
  options.decision_trace_file = absl::GetFlag(FLAGS_decision_trace);
  options.enable_health = absl::GetFlag(FLAGS_health);
  options.enable_reflection = absl::GetFlag(FLAGS_reflection);
  options.strategy_dir = absl::GetFlag(FLAGS_strategy_dir);
  options.strategy_poll = absl::GetFlag(FLAGS_strategy_poll);
  if (options.admin.token.empty()) {
    std::fprintf(stderr, "ss2d-brain: no admin token: the BrainAdmin service is disabled\n");
  } else if (options.tls_cert_file.empty()) {
    std::fprintf(stderr,
                 "ss2d-brain: note: the admin token travels in plaintext (no --tls_cert)\n");
  }

  const std::string record_dir = absl::GetFlag(FLAGS_record_dir);
  if (!record_dir.empty() && !std::filesystem::is_directory(record_dir)) {
    std::fprintf(stderr, "ss2d-brain: --record_dir %s is not a directory\n", record_dir.c_str());
    return 1;
  }
  ss2d::serving::SessionFactories factories = ss2d::serving::DefaultSessionFactories();
  factories.world_trace_dir = absl::GetFlag(FLAGS_world_trace);
  ss2d::PerceptionWorldModel::Options perception;
  if (absl::Status status = ss2d::ApplyPerceptionFlags(perception); !status.ok()) {
    std::fprintf(stderr, "ss2d-brain: %s\n", std::string(status.message()).c_str());
    return 1;
  }
  factories.world_model = ss2d::serving::WorldModelFactoryWith(perception);
  if (const ss2d::TruthParts& truth = perception.decide_on_truth; truth.any()) {
    std::fprintf(stderr, "ss2d-brain: ablation: perception sessions decide on the true %s\n",
                 truth.ToString().c_str());
  }
  factories.record_dir = record_dir;
  absl::StatusOr<std::unique_ptr<ss2d::serving::BrainServer>> server =
      ss2d::serving::BrainServer::Start(options, factories);
  if (!server.ok()) {
    std::fprintf(stderr, "ss2d-brain: %s\n", server.status().ToString().c_str());
    return 1;
  }
  const std::string port_file = absl::GetFlag(FLAGS_port_file);
  if (!port_file.empty()) {
    // Written to a temporary name, then renamed: readers never see half a file.
    const std::string tmp = port_file + ".tmp";
    std::ofstream(tmp) << (*server)->port() << "\n";
    if (std::rename(tmp.c_str(), port_file.c_str()) != 0) {
      std::fprintf(stderr, "ss2d-brain: cannot write %s: %s\n", port_file.c_str(),
                   std::strerror(errno));
      return 1;
    }
  }
  std::printf("ss2d-brain listening on %s\n", (*server)->address().c_str());
  if ((*server)->metrics_port() != 0) {
    std::printf("ss2d-brain metrics on port %d (GET /metrics)\n", (*server)->metrics_port());
  }
  std::fflush(stdout);

  ss2d::serving::BrainServer* brain = server->get();
  const absl::Duration grace = absl::GetFlag(FLAGS_shutdown_grace);
  std::thread signal_waiter([brain, &signals, grace] {
    int signal_number = 0;
    sigwait(&signals, &signal_number);
    std::fprintf(stderr, "ss2d-brain: %s, shutting down\n", strsignal(signal_number));
    brain->Shutdown(grace);
  });
  brain->Wait();
  signal_waiter.join();
  server->reset();
  return 0;
}
