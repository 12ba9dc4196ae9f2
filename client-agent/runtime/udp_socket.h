// UdpSocket: the proxy's one non-blocking UDP socket towards rcssserver.
//
// Contract: Open() binds an ephemeral local port (127.0.0.1 when the server
// is on loopback, any address otherwise) and sets the server's init address
// as the peer. Send() writes one NUL-terminated datagram to the current
// peer. Receive() returns a queued datagram at once (one recvfrom), else
// waits with poll() up to the given timeout and never blocks longer. After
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
  // One recvfrom; nullopt when nothing is queued.
  absl::StatusOr<std::optional<Datagram>> ReceiveQueued();
  int fd_;
  sockaddr_in peer_;
};

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_UDP_SOCKET_H_
