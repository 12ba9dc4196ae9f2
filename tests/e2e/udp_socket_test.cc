// UdpSocket against a plain UDP socket on 127.0.0.1 standing in for
// rcssserver: datagrams come back in order and without their NUL whichever
// wait path Receive() takes (none, poll(), the receive timeout), and a wait
// with nothing queued returns empty, not before its timeout and not never.
#include "client-agent/runtime/udp_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "gtest/gtest.h"

namespace ss2d::agent {
namespace {

class FakeServerSocket {
 public:
  FakeServerSocket() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    socklen_t len = sizeof(addr);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
  }
  ~FakeServerSocket() { close(fd_); }
  int port() const { return port_; }
  // Waits for one datagram and remembers its sender.
  std::string Receive() {
    char buffer[256];
    socklen_t len = sizeof(client_);
    const ssize_t n =
        recvfrom(fd_, buffer, sizeof(buffer), 0, reinterpret_cast<sockaddr*>(&client_), &len);
    return n > 0 ? std::string(buffer, static_cast<size_t>(n)) : std::string();
  }
  void Send(const std::string& text) {
    const std::string with_nul = text + '\0';
    sendto(fd_, with_nul.data(), with_nul.size(), 0, reinterpret_cast<sockaddr*>(&client_),
           sizeof(client_));
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  sockaddr_in client_{};
};

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

TEST(UdpSocketTest, EveryWaitPathReturnsTheDatagramsInOrder) {
  FakeServerSocket server;
  auto socket = UdpSocket::Open("127.0.0.1", server.port());
  ASSERT_TRUE(socket.ok()) << socket.status();
  UdpSocket& s = **socket;
  auto empty = s.Receive(0);
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->has_value());

  ASSERT_TRUE(s.Send("(init T (version 18))").ok());
  EXPECT_EQ(server.Receive(), std::string("(init T (version 18))") + '\0');
  // A burst, as rcssserver sends a cycle's messages; read with the long
  // wait, the short one and none, in turn, and the long one again.
  for (const std::string m : {"(sense_body 1)", "(see 1)", "(hear 1 referee play_on)", "(think)"}) {
    server.Send(m);
  }
  const int waits[] = {100, 5, 0, 100};
  const char* expected[] = {"(sense_body 1)", "(see 1)", "(hear 1 referee play_on)", "(think)"};
  for (int i = 0; i < 4; ++i) {
    std::optional<Datagram> d;
    // A datagram sent may take a moment to be queued: Receive(0) may miss it.
    for (int tries = 0; tries < 100 && !d; ++tries) {
      auto r = s.Receive(waits[i]);
      ASSERT_TRUE(r.ok()) << r.status();
      d = *r;
    }
    ASSERT_TRUE(d.has_value()) << "wait " << waits[i];
    EXPECT_EQ(d->text, expected[i]);
  }
  // Sent while the socket waits with the receive timeout.
  server.Send("(sense_body 2)");
  auto next = s.Receive(200);
  ASSERT_TRUE(next.ok());
  ASSERT_TRUE(next->has_value());
  EXPECT_EQ((*next)->text, "(sense_body 2)");
}

TEST(UdpSocketTest, AWaitWithNothingQueuedEndsAtItsTimeout) {
  FakeServerSocket server;
  auto socket = UdpSocket::Open("127.0.0.1", server.port());
  ASSERT_TRUE(socket.ok()) << socket.status();
  for (const int timeout_ms : {60, 8, 60, 30}) {
    const auto start = std::chrono::steady_clock::now();
    auto r = (*socket)->Receive(timeout_ms);
    const double waited = MsSince(start);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_FALSE(r->has_value());
    // Not early (a caller's loop would spin), and not without end.
    EXPECT_GE(waited, timeout_ms - 1.0) << "timeout " << timeout_ms;
    EXPECT_LT(waited, timeout_ms + 1000.0) << "timeout " << timeout_ms;
  }
}

}  // namespace
}  // namespace ss2d::agent
