// Dispatch on the message keyword, the small message kinds (init,
// reconnect, change_player_type, think, ok/warning/error, score, hear) and
// the helpers shared by the other parser files.
#include "client-agent/protocol/server_message_parser.h"

#include <string>
#include <utility>

#include "client-agent/protocol/parser_internal.h"
#include "client-agent/protocol/sexp.h"

namespace ss2d::agent {
namespace internal {

using brain::v1::Side;
using brain::v1::ViewQuality;
using brain::v1::ViewWidth;

std::string_view Head(SexpNode list) {
  if (list.size() == 0 || !list[0].is_atom()) return {};
  return list[0].text();
}

absl::Status ExpectList(SexpNode node, size_t min_size, size_t max_size, std::string_view what) {
  if (!node.is_list() || node.size() < min_size || node.size() > max_size) {
    return node.Error("malformed " + std::string(what));
  }
  return absl::OkStatus();
}

absl::StatusOr<double> NumberAt(SexpNode list, size_t i) {
  if (i >= list.size()) return list.Error("missing number");
  return list[i].AsDouble();
}

absl::StatusOr<int> IntegerAt(SexpNode list, size_t i) {
  if (i >= list.size()) return list.Error("missing integer");
  return list[i].AsInt();
}

std::string_view SourceFrom(SexpNode list, size_t first) {
  if (first >= list.size()) return {};
  const SexpNode first_node = list[first];
  const SexpNode last_node = list[list.size() - 1];
  const std::string_view all = list.source();
  return all.substr(first_node.begin() - list.begin(), last_node.end() - first_node.begin());
}

std::string_view PayloadFrom(SexpNode list, size_t first) {
  if (first + 1 == list.size() && list[first].is_string()) return list[first].text();
  return SourceFrom(list, first);
}

absl::StatusOr<Side> SideOf(SexpNode atom) {
  if (atom.IsAtom("l")) return brain::v1::SIDE_LEFT;
  if (atom.IsAtom("r")) return brain::v1::SIDE_RIGHT;
  return atom.Error("expected side l or r");
}

absl::StatusOr<ViewQuality> ViewQualityOf(SexpNode atom) {
  if (atom.IsAtom("high")) return brain::v1::VIEW_QUALITY_HIGH;
  if (atom.IsAtom("low")) return brain::v1::VIEW_QUALITY_LOW;
  return atom.Error("expected view quality high or low");
}

absl::StatusOr<ViewWidth> ViewWidthOf(SexpNode atom) {
  if (atom.IsAtom("narrow")) return brain::v1::VIEW_WIDTH_NARROW;
  if (atom.IsAtom("normal")) return brain::v1::VIEW_WIDTH_NORMAL;
  if (atom.IsAtom("wide")) return brain::v1::VIEW_WIDTH_WIDE;
  return atom.Error("expected view width narrow, normal or wide");
}

// (hear T referee MSG) | (hear T self MSG) | (hear T coach|online_coach_* MSG)
// | (hear T DIR our UNUM MSG) | (hear T DIR opp MSG)
// | (hear T our UNUM) | (hear T opp)   (partial hearing)
absl::Status ParseHear(SexpNode message, brain::v1::Hear* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 3, kAnySize, "hear"));
  SS2D_ASSIGN_OR_RETURN(const int time, IntegerAt(message, 1));
  out->set_time(time);
  const SexpNode sender = message[2];
  const std::string_view who = sender.is_atom() ? sender.text() : std::string_view();
  if (who == "referee" || who == "self" || who == "coach" || who == "online_coach_left" ||
      who == "online_coach_right") {
    if (message.size() < 4) return message.Error("hear without a message");
    const std::string payload(PayloadFrom(message, 3));
    if (who == "referee") {
      out->set_referee(payload);
    } else if (who == "self") {
      out->set_self(payload);
    } else {
      brain::v1::CoachSay* coach = out->mutable_coach();
      coach->set_who(std::string(who));
      coach->set_message(payload);
    }
    return absl::OkStatus();
  }

  // A player: optional direction, then our|opp.
  size_t next = 2;
  double direction = 0.0;
  bool has_direction = false;
  if (!sender.IsAtom("our") && !sender.IsAtom("opp")) {
    SS2D_ASSIGN_OR_RETURN(direction, NumberAt(message, 2));
    has_direction = true;
    next = 3;
  }
  if (next >= message.size()) return message.Error("hear without a sender");
  const SexpNode team = message[next];
  if (team.IsAtom("our")) {
    brain::v1::TeammateSay* say = out->mutable_teammate();
    if (has_direction) say->set_direction(direction);
    SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(message, next + 1));
    say->set_unum(unum);
    if (next + 2 < message.size()) {
      say->set_message(std::string(PayloadFrom(message, next + 2)));
    } else if (has_direction) {
      return message.Error("teammate hear without a message");
    }
    return absl::OkStatus();
  }
  if (team.IsAtom("opp")) {
    brain::v1::OpponentSay* say = out->mutable_opponent();
    if (has_direction) say->set_direction(direction);
    if (next + 1 < message.size()) {
      say->set_message(std::string(PayloadFrom(message, next + 1)));
    } else if (has_direction) {
      return message.Error("opponent hear without a message");
    }
    return absl::OkStatus();
  }
  return team.Error("unknown hear sender");
}

}  // namespace internal

namespace {

using internal::ExpectList;
using internal::IntegerAt;

// (init Side Unum PlayMode)
absl::Status ParseInit(SexpNode message, brain::v1::InitReply* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 4, 4, "init"));
  SS2D_ASSIGN_OR_RETURN(const brain::v1::Side side, internal::SideOf(message[1]));
  SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(message, 2));
  if (!message[3].is_atom()) return message[3].Error("expected a play mode");
  out->set_side(side);
  out->set_unum(unum);
  out->set_play_mode(std::string(message[3].text()));
  return absl::OkStatus();
}

// (reconnect Side PlayMode)
absl::Status ParseReconnect(SexpNode message, brain::v1::InitReply* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 3, 3, "reconnect"));
  SS2D_ASSIGN_OR_RETURN(const brain::v1::Side side, internal::SideOf(message[1]));
  if (!message[2].is_atom()) return message[2].Error("expected a play mode");
  out->set_side(side);
  out->set_play_mode(std::string(message[2].text()));
  out->set_reconnect(true);
  return absl::OkStatus();
}

// (change_player_type Unum [Type])
absl::Status ParseChangePlayerType(SexpNode message, brain::v1::ChangePlayerType* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 2, 3, "change_player_type"));
  SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(message, 1));
  out->set_unum(unum);
  if (message.size() == 3) {
    SS2D_ASSIGN_OR_RETURN(const int type, IntegerAt(message, 2));
    out->set_type(type);
  }
  return absl::OkStatus();
}

// (score T Our Their)
absl::Status ParseScore(SexpNode message, brain::v1::Score* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 4, 4, "score"));
  SS2D_ASSIGN_OR_RETURN(const int time, IntegerAt(message, 1));
  SS2D_ASSIGN_OR_RETURN(const int our, IntegerAt(message, 2));
  SS2D_ASSIGN_OR_RETURN(const int their, IntegerAt(message, 3));
  out->set_time(time);
  out->set_our(our);
  out->set_their(their);
  return absl::OkStatus();
}

absl::Status ParseBody(SexpNode message, std::string_view head, brain::v1::ServerMessage* out) {
  using brain::v1::ServerReply;
  if (head == "see") return internal::ParseSee(message, out->mutable_see());
  if (head == "sense_body") return internal::ParseSenseBody(message, out->mutable_sense_body());
  if (head == "hear") return internal::ParseHear(message, out->mutable_hear());
  if (head == "think") {
    SS2D_RETURN_IF_ERROR(ExpectList(message, 1, 1, "think"));
    out->mutable_think();
    return absl::OkStatus();
  }
  if (head == "fullstate") return internal::ParseFullState(message, out->mutable_fullstate());
  if (head == "init") return ParseInit(message, out->mutable_init());
  if (head == "reconnect") return ParseReconnect(message, out->mutable_init());
  if (head == "server_param") return internal::ParseParams(message, out->mutable_server_param());
  if (head == "player_param") return internal::ParseParams(message, out->mutable_player_param());
  if (head == "player_type") return internal::ParseParams(message, out->mutable_player_type());
  if (head == "change_player_type") {
    return ParseChangePlayerType(message, out->mutable_change_player_type());
  }
  if (head == "score") return ParseScore(message, out->mutable_score());
  if (head == "ok" || head == "warning" || head == "error") {
    ServerReply* reply = out->mutable_reply();
    reply->set_kind(head == "ok"        ? ServerReply::KIND_OK
                    : head == "warning" ? ServerReply::KIND_WARNING
                                        : ServerReply::KIND_ERROR);
    reply->set_text(std::string(internal::SourceFrom(message, 1)));
    return absl::OkStatus();
  }
  return message.Error("unknown server message '" + std::string(head) + "'");
}

}  // namespace

absl::StatusOr<brain::v1::ServerMessage> ParseServerMessage(std::string_view datagram) {
  SS2D_ASSIGN_OR_RETURN(const SexpTree tree, SexpTree::Parse(datagram));
  const SexpNode root = tree.root();
  if (root.size() != 1) return root[1].Error("more than one message in a datagram");
  const SexpNode message = root[0];
  if (!message.is_list()) return message.Error("a server message must be a list");
  const std::string_view head = internal::Head(message);
  if (head.empty()) return message.Error("a server message must start with a keyword");

  brain::v1::ServerMessage result;
  SS2D_RETURN_IF_ERROR(ParseBody(message, head, &result));
  return result;
}

}  // namespace ss2d::agent
