#include "client-agent/runtime/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace ss2d::agent {
namespace {

absl::Status ErrnoStatus(const char* what) {
  return absl::UnavailableError(absl::StrCat(what, ": ", std::strerror(errno)));
}

sockaddr* AsSockaddr(sockaddr_in* addr) { return reinterpret_cast<sockaddr*>(addr); }

constexpr size_t kMaxDatagram = 8192;
// SO_RCVTIMEO runs on the kernel's tick (rounded up by up to a tick, 4 ms
// at HZ 250): waits shorter than this poll() instead.
constexpr int kMinBlockingTimeoutMs = 20;

}  // namespace

absl::StatusOr<std::unique_ptr<UdpSocket>> UdpSocket::Open(const std::string& host, int port) {
  if (port <= 0 || port > 65535) {
    return absl::InvalidArgumentError(absl::StrCat("bad port ", port));
  }
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &peer.sin_addr) != 1) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* result = nullptr;
    const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &result);
    if (rc != 0 || result == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("cannot resolve host '", host, "': ", gai_strerror(rc)));
    }
    peer.sin_addr = reinterpret_cast<sockaddr_in*>(result->ai_addr)->sin_addr;
    freeaddrinfo(result);
  }

  // Blocking, with a receive timeout (Receive); reads that must not wait
  // and every send pass MSG_DONTWAIT.
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return ErrnoStatus("socket");
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = 0;
  const bool loopback = (ntohl(peer.sin_addr.s_addr) >> 24) == 127;
  local.sin_addr.s_addr = htonl(loopback ? INADDR_LOOPBACK : INADDR_ANY);
  if (bind(fd, AsSockaddr(&local), sizeof(local)) != 0) {
    absl::Status status = ErrnoStatus("bind");
    close(fd);
    return status;
  }
  return std::unique_ptr<UdpSocket>(new UdpSocket(fd, peer));
}

UdpSocket::~UdpSocket() { close(fd_); }

absl::Status UdpSocket::Send(std::string_view text) {
  std::string buffer(text);
  buffer.push_back('\0');
  const ssize_t sent =
      sendto(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT, AsSockaddr(&peer_), sizeof(peer_));
  if (sent < 0) return ErrnoStatus("sendto");
  if (static_cast<size_t>(sent) != buffer.size()) {
    return absl::UnavailableError("sendto: short write");
  }
  return absl::OkStatus();
}

absl::StatusOr<std::optional<Datagram>> UdpSocket::Receive(int timeout_ms) {
  if (timeout_ms <= 0) return ReceiveOnce(MSG_DONTWAIT);
  // Waits of kMinBlockingTimeoutMs and more block in recvfrom up to the
  // socket's receive timeout (SO_RCVTIMEO). With the timeout of the last
  // wait one recvfrom returns a queued datagram or waits for the next: in
  // synch mode every wait is the same, so a cycle's datagrams cost one
  // system call each, where a read that finds nothing, a poll() and the read
  // again cost three per wake-up. Shorter waits (real-time mode's wait for
  // the see) poll(), to the millisecond. Either way a queued datagram is
  // read first, without a new timeout or a poll.
  const bool blocking = timeout_ms >= kMinBlockingTimeoutMs;
  if (!blocking || timeout_ms != receive_timeout_ms_) {
    absl::StatusOr<std::optional<Datagram>> queued = ReceiveOnce(MSG_DONTWAIT);
    if (!queued.ok() || queued->has_value()) return queued;
    if (!blocking) {
      pollfd pfd{};
      pfd.fd = fd_;
      pfd.events = POLLIN;
      const int ready = poll(&pfd, 1, timeout_ms);
      if (ready < 0) {
        if (errno == EINTR) return std::optional<Datagram>();
        return ErrnoStatus("poll");
      }
      if (ready == 0) return std::optional<Datagram>();
      return ReceiveOnce(MSG_DONTWAIT);
    }
    timeval tv{};
    tv.tv_sec = timeout_ms / 1000;
    tv.tv_usec = static_cast<suseconds_t>(timeout_ms % 1000) * 1000;
    if (setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv)) != 0) {
      return ErrnoStatus("setsockopt(SO_RCVTIMEO)");
    }
    receive_timeout_ms_ = timeout_ms;
  }
  return ReceiveOnce(0);
}

absl::StatusOr<std::optional<Datagram>> UdpSocket::ReceiveOnce(int flags) {
  char buffer[kMaxDatagram + 1];
  Datagram datagram;
  socklen_t from_len = sizeof(datagram.from);
  const ssize_t n =
      recvfrom(fd_, buffer, kMaxDatagram, flags, AsSockaddr(&datagram.from), &from_len);
  if (n < 0) {
    // EAGAIN: nothing queued, or the receive timeout ran out. ECONNREFUSED:
    // an ICMP port-unreachable from an earlier send (nobody listens there
    // yet); it is not fatal for a UDP client.
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNREFUSED) {
      return std::optional<Datagram>();
    }
    return ErrnoStatus("recvfrom");
  }
  size_t length = static_cast<size_t>(n);
  while (length > 0 && buffer[length - 1] == '\0') --length;
  datagram.text.assign(buffer, length);
  return std::optional<Datagram>(std::move(datagram));
}

void UdpSocket::UseSenderAsPeer(const sockaddr_in& from) { peer_ = from; }

int UdpSocket::peer_port() const { return ntohs(peer_.sin_port); }

int UdpSocket::local_port() const {
  sockaddr_in local{};
  socklen_t len = sizeof(local);
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len) != 0) return 0;
  return ntohs(local.sin_port);
}

}  // namespace ss2d::agent
