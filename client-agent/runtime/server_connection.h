// ServerConnection: the player's session with rcssserver over UDP.
//
// Contract:
// - Connect() sends (init TEAM (version 18) [(goalie)]) -- or
//   (reconnect TEAM UNUM) -- to HOST:PORT, retrying a few times, and waits
//   for the reply. The reply comes from the server's dedicated port for this
//   player; every later datagram goes there. It then collects server_param,
//   player_param, player_type and change_player_type into InitParams until
//   the first other message, which Next() returns first.
//   Errors: UnavailableError "no rcssserver answered at HOST:PORT" when
//   nothing answered; FailedPreconditionError with the server's text on an
//   (error ...) reply.
// - Next() returns one parsed server message (receive_time_ms set from the
//   monotonic clock), or nullopt when nothing came within the timeout.
//   change_player_type messages are folded into init_params().changes too.
//   Unparsable datagrams are logged and skipped. It notices the end of the
//   match ((hear N referee time_up), or a time_over play mode): match_over().
// - Bye() sends (bye) once; the destructor calls it.
// Not thread-safe: owned by the UDP loop.
#ifndef SS2D_CLIENT_AGENT_RUNTIME_SERVER_CONNECTION_H_
#define SS2D_CLIENT_AGENT_RUNTIME_SERVER_CONNECTION_H_

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "client-agent/runtime/udp_socket.h"
#include "ss2d/brain/v1/sensors.pb.h"

namespace ss2d::agent {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 6000;
  std::string team;
  bool goalie = false;
  int version = 18;
  // > 0: send (reconnect TEAM reconnect_unum) instead of init.
  int reconnect_unum = 0;
  int init_attempts = 3;
  int init_attempt_timeout_ms = 1000;
  // How long to wait for each further parameter message after the reply.
  int param_gap_timeout_ms = 500;
  // false: (ear (off opp)) right after the server's reply. The brain reads
  // no opponent's say, and each one the server sends is a datagram and a
  // wake-up of the proxy (0.9 a cycle against helios-base).
  bool hear_opponents = false;
};

class ServerConnection {
 public:
  explicit ServerConnection(ServerOptions options);
  ~ServerConnection();

  absl::Status Connect();
  absl::StatusOr<std::optional<brain::v1::ServerMessage>> Next(int timeout_ms);
  // Reads whatever datagrams are waiting, without blocking, into the queue
  // Next() serves first; true when one of the queued messages is a
  // sense_body (a new cycle has begun).
  absl::StatusOr<bool> PollForNewCycle();
  absl::Status Send(std::string_view text);
  void Bye();

  const brain::v1::InitParams& init_params() const { return init_params_; }
  bool synch_mode() const;
  bool match_over() const { return match_over_; }
  const ServerOptions& options() const { return options_; }
  int64_t unparsable() const { return unparsable_; }

 private:
  // Parses one datagram; nullopt (and a log line) when it does not parse.
  std::optional<brain::v1::ServerMessage> Parse(const Datagram& datagram);
  void Track(const brain::v1::ServerMessage& message);

  ServerOptions options_;
  std::unique_ptr<UdpSocket> socket_;
  brain::v1::InitParams init_params_;
  std::deque<brain::v1::ServerMessage> pending_;
  bool said_bye_ = false;
  bool match_over_ = false;
  int64_t unparsable_ = 0;
};

// True for the referee messages that end the match.
bool IsEndOfMatch(const brain::v1::ServerMessage& message);

}  // namespace ss2d::agent

#endif  // SS2D_CLIENT_AGENT_RUNTIME_SERVER_CONNECTION_H_
