// UdpSocket against a plain UDP socket on 127.0.0.1 standing in for
// rcssserver: datagrams come back in order and without their NUL whichever
// wait path Receive() takes (none, poll(), the receive timeout), and a wait
// with nothing queued returns empty, not before its timeout and not never.
#include "client-agent/runtime/udp_socket.h"

#include <netinet/in.h>

#include <chrono>
#include <optional>
#include <string>

#include "gtest/gtest.h"
#include "tests/e2e/test_udp_socket.h"

namespace ss2d::agent {
namespace {

using e2e::TestSocket;

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

TEST(UdpSocketTest, EveryWaitPathReturnsTheDatagramsInOrder) {
  TestSocket server;
  auto socket = UdpSocket::Open("127.0.0.1", server.port());
  ASSERT_TRUE(socket.ok()) << socket.status();
  UdpSocket& s = **socket;
  auto empty = s.Receive(0);
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->has_value());

  ASSERT_TRUE(s.Send("(init T (version 18))").ok());
  sockaddr_in client{};
  EXPECT_EQ(server.Receive(1000, &client), "(init T (version 18))");
  // A burst, as rcssserver sends a cycle's messages; read with the long
  // wait, the short one and none, in turn, and the long one again.
  for (const std::string m : {"(sense_body 1)", "(see 1)", "(hear 1 referee play_on)", "(think)"}) {
    server.Send(m, client);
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
  server.Send("(sense_body 2)", client);
  auto next = s.Receive(200);
  ASSERT_TRUE(next.ok());
  ASSERT_TRUE(next->has_value());
  EXPECT_EQ((*next)->text, "(sense_body 2)");
}

TEST(UdpSocketTest, AWaitWithNothingQueuedEndsAtItsTimeout) {
  TestSocket server;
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
