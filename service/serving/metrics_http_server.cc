#include "service/serving/metrics_http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"

namespace ss2d::serving {
namespace {

absl::Status Errno(absl::string_view what) {
  return absl::UnavailableError(absl::StrCat(what, ": ", std::strerror(errno)));
}

absl::StatusOr<sockaddr_in> ParseListen(const std::string& listen) {
  std::string host = "127.0.0.1";
  absl::string_view port_text = listen;
  const size_t colon = listen.rfind(':');
  if (colon != std::string::npos) {
    host = listen.substr(0, colon);
    port_text = absl::string_view(listen).substr(colon + 1);
  }
  if (host.empty() || host == "localhost") host = "127.0.0.1";
  int port = 0;
  if (!absl::SimpleAtoi(port_text, &port) || port < 0 || port > 65535) {
    return absl::InvalidArgumentError(absl::StrCat("bad metrics port in '", listen, "'"));
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("metrics host '", host, "' is not an IPv4 address"));
  }
  return address;
}

int MillisLeft(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  return left.count() < 0 ? 0 : static_cast<int>(left.count());
}

std::string Response(absl::string_view status, absl::string_view content_type,
                     absl::string_view body) {
  return absl::StrCat("HTTP/1.1 ", status, "\r\nContent-Type: ", content_type,
                      "\r\nContent-Length: ", body.size(), "\r\nConnection: close\r\n\r\n", body);
}

}  // namespace

absl::StatusOr<std::unique_ptr<MetricsHttpServer>> MetricsHttpServer::Start(
    Options options, std::function<std::string()> render) {
  absl::StatusOr<sockaddr_in> address = ParseListen(options.listen);
  if (!address.ok()) return address.status();
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Errno("metrics socket");
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (bind(fd, reinterpret_cast<const sockaddr*>(&*address), sizeof(*address)) != 0 ||
      listen(fd, 16) != 0) {
    absl::Status status = Errno(absl::StrCat("metrics listen on ", options.listen));
    close(fd);
    return status;
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  int wake[2];
  if (pipe2(wake, O_CLOEXEC) != 0) {
    absl::Status status = Errno("metrics pipe");
    close(fd);
    return status;
  }
  return std::unique_ptr<MetricsHttpServer>(new MetricsHttpServer(
      std::move(options), std::move(render), fd, wake[0], wake[1], ntohs(bound.sin_port)));
}

MetricsHttpServer::MetricsHttpServer(Options options, std::function<std::string()> render,
                                     int listen_fd, int wake_read, int wake_write, int port)
    : options_(std::move(options)),
      render_(std::move(render)),
      listen_fd_(listen_fd),
      wake_read_(wake_read),
      wake_write_(wake_write),
      port_(port) {
  thread_ = std::thread([this] { Loop(); });
}

MetricsHttpServer::~MetricsHttpServer() { Stop(); }

void MetricsHttpServer::Stop() {
  std::call_once(stop_once_, [this] {
    const char byte = 'x';
    while (write(wake_write_, &byte, 1) < 0 && errno == EINTR) {
    }
    thread_.join();
    close(listen_fd_);
    close(wake_read_);
    close(wake_write_);
  });
}

void MetricsHttpServer::Loop() {
  while (true) {
    pollfd fds[2] = {{listen_fd_, POLLIN, 0}, {wake_read_, POLLIN, 0}};
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (fds[1].revents != 0) return;
    if ((fds[0].revents & POLLIN) == 0) continue;
    const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) continue;
    Serve(fd);
    close(fd);
  }
}

void MetricsHttpServer::Serve(int fd) {
  const auto deadline =
      std::chrono::steady_clock::now() + absl::ToChronoMilliseconds(options_.io_timeout);
  std::string request;
  char buffer[2048];
  bool complete = false;
  while (!complete && request.size() <= options_.max_request_bytes) {
    pollfd p = {fd, POLLIN, 0};
    const int ready = poll(&p, 1, MillisLeft(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return;  // too slow, or an error: drop it
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) break;  // closed before the end of the headers
    request.append(buffer, static_cast<size_t>(n));
    complete =
        request.find("\r\n\r\n") != std::string::npos || request.find("\n\n") != std::string::npos;
  }

  std::string answer;
  const std::vector<absl::string_view> words = absl::StrSplit(
      absl::string_view(request).substr(0, request.find_first_of("\r\n")), ' ', absl::SkipEmpty());
  if (!complete || words.size() != 3 || !absl::StartsWith(words[2], "HTTP/1.")) {
    answer = Response("400 Bad Request", "text/plain", "bad request\n");
  } else if (words[0] != "GET" && words[0] != "HEAD") {
    answer = Response("405 Method Not Allowed", "text/plain", "only GET\n");
  } else {
    const absl::string_view path = words[1].substr(0, words[1].find('?'));
    if (path == "/metrics") {
      answer = Response("200 OK", "text/plain; version=0.0.4; charset=utf-8", render_());
    } else if (path == "/") {
      answer = Response("200 OK", "text/html",
                        "<html><body><a href=\"/metrics\">/metrics</a></body></html>\n");
    } else {
      answer = Response("404 Not Found", "text/plain", "not found\n");
    }
    if (words[0] == "HEAD") answer.resize(answer.find("\r\n\r\n") + 4);
  }

  size_t sent = 0;
  while (sent < answer.size()) {
    pollfd p = {fd, POLLOUT, 0};
    const int ready = poll(&p, 1, MillisLeft(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return;
    const ssize_t n = send(fd, answer.data() + sent, answer.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return;
    sent += static_cast<size_t>(n);
  }
  shutdown(fd, SHUT_WR);
}

}  // namespace ss2d::serving
