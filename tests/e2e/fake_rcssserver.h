// FakeRcssserver: a stand-in for rcssserver that replays a recorded
// transcript to one player over UDP on 127.0.0.1 and records its answers.
//
// Contract: Start() binds the init port (127.0.0.1, an ephemeral port) and
// starts one thread that
// 1. waits for the player's init (or reconnect),
// 2. answers from a NEW socket (the dedicated port, as rcssserver does) and
//    sends the transcript's datagrams from there;
// 3. synch mode: after each (think) waits up to think_timeout_ms (1.25 s,
//    like the server) for a datagram with (done), recording every datagram
//    received for that think; real-time mode: sends each datagram at its
//    recorded time and files what it receives under the latest sense_body;
// 4. finally sends (hear T referee time_up) and waits for (bye).
// Wait() joins the thread; result() is valid after it. after_think runs on
// the server's thread after each (think) was answered (or timed out), with
// the 0-based index of that think.
#ifndef SS2D_TESTS_E2E_FAKE_RCSSSERVER_H_
#define SS2D_TESTS_E2E_FAKE_RCSSSERVER_H_

#include <netinet/in.h>

#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"

namespace ss2d::e2e {

struct Transcript {
  std::vector<std::string> datagrams;
  // Seconds since the first datagram; only from annotated transcripts.
  std::vector<double> times;
};

// X.txt: one datagram per line, "\n" written as two characters.
absl::StatusOr<Transcript> LoadTranscript(const std::string& path);
// X.annotated.txt: the server -> player datagrams with their times.
absl::StatusOr<Transcript> LoadAnnotatedPlayerStream(const std::string& path);

struct FakeServerOptions {
  bool synch = true;
  // How many players to accept on the init port (each gets its own
  // dedicated port and replay thread; unums 1..players in connection order).
  int players = 1;
  int think_timeout_ms = 1250;
  int init_timeout_ms = 10000;
  // Pause after the init parameters (gives the proxy time to reach its brain).
  int params_pause_ms = 300;
  // Synch mode: pause after each answered think.
  int cycle_pause_ms = 0;
  int bye_timeout_ms = 3000;
  // false: end silently (as if the server went away) instead of time_up.
  bool send_time_up = true;
  std::function<void(int think_index)> after_think;
};

// One decision point: a (think) in synch mode, a sense_body in real time.
struct DecisionPoint {
  std::string trigger;   // the datagram that opened it (first 40 characters)
  bool saw_see = false;  // real time: a see followed in the same cycle
  std::vector<std::string> received;
  bool done = false;  // a received datagram held (done)
};

struct FakeServerResult {
  bool got_init = false;
  std::string init;
  std::vector<DecisionPoint> points;
  std::vector<std::string> before_first_point;
  std::vector<std::string> after_time_up;
  int sent_to_init_port_after_init = 0;
  bool got_bye = false;
  std::string error;
};

class FakeRcssserver {
 public:
  static absl::StatusOr<std::unique_ptr<FakeRcssserver>> Start(Transcript transcript,
                                                               FakeServerOptions options);
  ~FakeRcssserver();
  int port() const { return port_; }
  void Wait();
  const FakeServerResult& result(size_t player = 0) const { return results_[player]; }

 private:
  FakeRcssserver(int init_fd, int port, Transcript transcript, FakeServerOptions options);
  void Run();
  void ServePlayer(size_t k, const sockaddr_in& from, const std::string& init);
  void RunSynch(int fd, size_t k, size_t first_after_params, FakeServerResult& result);
  void RunRealTime(int fd, size_t first_after_params, FakeServerResult& result);

  int init_fd_;
  int port_;
  Transcript transcript_;
  FakeServerOptions options_;
  std::vector<FakeServerResult> results_;
  std::thread thread_;
};

}  // namespace ss2d::e2e

#endif  // SS2D_TESTS_E2E_FAKE_RCSSSERVER_H_
