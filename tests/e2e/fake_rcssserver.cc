#include "tests/e2e/fake_rcssserver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace ss2d::e2e {
namespace {

using Clock = std::chrono::steady_clock;

std::string Unescape(const std::string& line) {
  std::string out;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == 'n') {
      out.push_back('\n');
      ++i;
    } else {
      out.push_back(line[i]);
    }
  }
  return out;
}

bool StartsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

bool IsParam(const std::string& d) {
  return StartsWith(d, "(server_param") || StartsWith(d, "(player_param") ||
         StartsWith(d, "(player_type") || StartsWith(d, "(change_player_type") ||
         StartsWith(d, "(init") || StartsWith(d, "(reconnect") || d == "(ok synch_see)";
}

int OpenSocket(int* port) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return -1;
  }
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  *port = ntohs(addr.sin_port);
  return fd;
}

struct Received {
  std::string text;
  sockaddr_in from{};
};

std::optional<Received> ReceiveOne(int fd, int timeout_ms) {
  pollfd pfd{fd, POLLIN, 0};
  if (poll(&pfd, 1, timeout_ms < 0 ? 0 : timeout_ms) <= 0) return std::nullopt;
  char buffer[8193];
  Received r;
  socklen_t len = sizeof(r.from);
  const ssize_t n = recvfrom(fd, buffer, 8192, 0, reinterpret_cast<sockaddr*>(&r.from), &len);
  if (n < 0) return std::nullopt;
  size_t size = static_cast<size_t>(n);
  while (size > 0 && buffer[size - 1] == '\0') --size;
  r.text.assign(buffer, size);
  return r;
}

int MsUntil(Clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return ms < 0 ? 0 : static_cast<int>(ms);
}

int SensationTime(const std::string& d) {
  int t = 0;
  if (std::sscanf(d.c_str(), "(sense_body %d", &t) == 1) return t;
  return -1;
}

}  // namespace

absl::StatusOr<Transcript> LoadTranscript(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError("cannot open " + path);
  Transcript t;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) t.datagrams.push_back(Unescape(line));
  }
  return t;
}

absl::StatusOr<Transcript> LoadAnnotatedPlayerStream(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError("cannot open " + path);
  Transcript t;
  std::string line;
  double first = -1;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double time = 0;
    std::string socket_name, direction;
    if (!(fields >> time >> socket_name >> direction)) continue;
    if (socket_name != "player" || direction != "<<") continue;
    std::string rest;
    std::getline(fields, rest);
    const size_t start = rest.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    if (first < 0) first = time;
    t.datagrams.push_back(Unescape(rest.substr(start)));
    t.times.push_back(time - first);
  }
  if (t.datagrams.empty()) return absl::InvalidArgumentError("no player datagrams in " + path);
  return t;
}

absl::StatusOr<std::unique_ptr<FakeRcssserver>> FakeRcssserver::Start(Transcript transcript,
                                                                      FakeServerOptions options) {
  if (transcript.datagrams.empty()) return absl::InvalidArgumentError("empty transcript");
  if (!options.synch && transcript.times.size() != transcript.datagrams.size()) {
    return absl::InvalidArgumentError("real-time replay needs an annotated transcript");
  }
  int port = 0;
  const int fd = OpenSocket(&port);
  if (fd < 0) return absl::UnavailableError(std::string("socket: ") + std::strerror(errno));
  std::unique_ptr<FakeRcssserver> server(
      new FakeRcssserver(fd, port, std::move(transcript), std::move(options)));
  server->thread_ = std::thread([s = server.get()] { s->Run(); });
  return server;
}

FakeRcssserver::FakeRcssserver(int init_fd, int port, Transcript transcript,
                               FakeServerOptions options)
    : init_fd_(init_fd),
      port_(port),
      transcript_(std::move(transcript)),
      options_(std::move(options)) {
  results_.resize(static_cast<size_t>(std::max(1, options_.players)));
}

FakeRcssserver::~FakeRcssserver() {
  Wait();
  close(init_fd_);
}

void FakeRcssserver::Wait() {
  if (thread_.joinable()) thread_.join();
}

void FakeRcssserver::Run() {
  std::vector<std::thread> players;
  for (size_t k = 0; k < results_.size(); ++k) {
    std::optional<Received> init = ReceiveOne(init_fd_, options_.init_timeout_ms);
    if (!init) {
      for (size_t j = k; j < results_.size(); ++j) results_[j].error = "no init received";
      break;
    }
    players.emplace_back([this, k, init = *init] { ServePlayer(k, init.from, init.text); });
  }
  for (std::thread& t : players) t.join();
  // Anything sent to the init port after the inits is a protocol error.
  while (ReceiveOne(init_fd_, 0)) ++results_[0].sent_to_init_port_after_init;
}

void FakeRcssserver::ServePlayer(size_t k, const sockaddr_in& from, const std::string& text) {
  FakeServerResult& result_ = results_[k];
  Received init_message{text, from};
  const Received* init = &init_message;
  result_.got_init = true;
  result_.init = init->text;
  int dedicated_port = 0;
  const int fd = OpenSocket(&dedicated_port);
  if (fd < 0) {
    result_.error = "cannot open the dedicated socket";
    return;
  }
  if (connect(fd, reinterpret_cast<const sockaddr*>(&init->from), sizeof(init->from)) != 0) {
    result_.error = "cannot connect the dedicated socket";
    close(fd);
    return;
  }
  // The init reply and the parameters, from the new port.
  size_t i = 0;
  while (i < transcript_.datagrams.size() && IsParam(transcript_.datagrams[i])) {
    std::string d = transcript_.datagrams[i];
    char side = 'l';
    int unum = 0;
    char mode[64] = {0};
    if (i == 0 && std::sscanf(d.c_str(), "(init %c %d %63[a-z_])", &side, &unum, mode) == 3) {
      // Uniform numbers in connection order, as rcssserver assigns them.
      d = std::string("(init ") + side + " " + std::to_string(k + 1) + " " + mode + ")";
      // A reconnect gets rcssserver's reconnect reply (the unum is kept).
      if (StartsWith(text, "(reconnect")) d = std::string("(reconnect ") + side + " " + mode + ")";
    }
    send(fd, d.c_str(), d.size() + 1, 0);
    ++i;
  }
  const size_t first_after_params = i;
  std::this_thread::sleep_for(std::chrono::milliseconds(options_.params_pause_ms));
  if (options_.synch) {
    RunSynch(fd, k, first_after_params, result_);
  } else {
    RunRealTime(fd, first_after_params, result_);
  }
  // The end of the match.
  int last_time = 0;
  for (const std::string& d : transcript_.datagrams) {
    const int t = SensationTime(d);
    if (t >= 0) last_time = t;
  }
  if (result_.got_bye) {
    close(fd);
    return;
  }
  const std::string time_up = "(hear " + std::to_string(last_time + 1) + " referee time_up)";
  if (options_.send_time_up) send(fd, time_up.c_str(), time_up.size() + 1, 0);
  const auto until = Clock::now() + std::chrono::milliseconds(options_.bye_timeout_ms);
  while (!result_.got_bye && Clock::now() < until) {
    std::optional<Received> r = ReceiveOne(fd, MsUntil(until));
    if (!r) continue;
    if (r->text.find("(bye)") != std::string::npos) {
      result_.got_bye = true;
    } else {
      result_.after_time_up.push_back(r->text);
    }
  }
  close(fd);
}

void FakeRcssserver::RunSynch(int fd, size_t k, size_t first_after_params,
                              FakeServerResult& result_) {
  auto file = [&](const std::string& text) {
    if (text.find("(bye)") != std::string::npos) {
      result_.got_bye = true;  // the player left: the replay ends
      return;
    }
    if (result_.points.empty()) {
      result_.before_first_point.push_back(text);
    } else {
      result_.points.back().received.push_back(text);
      if (text.find("(done)") != std::string::npos) result_.points.back().done = true;
    }
  };
  int think_index = 0;
  for (size_t i = first_after_params; i < transcript_.datagrams.size(); ++i) {
    // Whatever arrived meanwhile belongs to the previous point.
    while (std::optional<Received> r = ReceiveOne(fd, 0)) file(r->text);
    if (result_.got_bye) return;
    const std::string& d = transcript_.datagrams[i];
    send(fd, d.c_str(), d.size() + 1, 0);
    if (d != "(think)") continue;
    DecisionPoint point;
    point.trigger = "(think)";
    result_.points.push_back(point);
    const auto until = Clock::now() + std::chrono::milliseconds(options_.think_timeout_ms);
    while (!result_.points.back().done && !result_.got_bye && Clock::now() < until) {
      if (std::optional<Received> r = ReceiveOne(fd, MsUntil(until))) file(r->text);
    }
    if (options_.after_think && k == 0) options_.after_think(think_index);
    ++think_index;
    if (options_.cycle_pause_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(options_.cycle_pause_ms));
    }
  }
  // Late answers to the last think.
  while (std::optional<Received> r = ReceiveOne(fd, 50)) file(r->text);
}

void FakeRcssserver::RunRealTime(int fd, size_t first_after_params, FakeServerResult& result_) {
  auto file = [&](const std::string& text) {
    if (result_.points.empty()) {
      result_.before_first_point.push_back(text);
    } else {
      result_.points.back().received.push_back(text);
      if (text.find("(done)") != std::string::npos) result_.points.back().done = true;
    }
  };
  const auto start = Clock::now();
  const double base = transcript_.times[first_after_params];
  for (size_t i = first_after_params; i < transcript_.datagrams.size(); ++i) {
    const auto when = start + std::chrono::microseconds(
                                  static_cast<int64_t>((transcript_.times[i] - base) * 1e6));
    while (Clock::now() < when) {
      if (std::optional<Received> r = ReceiveOne(fd, MsUntil(when))) file(r->text);
    }
    const std::string& d = transcript_.datagrams[i];
    send(fd, d.c_str(), d.size() + 1, 0);
    if (StartsWith(d, "(sense_body")) {
      DecisionPoint point;
      point.trigger = d.substr(0, 40);
      result_.points.push_back(point);
    } else if (StartsWith(d, "(see") && !result_.points.empty()) {
      result_.points.back().saw_see = true;
    }
  }
  // The last cycle's answer.
  const auto until = Clock::now() + std::chrono::milliseconds(400);
  while (Clock::now() < until) {
    if (std::optional<Received> r = ReceiveOne(fd, MsUntil(until))) file(r->text);
  }
}

}  // namespace ss2d::e2e
