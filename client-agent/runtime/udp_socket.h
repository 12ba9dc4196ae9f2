// UdpSocket: the proxy's one UDP socket towards rcssserver.
//
// Contract: Open() binds an ephemeral local port (127.0.0.1 when the server
// is on loopback, any address otherwise) and sets the server's init address
// as the peer. Send() writes one NUL-terminated datagram to the current
// peer and never blocks. Receive() returns a queued datagram at once, else
// waits up to the given timeout: short ones with poll(), never longer;
// from 20 ms in recvfrom with the socket's receive timeout, which may run
// a kernel tick (a few ms) over; with the same timeout as the last call
// that is one recvfrom whether a datagram is queued or not. After
// the init reply, UseSenderAsPeer() switches the peer to the address the
// reply came from (rcssserver's dedicated port for this player).
// Not thread-safe: owned by the UDP loop.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_UDP_SOCKET_H_
#define SS2D_CLIENT_AGENT_RUNTIME_UDP_SOCKET_H_

#include <netinet/in.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace ss2d::agent {

struct Datagram {
  std::string text;  // without the trailing NUL
  sockaddr_in from{};
};

class UdpSocket {
 public:
  // `host` is a dotted IPv4 address or a resolvable name.
  static absl::StatusOr<std::unique_ptr<UdpSocket>> Open(const std::string& host, int port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  absl::Status Send(std::string_view text);
  // nullopt when nothing arrived within timeout_ms (>= 0).
  absl::StatusOr<std::optional<Datagram>> Receive(int timeout_ms);
  void UseSenderAsPeer(const sockaddr_in& from);
  // The peer's port now (the init port until UseSenderAsPeer).
  int peer_port() const;
  int local_port() const;

 private:
  UdpSocket(int fd, const sockaddr_in& peer) : fd_(fd), peer_(peer) {}
  // One recvfrom with `flags`; nullopt when nothing came (EAGAIN).
  absl::StatusOr<std::optional<Datagram>> ReceiveOnce(int flags);
  int fd_;
  sockaddr_in peer_;
  int receive_timeout_ms_ = 0;  // SO_RCVTIMEO now; 0 = none set (blocks)
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_UDP_SOCKET_H_
