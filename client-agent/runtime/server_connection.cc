#include "client-agent/runtime/server_connection.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "client-agent/protocol/command_writer.h"
#include "client-agent/protocol/server_message_parser.h"
#include "client-agent/runtime/log.h"
#include "client-agent/runtime/stats.h"

namespace ss2d::agent {

using brain::v1::ServerMessage;

bool IsEndOfMatch(const ServerMessage& message) {
  if (message.has_hear() && message.hear().has_referee()) {
    const std::string& referee = message.hear().referee();
    return referee == "time_up" || referee == "time_over" || referee == "time_up_without_a_team";
  }
  if (message.has_fullstate()) return message.fullstate().play_mode() == "time_over";
  return false;
}

ServerConnection::ServerConnection(ServerOptions options) : options_(std::move(options)) {}

ServerConnection::~ServerConnection() { Bye(); }

absl::Status ServerConnection::Connect() {
  auto socket = UdpSocket::Open(options_.host, options_.port);
  if (!socket.ok()) return socket.status();
  socket_ = std::move(*socket);

  const std::string hello = options_.reconnect_unum > 0
                                ? WriteReconnect(options_.team, options_.reconnect_unum)
                                : WriteInit(options_.team, options_.version, options_.goalie);
  std::optional<Datagram> reply;
  for (int attempt = 0; attempt < options_.init_attempts && !reply; ++attempt) {
    Log(LogLevel::kDebug, absl::StrCat("sending ", hello, " to ", options_.host, ":", options_.port,
                                       " (attempt ", attempt + 1, ")"));
    if (absl::Status sent = socket_->Send(hello); !sent.ok()) {
      Log(LogLevel::kDebug, absl::StrCat("init send failed: ", sent.message()));
    }
    const double until = MonotonicMs() + options_.init_attempt_timeout_ms;
    for (double now = MonotonicMs(); now < until && !reply; now = MonotonicMs()) {
      auto datagram = socket_->Receive(static_cast<int>(until - now) + 1);
      if (!datagram.ok()) return datagram.status();
      if (*datagram) reply = std::move(*datagram);
    }
  }
  if (!reply) {
    return absl::UnavailableError(
        absl::StrCat("no rcssserver answered at ", options_.host, ":", options_.port));
  }
  // Everything after the reply goes to the port it came from.
  socket_->UseSenderAsPeer(reply->from);
  std::optional<ServerMessage> first = Parse(*reply);
  if (!first) {
    return absl::FailedPreconditionError(absl::StrCat("unexpected reply to init: ", reply->text));
  }
  if (first->has_reply() && first->reply().kind() == brain::v1::ServerReply::KIND_ERROR) {
    return absl::FailedPreconditionError(
        absl::StrCat("rcssserver refused ", hello, ": ", reply->text));
  }
  if (!first->has_init()) {
    return absl::FailedPreconditionError(absl::StrCat("unexpected reply to init: ", reply->text));
  }
  *init_params_.mutable_init() = first->init();
  if (init_params_.init().reconnect() && init_params_.init().unum() == 0) {
    init_params_.mutable_init()->set_unum(options_.reconnect_unum);
  }
  Log(LogLevel::kInfo,
      absl::StrCat("connected: ", reply->text, " (server port ", socket_->peer_port(), ")"));
  if (!options_.hear_opponents) {
    if (absl::Status sent = socket_->Send(WriteEarForOpponents(false)); !sent.ok()) {
      Log(LogLevel::kWarning, absl::StrCat("sending (ear (off opp)) failed: ", sent.message()));
    }
  }

  // Parameters until the first other message.
  while (true) {
    auto datagram = socket_->Receive(options_.param_gap_timeout_ms);
    if (!datagram.ok()) return datagram.status();
    if (!*datagram) break;
    std::optional<ServerMessage> message = Parse(**datagram);
    if (!message) continue;
    if (message->has_server_param()) {
      *init_params_.mutable_server_param() = message->server_param();
    } else if (message->has_player_param()) {
      *init_params_.mutable_player_param() = message->player_param();
    } else if (message->has_player_type()) {
      *init_params_.add_player_types() = message->player_type();
    } else if (message->has_change_player_type()) {
      *init_params_.add_changes() = message->change_player_type();
    } else {
      Track(*message);
      pending_.push_back(std::move(*message));
      break;
    }
  }
  Log(LogLevel::kInfo,
      absl::StrCat("init parameters: ", init_params_.player_types_size(), " player types, ",
                   init_params_.changes_size(), " changes, synch_mode=", synch_mode()));
  return absl::OkStatus();
}

bool ServerConnection::synch_mode() const {
  return init_params_.server_param().has_synch_mode() && init_params_.server_param().synch_mode();
}

std::optional<ServerMessage> ServerConnection::Parse(const Datagram& datagram) {
  const double received = MonotonicMs();
  absl::StatusOr<ServerMessage> message = ParseServerMessage(datagram.text);
  if (!message.ok()) {
    ++unparsable_;
    Log(unparsable_ <= 5 ? LogLevel::kWarning : LogLevel::kDebug,
        absl::StrCat("skipping a server message that does not parse (", message.status().message(),
                     "): ", datagram.text.substr(0, 120)));
    return std::nullopt;
  }
  message->set_receive_time_ms(received);
  return std::move(*message);
}

void ServerConnection::Track(const ServerMessage& message) {
  if (IsEndOfMatch(message)) match_over_ = true;
}

absl::StatusOr<std::optional<ServerMessage>> ServerConnection::Next(int timeout_ms) {
  if (!pending_.empty()) {
    ServerMessage message = std::move(pending_.front());
    pending_.pop_front();
    return std::optional<ServerMessage>(std::move(message));
  }
  if (!socket_) return absl::FailedPreconditionError("not connected");
  const double until = MonotonicMs() + timeout_ms;
  while (true) {
    const double now = MonotonicMs();
    const int wait = now >= until ? 0 : static_cast<int>(until - now) + 1;
    auto datagram = socket_->Receive(wait);
    if (!datagram.ok()) return datagram.status();
    if (!*datagram) {
      if (MonotonicMs() >= until) return std::optional<ServerMessage>();
      continue;
    }
    std::optional<ServerMessage> message = Parse(**datagram);
    if (!message) continue;
    if (message->has_change_player_type()) {
      *init_params_.add_changes() = message->change_player_type();
    }
    Track(*message);
    return message;
  }
}

absl::StatusOr<bool> ServerConnection::PollForNewCycle() {
  if (!socket_) return absl::FailedPreconditionError("not connected");
  while (true) {
    auto datagram = socket_->Receive(0);
    if (!datagram.ok()) return datagram.status();
    if (!*datagram) break;
    std::optional<ServerMessage> message = Parse(**datagram);
    if (!message) continue;
    if (message->has_change_player_type()) {
      *init_params_.add_changes() = message->change_player_type();
    }
    Track(*message);
    pending_.push_back(std::move(*message));
  }
  for (const ServerMessage& m : pending_) {
    if (m.has_sense_body()) return true;
  }
  return false;
}

absl::Status ServerConnection::Send(std::string_view text) {
  if (!socket_) return absl::FailedPreconditionError("not connected");
  if (LogEnabled(LogLevel::kDebug)) Log(LogLevel::kDebug, ">> " + std::string(text));
  return socket_->Send(text);
}

void ServerConnection::Bye() {
  if (said_bye_ || !socket_ || !init_params_.has_init()) return;
  said_bye_ = true;
  (void)socket_->Send(WriteBye());
}

}  // namespace ss2d::agent
