// ss2d_load_bench: a load test of ONE ss2d-brain process on 127.0.0.1 by
// simulated players that replay real observation streams (the requests of
// the shipped recorded match, data/recordings) over gRPC at 10 Hz.
//
//   ss2d_load_bench [--sessions 22,88,220] [--cycles 200] [--find_max]
//                   [--swaps K] [--skip N] [--workers W] [--brain_bin PATH]
//
// Per run it starts a fresh ss2d-brain (--listen 127.0.0.1:0, admin token),
// opens N PlayerSession streams (one channel each, like N proxies), and
// sends each session's recorded DecisionRequests paced at 100 ms per cycle,
// the N sessions' phases spread evenly over the cycle. Session keys are
// rewritten so that every 22 sessions form one match (match id bench-mK,
// teams BENCH_A and BENCH_B, each replaying the 11 recorded players).
// It reports, over all decisions: the client-measured round trip (request
// handed to gRPC -> decision read) and the brain's own total
// (Decision.timings.total_us) as p50/p95/p99/max, the brain's CPU time per
// decision (utime+stime of /proc/PID/stat over the run / decisions),
// failed decisions (no answer, or a stream that ended with an error) and
// late ones (round trip > 40 ms, the proxy's default deadline, and
// > 100 ms, a whole cycle).
// --find_max steps the number of matches (1, 2, ...) until p99 of the round
// trip reaches --p99_limit_ms and reports the largest count below it.
// --swaps K calls BrainAdmin.SetStrategy K times spread over each run,
// alternating "rules" / "chain" per (match, team), and counts failed calls.
// The brain is stopped by its pid at the end of every run.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "bench/port_file.h"
#include "grpcpp/grpcpp.h"
#include "service/serving/recording_reader.h"
#include "ss2d/brain/v1/admin.grpc.pb.h"
#include "ss2d/brain/v1/session.grpc.pb.h"

ABSL_FLAG(std::string, sessions, "22,88,220", "comma-separated session counts, one run each");
ABSL_FLAG(int, cycles, 200, "cycles per run (100 ms each); at most the recording's length");
ABSL_FLAG(bool, find_max, false,
          "step the number of matches (22 sessions each) until p99 round trip >= --p99_limit_ms");
ABSL_FLAG(double, p99_limit_ms, 10.0, "the p99 limit of --find_max");
ABSL_FLAG(int, max_matches, 20, "the most matches --find_max tries");
ABSL_FLAG(int, swaps, 0, "BrainAdmin.SetStrategy calls spread over each run");
ABSL_FLAG(int, workers, 0, "the brain's --workers (0 = its default: one per hardware thread)");
ABSL_FLAG(std::string, brain_bin, "", "the ss2d-brain binary (default: next to this one)");
ABSL_FLAG(std::string, recordings, SS2D_SOURCE_DIR "/data/recordings",
          "recordings (ss2d-brain --record_dir) whose requests the players send");
ABSL_FLAG(int, skip, 0,
          "requests skipped at the start of each recording (e.g. the thinks before kick-off)");
ABSL_FLAG(int, deadline_ms, 40, "the requests' deadline_ms (the proxy's default)");
ABSL_FLAG(std::string, brain_log, "/dev/null", "the brain's stdout+stderr go here");

namespace {

namespace pb = ::ss2d::brain::v1;
using Clock = std::chrono::steady_clock;
constexpr char kToken[] = "load-bench-token";

int64_t Micros(Clock::duration d) {
  return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
}

double Percentile(std::vector<int64_t>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const size_t rank =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(q * static_cast<double>(sorted.size()))));
  return static_cast<double>(sorted[std::min(rank, sorted.size()) - 1]);
}

// One recorded player: its Hello and requests.
struct Stream {
  pb::Hello hello;
  std::vector<pb::DecisionRequest> requests;
};

// The brain under test, a child process stopped by its pid.
class BrainProcess {
 public:
  static std::unique_ptr<BrainProcess> Start(const std::string& bin, int workers,
                                             const std::string& log) {
    const std::string port_file = absl::StrCat(std::filesystem::temp_directory_path().string(),
                                               "/ss2d_load_bench.", getpid(), ".port");
    std::filesystem::remove(port_file);
    std::vector<std::string> args = {bin,
                                     "--listen=127.0.0.1:0",
                                     "--port_file=" + port_file,
                                     std::string("--admin_token=") + kToken,
                                     "--workers=" + std::to_string(workers),
                                     "--max_sessions=4096"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      std::fprintf(stderr, "ss2d_load_bench: cannot start %s\n", bin.c_str());
      return nullptr;
    }
    auto brain = std::unique_ptr<BrainProcess>(new BrainProcess(pid));
    brain->port_ = ss2d::bench::WaitForPortFile(port_file, 100, std::chrono::milliseconds(100));
    if (brain->port_ > 0) return brain;
    std::fprintf(stderr, "ss2d_load_bench: the brain did not report its port\n");
    return nullptr;
  }
  ~BrainProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  // utime + stime so far, seconds.
  double CpuSeconds() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
    std::ostringstream text;
    text << in.rdbuf();
    const std::string stat = text.str();
    const size_t paren = stat.rfind(')');
    if (paren == std::string::npos) return 0.0;
    std::vector<std::string> fields = absl::StrSplit(stat.substr(paren + 2), ' ');
    // After ")": field 3 is state (index 0); utime = field 14, stime = 15.
    if (fields.size() < 13) return 0.0;
    double utime = 0, stime = 0;
    if (!absl::SimpleAtod(fields[11], &utime) || !absl::SimpleAtod(fields[12], &stime)) return 0;
    return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  }

 private:
  explicit BrainProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  int port_ = 0;
};

// One simulated player: a PlayerSession stream with a write queue.
class Player final : public grpc::ClientBidiReactor<pb::AgentMessage, pb::BrainMessage> {
 public:
  Player(pb::PlayerSession::Stub* stub, pb::Hello hello) : hello_(std::move(hello)) {
    stub->async()->Play(&context_, this);
    StartRead(&in_);
    pb::AgentMessage message;
    *message.mutable_hello() = hello_;
    Enqueue(std::move(message), 0);
    StartCall();
  }

  void Send(pb::DecisionRequest request) {
    const uint64_t sequence = request.sequence();
    pb::AgentMessage message;
    *message.mutable_decision() = std::move(request);
    Enqueue(std::move(message), sequence);
  }

  void Finish() {
    pb::AgentMessage bye;
    bye.mutable_goodbye()->set_reason("load bench done");
    Enqueue(std::move(bye), 0, /*last=*/true);
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    if (!ok) {
      broken_ = true;
      queue_.clear();
      return;
    }
    StartNextLocked();
  }

  void OnReadDone(bool ok) override {
    if (!ok) return;  // OnDone follows
    const Clock::time_point now = Clock::now();
    if (in_.has_hello_ack()) {
      std::lock_guard<std::mutex> lock(mu_);
      acked_ = true;
      cv_.notify_all();
    } else if (in_.has_decision()) {
      std::lock_guard<std::mutex> lock(mu_);
      auto it = sent_at_.find(in_.decision().sequence());
      if (it != sent_at_.end()) {
        round_trip_us_.push_back(Micros(now - it->second));
        brain_total_us_.push_back(in_.decision().timings().total_us());
        sent_at_.erase(it);
      }
    }
    StartRead(&in_);
  }

  void OnDone(const grpc::Status& status) override {
    std::lock_guard<std::mutex> lock(mu_);
    status_ = status;
    done_ = true;
    cv_.notify_all();
  }

  bool WaitAcked(Clock::time_point until) {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_until(lock, until, [this] { return acked_ || done_; }) && acked_;
  }
  bool WaitDone(Clock::time_point until) {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_until(lock, until, [this] { return done_; });
  }
  void Cancel() { context_.TryCancel(); }

  // After the run.
  std::vector<int64_t> round_trip_us_;
  std::vector<int64_t> brain_total_us_;
  size_t sent = 0;
  size_t unanswered() {
    std::lock_guard<std::mutex> lock(mu_);
    return sent_at_.size();
  }
  grpc::Status status() {
    std::lock_guard<std::mutex> lock(mu_);
    return status_;
  }
  bool done() {
    std::lock_guard<std::mutex> lock(mu_);
    return done_;
  }

 private:
  struct Out {
    pb::AgentMessage message;
    uint64_t sequence;
    bool last;
  };
  void Enqueue(pb::AgentMessage message, uint64_t sequence, bool last = false) {
    std::lock_guard<std::mutex> lock(mu_);
    if (broken_ || done_) return;
    if (sequence > 0) {
      ++sent;
      sent_at_[sequence] = Clock::now();  // the proxy's view: request ready -> answer
    }
    queue_.push_back({std::move(message), sequence, last});
    if (!writing_) StartNextLocked();
  }
  void StartNextLocked() {
    if (queue_.empty()) return;
    out_ = std::move(queue_.front().message);
    const bool last = queue_.front().last;
    queue_.pop_front();
    writing_ = true;
    if (last) {
      StartWriteLast(&out_, grpc::WriteOptions());
    } else {
      StartWrite(&out_);
    }
  }

  const pb::Hello hello_;
  grpc::ClientContext context_;
  pb::BrainMessage in_;
  pb::AgentMessage out_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Out> queue_;
  std::map<uint64_t, Clock::time_point> sent_at_;
  bool writing_ = false;
  bool broken_ = false;
  bool acked_ = false;
  bool done_ = false;
  grpc::Status status_;
};

struct RunResult {
  int sessions = 0;
  size_t decisions = 0;
  size_t failed = 0;
  size_t late40 = 0;
  size_t late100 = 0;
  double rtt[4] = {0, 0, 0, 0};    // p50, p95, p99, max (ms)
  double brain[4] = {0, 0, 0, 0};  // the same of Decision.timings.total_us
  double cpu_us_per_decision = 0;
  double cpu_share = 0;  // brain CPU seconds / wall seconds
  int swaps_ok = 0;
  int swaps_failed = 0;
  std::string swap_error;
  double load_before = 0;
};

double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double one = 0;
  in >> one;
  return one;
}

RunResult RunOnce(const std::vector<Stream>& streams, int sessions, int cycles, int swaps,
                  const std::string& brain_bin) {
  RunResult result;
  result.sessions = sessions;
  result.load_before = LoadAverage();
  std::unique_ptr<BrainProcess> brain =
      BrainProcess::Start(brain_bin, absl::GetFlag(FLAGS_workers), absl::GetFlag(FLAGS_brain_log));
  if (brain == nullptr) std::exit(1);
  const std::string target = absl::StrCat("127.0.0.1:", brain->port());

  std::vector<std::shared_ptr<grpc::Channel>> channels;
  std::vector<std::unique_ptr<pb::PlayerSession::Stub>> stubs;
  std::vector<std::unique_ptr<Player>> players;
  std::vector<std::pair<std::string, std::string>> teams;  // (match, team) pairs
  for (int i = 0; i < sessions; ++i) {
    grpc::ChannelArguments args;
    args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);  // one connection each, like a proxy
    channels.push_back(grpc::CreateCustomChannel(target, grpc::InsecureChannelCredentials(), args));
    stubs.push_back(pb::PlayerSession::NewStub(channels.back()));
    pb::Hello hello = streams[static_cast<size_t>(i) % streams.size()].hello;
    const int match = i / 22;
    const bool team_b = (i % 22) >= 11;
    hello.set_match_id(absl::StrCat("bench-m", match));
    hello.set_team_name(team_b ? "BENCH_B" : "BENCH_A");
    if (i % 11 == 0) teams.emplace_back(hello.match_id(), hello.team_name());
    players.push_back(std::make_unique<Player>(stubs.back().get(), hello));
  }
  const Clock::time_point ack_until = Clock::now() + std::chrono::seconds(30);
  for (auto& p : players) {
    if (!p->WaitAcked(ack_until)) {
      std::fprintf(stderr, "ss2d_load_bench: a session got no HelloAck: %s\n",
                   p->status().error_message().c_str());
    }
  }

  // Swaps, spread over the run.
  std::thread swapper;
  std::atomic<int> swaps_ok{0}, swaps_failed{0};
  std::string swap_error;
  const Clock::time_point t0 = Clock::now() + std::chrono::milliseconds(200);
  const double cpu0 = brain->CpuSeconds();
  if (swaps > 0) {
    swapper = std::thread([&] {
      auto admin =
          pb::BrainAdmin::NewStub(grpc::CreateChannel(target, grpc::InsecureChannelCredentials()));
      const auto span = std::chrono::milliseconds(100) * cycles;
      std::map<size_t, int> flips;
      for (int k = 0; k < swaps; ++k) {
        std::this_thread::sleep_until(t0 + span * (k + 1) / (swaps + 1));
        const size_t which = static_cast<size_t>(k) % teams.size();
        pb::SetStrategyRequest request;
        request.set_match_id(teams[which].first);
        request.set_team(teams[which].second);
        request.set_strategy(flips[which]++ % 2 == 0 ? "chain" : "rules");
        pb::SetStrategyResponse response;
        grpc::ClientContext context;
        context.AddMetadata("authorization", std::string("Bearer ") + kToken);
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
        const grpc::Status status = admin->SetStrategy(&context, request, &response);
        if (status.ok()) {
          ++swaps_ok;
        } else {
          ++swaps_failed;
          if (swap_error.empty()) {
            swap_error = absl::StrCat(status.error_code(), " ", status.error_message());
          }
        }
      }
    });
  }

  // The pacer: cycle k of session i at t0 + k * 100 ms + i * 100 ms / N.
  for (int k = 0; k < cycles; ++k) {
    for (int i = 0; i < sessions; ++i) {
      const auto at = t0 + std::chrono::milliseconds(100) * k +
                      std::chrono::microseconds(100'000LL * i / sessions);
      std::this_thread::sleep_until(at);
      const Stream& stream = streams[static_cast<size_t>(i) % streams.size()];
      pb::DecisionRequest request = stream.requests[static_cast<size_t>(k)];
      request.set_sequence(static_cast<uint64_t>(k) + 1);
      request.set_deadline_ms(absl::GetFlag(FLAGS_deadline_ms));
      players[static_cast<size_t>(i)]->Send(std::move(request));
    }
  }
  // Answers still on their way get 2 s.
  const Clock::time_point drain_until = Clock::now() + std::chrono::seconds(2);
  for (auto& p : players) {
    while (p->unanswered() > 0 && !p->done() && Clock::now() < drain_until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = brain->CpuSeconds() - cpu0;
  if (swapper.joinable()) swapper.join();
  for (auto& p : players) p->Finish();
  const Clock::time_point done_until = Clock::now() + std::chrono::seconds(5);
  for (auto& p : players) {
    if (!p->WaitDone(done_until)) p->Cancel();
  }
  for (auto& p : players) p->WaitDone(Clock::now() + std::chrono::seconds(5));

  std::vector<int64_t> rtt, total;
  for (auto& p : players) {
    rtt.insert(rtt.end(), p->round_trip_us_.begin(), p->round_trip_us_.end());
    total.insert(total.end(), p->brain_total_us_.begin(), p->brain_total_us_.end());
    result.failed += p->unanswered();
    const grpc::Status status = p->status();
    if (!status.ok()) {
      std::fprintf(stderr, "ss2d_load_bench: a stream ended: %d %s\n", status.error_code(),
                   status.error_message().c_str());
    }
  }
  result.decisions = rtt.size();
  for (const int64_t us : rtt) {
    if (us > 40'000) ++result.late40;
    if (us > 100'000) ++result.late100;
  }
  std::sort(rtt.begin(), rtt.end());
  std::sort(total.begin(), total.end());
  const double qs[4] = {0.50, 0.95, 0.99, 1.0};
  for (int q = 0; q < 4; ++q) {
    result.rtt[q] = Percentile(rtt, qs[q]) / 1000.0;
    result.brain[q] = Percentile(total, qs[q]) / 1000.0;
  }
  result.cpu_us_per_decision =
      result.decisions == 0 ? 0.0 : cpu * 1e6 / static_cast<double>(result.decisions);
  result.cpu_share = cpu / wall;
  result.swaps_ok = swaps_ok.load();
  result.swaps_failed = swaps_failed.load();
  result.swap_error = swap_error;
  players.clear();
  return result;
}

void PrintHeader() {
  std::printf(
      "| sessions | matches | decisions | failed | >40 ms | >100 ms | round trip p50 / p95 / p99 / "
      "max (ms) | brain total p50 / p95 / p99 / max (ms) | brain CPU / decision | brain CPU "
      "(cores) | load before |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void PrintRow(const RunResult& r) {
  std::printf(
      "| %d | %.1f | %zu | %zu | %zu | %zu | %.2f / %.2f / %.2f / %.1f | %.2f / %.2f / %.2f / %.1f "
      "| %.0f us | %.2f | %.1f |\n",
      r.sessions, r.sessions / 22.0, r.decisions, r.failed, r.late40, r.late100, r.rtt[0], r.rtt[1],
      r.rtt[2], r.rtt[3], r.brain[0], r.brain[1], r.brain[2], r.brain[3], r.cpu_us_per_decision,
      r.cpu_share, r.load_before);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  std::string brain_bin = absl::GetFlag(FLAGS_brain_bin);
  if (brain_bin.empty()) {
    brain_bin = (std::filesystem::path(argv[0]).parent_path() / "ss2d-brain").string();
  }
  absl::StatusOr<std::vector<std::string>> files =
      ss2d::serving::RecordingFiles(absl::GetFlag(FLAGS_recordings));
  if (!files.ok()) {
    std::fprintf(stderr, "ss2d_load_bench: %s\n", std::string(files.status().message()).c_str());
    return 1;
  }
  std::vector<Stream> streams;
  size_t shortest = SIZE_MAX;
  for (const std::string& file : *files) {
    absl::StatusOr<ss2d::serving::Recording> recording = ss2d::serving::ReadRecording(file);
    if (!recording.ok()) {
      std::fprintf(stderr, "ss2d_load_bench: %s\n",
                   std::string(recording.status().message()).c_str());
      return 1;
    }
    Stream stream;
    stream.hello = recording->entries.front().hello();
    int to_skip = absl::GetFlag(FLAGS_skip);
    for (const pb::RecordEntry& entry : recording->entries) {
      if (!entry.has_decision()) continue;
      if (to_skip > 0) {
        --to_skip;
        continue;
      }
      stream.requests.push_back(entry.decision().request());
    }
    shortest = std::min(shortest, stream.requests.size());
    streams.push_back(std::move(stream));
  }
  int cycles = absl::GetFlag(FLAGS_cycles);
  if (static_cast<size_t>(cycles) > shortest) {
    std::fprintf(stderr, "ss2d_load_bench: the recordings hold %zu cycles; running %zu\n", shortest,
                 shortest);
    cycles = static_cast<int>(shortest);
  }
  const int swaps = absl::GetFlag(FLAGS_swaps);
  std::printf("ss2d_load_bench: %zu recorded players (%s), %d cycles of 100 ms per run, brain %s\n",
              streams.size(), absl::GetFlag(FLAGS_recordings).c_str(), cycles, brain_bin.c_str());

  PrintHeader();
  std::vector<RunResult> results;
  if (absl::GetFlag(FLAGS_find_max)) {
    int best = 0;
    for (int matches = 1; matches <= absl::GetFlag(FLAGS_max_matches); ++matches) {
      RunResult r = RunOnce(streams, matches * 22, cycles, swaps, brain_bin);
      PrintRow(r);
      results.push_back(r);
      if (r.rtt[2] >= absl::GetFlag(FLAGS_p99_limit_ms) || r.failed > 0) break;
      best = matches;
    }
    std::printf(
        "largest number of concurrent matches with p99 round trip < %.1f ms: %d (%d "
        "sessions)\n",
        absl::GetFlag(FLAGS_p99_limit_ms), best, best * 22);
  } else {
    for (const absl::string_view n : absl::StrSplit(absl::GetFlag(FLAGS_sessions), ',')) {
      int sessions = 0;
      if (!absl::SimpleAtoi(n, &sessions) || sessions <= 0) {
        std::fprintf(stderr, "ss2d_load_bench: bad --sessions entry '%s'\n",
                     std::string(n).c_str());
        return 2;
      }
      RunResult r = RunOnce(streams, sessions, cycles, swaps, brain_bin);
      PrintRow(r);
      results.push_back(r);
    }
  }
  if (swaps > 0) {
    for (const RunResult& r : results) {
      std::printf(
          "swaps at %d sessions: %d SetStrategy calls ok, %d failed%s%s; decisions failed "
          "%zu, late (>40 ms) %zu\n",
          r.sessions, r.swaps_ok, r.swaps_failed, r.swap_error.empty() ? "" : " (first: ",
          r.swap_error.empty() ? "" : (r.swap_error + ")").c_str(), r.failed, r.late40);
    }
  }
  return 0;
}
