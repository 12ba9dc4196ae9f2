// (see T object...) in protocol v18: flags, goals, lines, the ball and
// players, with their close-by capital forms (F) (G) (B) (P).
#include <string>

#include "client-agent/protocol/parser_internal.h"

namespace ss2d::agent::internal {
namespace {

using brain::v1::See;
using brain::v1::SeenPlayer;

// The numbers of one seen object, and its trailing flag atoms.
struct ObjectValues {
  double numbers[7] = {};
  size_t count = 0;
  bool tackling = false;
  bool kicking = false;
};

absl::StatusOr<ObjectValues> ReadValues(SexpNode object) {
  ObjectValues values;
  for (size_t i = 1; i < object.size(); ++i) {
    const SexpNode item = object[i];
    if (item.IsAtom("t")) {
      values.tackling = true;
    } else if (item.IsAtom("k")) {
      values.kicking = true;
    } else {
      if (values.tackling || values.kicking) return item.Error("number after a t/k flag");
      if (values.count == 7) return item.Error("too many numbers in a seen object");
      SS2D_ASSIGN_OR_RETURN(values.numbers[values.count], item.AsDouble());
      ++values.count;
    }
  }
  if (values.count < 2) return object.Error("a seen object needs distance and direction");
  return values;
}

// Flags, goals and the ball: Dist Dir [DistChg DirChg].
absl::Status ExpectStaticValues(SexpNode object, const ObjectValues& values) {
  if ((values.count != 2 && values.count != 4) || values.tackling || values.kicking) {
    return object.Error("expected Dist Dir [DistChg DirChg]");
  }
  return absl::OkStatus();
}

// Joins the atoms of a name list, e.g. (f p r t) -> "f p r t".
absl::StatusOr<std::string> JoinName(SexpNode name) {
  std::string joined;
  for (size_t i = 0; i < name.size(); ++i) {
    if (!name[i].is_atom()) return name[i].Error("expected an atom in an object name");
    if (i > 0) joined += ' ';
    joined += name[i].text();
  }
  return joined;
}

absl::Status ParseMarker(SexpNode object, const ObjectValues& values, bool goal, bool in_view,
                         See* out) {
  SS2D_RETURN_IF_ERROR(ExpectStaticValues(object, values));
  SS2D_ASSIGN_OR_RETURN(std::string name, JoinName(object[0]));
  brain::v1::SeenMarker* marker = out->add_markers();
  marker->set_kind(goal ? brain::v1::MARKER_KIND_GOAL : brain::v1::MARKER_KIND_FLAG);
  marker->set_name(std::move(name));
  marker->set_in_view(in_view);
  marker->set_distance(values.numbers[0]);
  marker->set_direction(values.numbers[1]);
  if (values.count == 4) {
    marker->set_dist_change(values.numbers[2]);
    marker->set_dir_change(values.numbers[3]);
  }
  return absl::OkStatus();
}

absl::Status ParseBall(SexpNode object, const ObjectValues& values, bool in_view, See* out) {
  SS2D_RETURN_IF_ERROR(ExpectStaticValues(object, values));
  brain::v1::SeenBall* ball = out->mutable_ball();
  out->set_ball_seen(true);
  ball->set_in_view(in_view);
  ball->set_distance(values.numbers[0]);
  ball->set_direction(values.numbers[1]);
  if (values.count == 4) {
    ball->set_dist_change(values.numbers[2]);
    ball->set_dir_change(values.numbers[3]);
  }
  return absl::OkStatus();
}

absl::Status ParseLine(SexpNode object, const ObjectValues& values, See* out) {
  const SexpNode name = object[0];
  SS2D_RETURN_IF_ERROR(ExpectList(name, 2, 2, "line name"));
  if (!name[1].is_atom()) return name[1].Error("expected a line side");
  if (values.count != 2 || values.tackling || values.kicking) {
    return object.Error("expected line Dist Dir");
  }
  brain::v1::SeenLine* line = out->add_lines();
  line->set_name(std::string(name[1].text()));
  line->set_distance(values.numbers[0]);
  line->set_direction(values.numbers[1]);
  return absl::OkStatus();
}

// (p ["TEAM" [UNUM [goalie]]]) with
//   Dist Dir [DistChg DirChg BodyDir HeadDir] [PointDir] [t|k].
absl::Status ParsePlayer(SexpNode object, const ObjectValues& values, bool in_view, See* out) {
  const SexpNode name = object[0];
  SS2D_RETURN_IF_ERROR(ExpectList(name, 1, 4, "player name"));
  SeenPlayer* player = out->add_players();
  player->set_in_view(in_view);
  if (name.size() >= 2) {
    if (name[1].is_list()) return name[1].Error("expected a team name");
    player->set_team(std::string(name[1].text()));
  }
  if (name.size() >= 3) {
    SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(name, 2));
    player->set_unum(unum);
  }
  if (name.size() == 4) {
    if (!name[3].IsAtom("goalie")) return name[3].Error("expected goalie");
    player->set_goalie(true);
  }
  player->set_distance(values.numbers[0]);
  player->set_direction(values.numbers[1]);
  switch (values.count) {
    case 2:
      break;
    case 3:
      player->set_pointing_direction(values.numbers[2]);
      break;
    case 4:
      player->set_dist_change(values.numbers[2]);
      player->set_dir_change(values.numbers[3]);
      break;
    case 6:
    case 7:
      player->set_dist_change(values.numbers[2]);
      player->set_dir_change(values.numbers[3]);
      player->set_body_direction(values.numbers[4]);
      player->set_head_direction(values.numbers[5]);
      if (values.count == 7) player->set_pointing_direction(values.numbers[6]);
      break;
    default:
      return object.Error("unexpected number count for a seen player");
  }
  player->set_tackling(values.tackling);
  player->set_kicking(values.kicking);
  return absl::OkStatus();
}

absl::Status ParseSeenObject(SexpNode object, See* out) {
  if (!object.is_list() || object.size() == 0 || !object[0].is_list()) {
    return object.Error("malformed seen object");
  }
  const std::string_view kind = Head(object[0]);
  SS2D_ASSIGN_OR_RETURN(const ObjectValues values, ReadValues(object));
  if (kind == "f") return ParseMarker(object, values, /*goal=*/false, /*in_view=*/true, out);
  if (kind == "g") return ParseMarker(object, values, /*goal=*/true, /*in_view=*/true, out);
  if (kind == "F") return ParseMarker(object, values, /*goal=*/false, /*in_view=*/false, out);
  if (kind == "G") return ParseMarker(object, values, /*goal=*/true, /*in_view=*/false, out);
  if (kind == "b" || kind == "B") {
    if (object[0].size() != 1) return object[0].Error("malformed ball name");
    return ParseBall(object, values, /*in_view=*/kind == "b", out);
  }
  if (kind == "p") return ParsePlayer(object, values, /*in_view=*/true, out);
  if (kind == "P") {
    if (object[0].size() != 1) return object[0].Error("malformed close player name");
    return ParsePlayer(object, values, /*in_view=*/false, out);
  }
  if (kind == "l") return ParseLine(object, values, out);
  return object[0].Error("unknown seen object");
}

}  // namespace

absl::Status ParseSee(SexpNode message, See* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 2, kAnySize, "see"));
  SS2D_ASSIGN_OR_RETURN(const int time, IntegerAt(message, 1));
  out->set_time(time);
  for (size_t i = 2; i < message.size(); ++i) {
    SS2D_RETURN_IF_ERROR(ParseSeenObject(message[i], out));
  }
  return absl::OkStatus();
}

}  // namespace ss2d::agent::internal
