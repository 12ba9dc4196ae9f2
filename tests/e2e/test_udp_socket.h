// TestSocket: one bound loopback UDP socket standing in for rcssserver in
// the proxy's and the coach's tests; closed at scope exit.
#ifndef SS2D_TESTS_E2E_TEST_UDP_SOCKET_H_
#define SS2D_TESTS_E2E_TEST_UDP_SOCKET_H_

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>
#include <string>

namespace ss2d::e2e {

class TestSocket {
 public:
  TestSocket() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    socklen_t len = sizeof(addr);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
  }
  ~TestSocket() { close(fd_); }
  int port() const { return port_; }

  // The next datagram within timeout_ms (its sender in *from).
  std::optional<std::string> Receive(int timeout_ms, sockaddr_in* from = nullptr) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buf[8192];
    sockaddr_in sender{};
    socklen_t len = sizeof(sender);
    const ssize_t n =
        recvfrom(fd_, buf, sizeof(buf), 0, reinterpret_cast<sockaddr*>(&sender), &len);
    if (n < 0) return std::nullopt;
    if (from != nullptr) *from = sender;
    std::string text(buf, static_cast<size_t>(n));
    while (!text.empty() && text.back() == '\0') text.pop_back();
    return text;
  }
  void Send(const std::string& text, const sockaddr_in& to) {
    sendto(fd_, text.c_str(), text.size() + 1, 0, reinterpret_cast<const sockaddr*>(&to),
           sizeof(to));
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace ss2d::e2e

#endif  // SS2D_TESTS_E2E_TEST_UDP_SOCKET_H_
