// ss2d_proxy_bench: what one decision costs the player proxy (client-agent)
// on its side of the brain stream, measured in its own process.
//
//   ss2d_proxy_bench [--decisions 2000] [--warmup 100] [--gap_us 5000]
//                    [--transcript tests/data/player_v18_vs_helios.txt]
//                    [--deadline_ms 40]
//
// It starts a fake brain as a child process (this binary with
// --serve_fake_brain: a PlayerSession server on 127.0.0.1:0 that answers
// every DecisionRequest at once with a small Decision, stopped by its pid at
// the end), then drives `decisions` decisions through the proxy's own
// BrainClient the way DecisionLoop does: per decision it parses one cycle of
// the transcript's datagrams (sense_body ... think) with the proxy's parser,
// builds the DecisionRequest, Submit()s it, Await()s the Decision with the
// deadline, and sleeps `gap_us` (the proxy waits for the next cycle's
// datagrams in poll(); this sleep stands for that wait and costs one
// voluntary context switch per decision of its own).
// It prints, over the measured decisions (after `warmup`): the round trip
// Submit -> Await returned (p50/p95/p99/max, us), fallbacks (Await without a
// Decision), and per decision the process's CPU time (utime + stime of
// getrusage(RUSAGE_SELF), all threads, us), of which parsing and building
// the request (CLOCK_THREAD_CPUTIME_ID of the driving thread), and its
// voluntary and involuntary context switches (ru_nvcsw / ru_nivcsw).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "bench/port_file.h"
#include "client-agent/protocol/server_message_parser.h"
#include "client-agent/runtime/brain_client.h"
#include "grpcpp/grpcpp.h"
#include "ss2d/brain/v1/session.grpc.pb.h"

ABSL_FLAG(int, decisions, 2000, "measured decisions");
ABSL_FLAG(int, warmup, 100, "decisions before the measured ones (not counted)");
ABSL_FLAG(int, gap_us, 5000, "sleep between decisions (the proxy's wait for the next cycle), us");
ABSL_FLAG(int, deadline_ms, 40, "Await's deadline after Submit, ms (the proxy's default)");
ABSL_FLAG(std::string, transcript, SS2D_SOURCE_DIR "/tests/data/player_v18_vs_helios.txt",
          "an rcssserver player transcript in synch mode, one datagram per line");
ABSL_FLAG(bool, deadlock_detection, false,
          "leave absl's Mutex deadlock detection as the library built it (Debian's: on) instead "
          "of off, as ss2d-agent turns it");
ABSL_FLAG(std::string, serve_fake_brain, "",
          "internal: serve the fake brain and write its port to this file");

namespace {

namespace pb = ::ss2d::brain::v1;
using Clock = std::chrono::steady_clock;

// The fake brain (child process): answers each request at once.
class FakeBrainService final : public pb::PlayerSession::Service {
  grpc::Status Play(grpc::ServerContext* /*context*/,
                    grpc::ServerReaderWriter<pb::BrainMessage, pb::AgentMessage>* stream) override {
    pb::AgentMessage message;
    while (stream->Read(&message)) {
      pb::BrainMessage answer;
      if (message.has_hello()) {
        answer.mutable_hello_ack()->set_session_id("bench");
      } else if (message.has_decision()) {
        pb::Decision* decision = answer.mutable_decision();
        decision->set_sequence(message.decision().sequence());
        decision->set_cycle(message.decision().cycle());
        decision->mutable_commands()->mutable_body()->mutable_dash()->set_power(80);
        decision->mutable_commands()->mutable_turn_neck()->set_moment(30);
      } else {
        continue;
      }
      if (!stream->Write(answer)) break;
    }
    return grpc::Status::OK;
  }
};

int ServeFakeBrain(const std::string& port_file) {
  // Ends with the bench even when the bench dies before stopping it.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() == 1) return 1;
  FakeBrainService service;
  int port = 0;
  grpc::ServerBuilder builder;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) return 1;
  {
    std::ofstream(port_file + ".tmp") << port << "\n";
    std::filesystem::rename(port_file + ".tmp", port_file);
  }
  server->Wait();  // until SIGTERM ends the process
  return 0;
}

// The fake brain child, stopped by its pid.
class FakeBrainProcess {
 public:
  static std::unique_ptr<FakeBrainProcess> Start() {
    const std::string port_file = absl::StrCat(std::filesystem::temp_directory_path().string(),
                                               "/ss2d_proxy_bench.", getpid(), ".port");
    std::filesystem::remove(port_file);
    std::vector<std::string> args = {"/proc/self/exe", "--serve_fake_brain=" + port_file};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return nullptr;
    auto brain = std::unique_ptr<FakeBrainProcess>(new FakeBrainProcess(pid));
    brain->port_ = ss2d::bench::WaitForPortFile(port_file, 100, std::chrono::milliseconds(50));
    return brain->port_ > 0 ? std::move(brain) : nullptr;
  }
  ~FakeBrainProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  int port() const { return port_; }

 private:
  explicit FakeBrainProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  int port_ = 0;
};

// The transcript's cycles: the datagrams from one think (exclusive) to the
// next (inclusive), the parameter messages before the first cycle left out.
std::vector<std::vector<std::string>> LoadCycles(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> cycles;
  std::vector<std::string> current;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.rfind("(server_param", 0) == 0 || line.rfind("(player_param", 0) == 0 ||
        line.rfind("(player_type", 0) == 0 || line.rfind("(init", 0) == 0) {
      continue;
    }
    current.push_back(line);
    if (line == "(think)") {
      cycles.push_back(std::move(current));
      current.clear();
    }
  }
  return cycles;
}

int64_t ThreadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct Usage {
  double cpu_us = 0;
  int64_t voluntary = 0;
  int64_t involuntary = 0;
};

Usage SelfUsage() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  Usage u;
  u.cpu_us = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e6 +
             static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  u.voluntary = usage.ru_nvcsw;
  u.involuntary = usage.ru_nivcsw;
  return u;
}

double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const size_t rank =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(q * static_cast<double>(sorted.size()))));
  return sorted[std::min(rank, sorted.size()) - 1];
}

int RunBench() {
  const std::vector<std::vector<std::string>> cycles = LoadCycles(absl::GetFlag(FLAGS_transcript));
  if (cycles.empty()) {
    std::fprintf(stderr, "ss2d_proxy_bench: no (think) cycles in %s\n",
                 absl::GetFlag(FLAGS_transcript).c_str());
    return 2;
  }
  std::unique_ptr<FakeBrainProcess> fake = FakeBrainProcess::Start();
  if (!fake) {
    std::fprintf(stderr, "ss2d_proxy_bench: the fake brain did not start\n");
    return 1;
  }
  ss2d::agent::BrainClientOptions options;
  options.target = absl::StrCat("127.0.0.1:", fake->port());
  auto client = std::make_unique<ss2d::agent::BrainClient>(options);
  pb::Hello hello;
  hello.set_team_name("BENCH");
  hello.set_unum(1);
  hello.set_side(pb::SIDE_LEFT);
  client->SetHello(hello);
  for (int i = 0; i < 200 && !client->live(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!client->live()) {
    std::fprintf(stderr, "ss2d_proxy_bench: no live brain stream after 2 s\n");
    return 1;
  }

  const int warmup = absl::GetFlag(FLAGS_warmup);
  const int decisions = absl::GetFlag(FLAGS_decisions);
  const auto gap = std::chrono::microseconds(absl::GetFlag(FLAGS_gap_us));
  const auto deadline = std::chrono::milliseconds(absl::GetFlag(FLAGS_deadline_ms));
  std::vector<double> round_trips_us;
  round_trips_us.reserve(static_cast<size_t>(decisions));
  int fallbacks = 0;
  int unparsable = 0;
  int64_t build_ns = 0;
  Usage start;
  for (int i = 0; i < warmup + decisions; ++i) {
    if (i == warmup) start = SelfUsage();
    const int64_t build_start = ThreadCpuNs();
    pb::DecisionRequest request;
    request.set_cycle(i);
    request.set_trigger(pb::DECISION_TRIGGER_THINK);
    request.set_deadline_ms(absl::GetFlag(FLAGS_deadline_ms));
    for (const std::string& datagram : cycles[static_cast<size_t>(i) % cycles.size()]) {
      absl::StatusOr<pb::ServerMessage> message = ss2d::agent::ParseServerMessage(datagram);
      if (!message.ok()) {
        ++unparsable;
        continue;
      }
      *request.add_messages() = std::move(*message);
    }
    if (i >= warmup) build_ns += ThreadCpuNs() - build_start;
    const Clock::time_point submitted = Clock::now();
    const ss2d::agent::BrainClient::Ticket ticket = client->Submit(std::move(request));
    std::optional<pb::Decision> decision = client->Await(ticket, submitted + deadline);
    const Clock::time_point answered = Clock::now();
    if (i >= warmup) {
      if (!decision) ++fallbacks;
      round_trips_us.push_back(
          std::chrono::duration<double, std::micro>(answered - submitted).count());
    }
    std::this_thread::sleep_for(gap);
  }
  const Usage end = SelfUsage();
  client->Shutdown("bench done");
  client.reset();

  std::sort(round_trips_us.begin(), round_trips_us.end());
  const double n = static_cast<double>(decisions);
  std::printf("decisions %d (warmup %d, gap %d us, %zu transcript cycles), fallbacks %d%s\n",
              decisions, warmup, absl::GetFlag(FLAGS_gap_us), cycles.size(), fallbacks,
              unparsable > 0 ? absl::StrCat(", unparsable datagrams ", unparsable).c_str() : "");
  std::printf("round trip us: p50 %.1f p95 %.1f p99 %.1f max %.1f\n",
              Percentile(round_trips_us, 0.50), Percentile(round_trips_us, 0.95),
              Percentile(round_trips_us, 0.99), round_trips_us.empty() ? 0 : round_trips_us.back());
  std::printf(
      "per decision: cpu %.1f us (parse + build %.1f us), context switches %.2f voluntary + "
      "%.2f involuntary\n",
      (end.cpu_us - start.cpu_us) / n, static_cast<double>(build_ns) / 1000.0 / n,
      static_cast<double>(end.voluntary - start.voluntary) / n,
      static_cast<double>(end.involuntary - start.involuntary) / n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  if (!absl::GetFlag(FLAGS_deadlock_detection)) {
    absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);
  }
  const std::string port_file = absl::GetFlag(FLAGS_serve_fake_brain);
  if (!port_file.empty()) return ServeFakeBrain(port_file);
  return RunBench();
}
