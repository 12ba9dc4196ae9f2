// sense_body and fullstate (protocol v18), the two messages about the
// player's own body. Items the parser does not know are skipped, so a newer
// server's additions do not break an older proxy; known items must be well
// formed.
#include <string>

#include "client-agent/protocol/parser_internal.h"

namespace ss2d::agent::internal {
namespace {

using brain::v1::FullState;
using brain::v1::FullStatePlayer;
using brain::v1::SenseBody;

// Sets `out` from the integer of a one-value item such as (kick 4).
absl::Status SetCount(SexpNode item, SenseBody* out, void (SenseBody::*setter)(int32_t)) {
  SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 2, "counter"));
  SS2D_ASSIGN_OR_RETURN(const int value, IntegerAt(item, 1));
  (out->*setter)(value);
  return absl::OkStatus();
}

struct Counter {
  std::string_view name;
  void (SenseBody::*setter)(int32_t);
};

constexpr Counter kCounters[] = {
    {"kick", &SenseBody::set_kick_count},
    {"dash", &SenseBody::set_dash_count},
    {"turn", &SenseBody::set_turn_count},
    {"say", &SenseBody::set_say_count},
    {"turn_neck", &SenseBody::set_turn_neck_count},
    {"catch", &SenseBody::set_catch_count},
    {"move", &SenseBody::set_move_count},
    {"change_view", &SenseBody::set_change_view_count},
    {"change_focus", &SenseBody::set_change_focus_count},
};

// (focus (target none|SIDE UNUM) (count N))
absl::Status ParseFocus(SexpNode focus, SenseBody* out) {
  for (size_t i = 1; i < focus.size(); ++i) {
    const SexpNode item = focus[i];
    const std::string_view name = Head(item);
    if (name == "target") {
      SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 3, "focus target"));
      if (item.size() == 2) {
        if (!item[1].IsAtom("none")) return item[1].Error("expected none");
        continue;
      }
      SS2D_ASSIGN_OR_RETURN(const brain::v1::Side side, SideOf(item[1]));
      SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(item, 2));
      out->mutable_focus()->set_target_side(side);
      out->mutable_focus()->set_target_unum(unum);
    } else if (name == "count") {
      SS2D_ASSIGN_OR_RETURN(const int count, IntegerAt(item, 1));
      out->mutable_focus()->set_count(count);
    }
  }
  return absl::OkStatus();
}

// (tackle (expires N) (count N))
absl::Status ParseTackle(SexpNode tackle, SenseBody* out) {
  for (size_t i = 1; i < tackle.size(); ++i) {
    const SexpNode item = tackle[i];
    const std::string_view name = Head(item);
    if (name == "expires") {
      SS2D_ASSIGN_OR_RETURN(const int expires, IntegerAt(item, 1));
      out->set_tackle_expires(expires);
    } else if (name == "count") {
      SS2D_ASSIGN_OR_RETURN(const int count, IntegerAt(item, 1));
      out->set_tackle_count(count);
    }
  }
  return absl::OkStatus();
}

// (collision none) or (collision (ball) (player) (post))
absl::Status ParseCollision(SexpNode collision, SenseBody* out) {
  for (size_t i = 1; i < collision.size(); ++i) {
    const SexpNode item = collision[i];
    if (item.IsAtom("none")) continue;
    const std::string_view name = Head(item);
    if (name == "ball") {
      out->set_collision_ball(true);
    } else if (name == "player") {
      out->set_collision_player(true);
    } else if (name == "post") {
      out->set_collision_post(true);
    } else {
      return item.Error("unknown collision");
    }
  }
  return absl::OkStatus();
}

// (foul (charged N) (card none|yellow|red))
absl::Status ParseFoul(SexpNode foul, SenseBody* out) {
  for (size_t i = 1; i < foul.size(); ++i) {
    const SexpNode item = foul[i];
    const std::string_view name = Head(item);
    if (name == "charged") {
      SS2D_ASSIGN_OR_RETURN(const int charged, IntegerAt(item, 1));
      out->set_foul_charged(charged);
    } else if (name == "card") {
      SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 2, "card"));
      if (item[1].IsAtom("none")) {
        out->set_card(brain::v1::CARD_NONE);
      } else if (item[1].IsAtom("yellow")) {
        out->set_card(brain::v1::CARD_YELLOW);
      } else if (item[1].IsAtom("red")) {
        out->set_card(brain::v1::CARD_RED);
      } else {
        return item[1].Error("unknown card");
      }
    }
  }
  return absl::OkStatus();
}

absl::Status ParseSenseBodyItem(SexpNode item, SenseBody* out) {
  const std::string_view name = Head(item);
  for (const Counter& counter : kCounters) {
    if (name == counter.name) return SetCount(item, out, counter.setter);
  }
  if (name == "view_mode") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "view_mode"));
    SS2D_ASSIGN_OR_RETURN(const brain::v1::ViewQuality quality, ViewQualityOf(item[1]));
    SS2D_ASSIGN_OR_RETURN(const brain::v1::ViewWidth width, ViewWidthOf(item[2]));
    out->set_view_quality(quality);
    out->set_view_width(width);
  } else if (name == "stamina") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 4, 4, "stamina"));
    SS2D_ASSIGN_OR_RETURN(const double stamina, NumberAt(item, 1));
    SS2D_ASSIGN_OR_RETURN(const double effort, NumberAt(item, 2));
    SS2D_ASSIGN_OR_RETURN(const double capacity, NumberAt(item, 3));
    out->set_stamina(stamina);
    out->set_effort(effort);
    out->set_stamina_capacity(capacity);
  } else if (name == "speed") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "speed"));
    SS2D_ASSIGN_OR_RETURN(const double speed, NumberAt(item, 1));
    SS2D_ASSIGN_OR_RETURN(const double direction, NumberAt(item, 2));
    out->set_speed(speed);
    out->set_speed_direction(direction);
  } else if (name == "head_angle") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 2, "head_angle"));
    SS2D_ASSIGN_OR_RETURN(const double angle, NumberAt(item, 1));
    out->set_head_angle(angle);
  } else if (name == "arm") {
    return ParseArm(item, out->mutable_arm());
  } else if (name == "focus") {
    return ParseFocus(item, out);
  } else if (name == "tackle") {
    return ParseTackle(item, out);
  } else if (name == "collision") {
    return ParseCollision(item, out);
  } else if (name == "foul") {
    return ParseFoul(item, out);
  } else if (name == "focus_point") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "focus_point"));
    SS2D_ASSIGN_OR_RETURN(const double distance, NumberAt(item, 1));
    SS2D_ASSIGN_OR_RETURN(const double direction, NumberAt(item, 2));
    out->set_focus_point_distance(distance);
    out->set_focus_point_direction(direction);
  } else if (name.empty()) {
    return item.Error("malformed sense_body item");
  }
  return absl::OkStatus();
}

// ((p SIDE UNUM [g] TYPE) X Y VX VY BODY NECK [PTDIST PTDIR]
//  (focus_point D A) (stamina S E R C) [t|k] [f] [y|r])
absl::Status ParseFullStatePlayer(SexpNode entry, FullStatePlayer* out) {
  const SexpNode name = entry[0];
  SS2D_RETURN_IF_ERROR(ExpectList(name, 4, 5, "fullstate player name"));
  SS2D_ASSIGN_OR_RETURN(const brain::v1::Side side, SideOf(name[1]));
  SS2D_ASSIGN_OR_RETURN(const int unum, IntegerAt(name, 2));
  if (name.size() == 5 && !name[3].IsAtom("g")) return name[3].Error("expected g");
  SS2D_ASSIGN_OR_RETURN(const int type, IntegerAt(name, name.size() - 1));
  out->set_side(side);
  out->set_unum(unum);
  out->set_goalie(name.size() == 5);
  out->set_type(type);

  double values[8] = {};
  size_t count = 0;
  size_t i = 1;
  for (; i < entry.size() && entry[i].is_atom(); ++i) {
    double value = 0.0;
    if (!ParseFiniteDouble(entry[i].text(), &value)) break;  // a flag
    if (count == 8) return entry[i].Error("too many numbers in a fullstate player");
    values[count++] = value;
  }
  if (count != 6 && count != 8) return entry.Error("expected 6 or 8 numbers in a fullstate player");
  out->set_x(values[0]);
  out->set_y(values[1]);
  out->set_vx(values[2]);
  out->set_vy(values[3]);
  out->set_body(values[4]);
  out->set_neck(values[5]);
  if (count == 8) {
    out->set_point_distance(values[6]);
    out->set_point_direction(values[7]);
  }
  for (; i < entry.size(); ++i) {
    const SexpNode item = entry[i];
    const std::string_view item_name = Head(item);
    if (item_name == "focus_point") {
      SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "focus_point"));
      SS2D_ASSIGN_OR_RETURN(const double distance, NumberAt(item, 1));
      SS2D_ASSIGN_OR_RETURN(const double direction, NumberAt(item, 2));
      out->set_focus_point_distance(distance);
      out->set_focus_point_direction(direction);
    } else if (item_name == "stamina") {
      SS2D_RETURN_IF_ERROR(ExpectList(item, 5, 5, "stamina"));
      SS2D_ASSIGN_OR_RETURN(const double stamina, NumberAt(item, 1));
      SS2D_ASSIGN_OR_RETURN(const double effort, NumberAt(item, 2));
      SS2D_ASSIGN_OR_RETURN(const double recovery, NumberAt(item, 3));
      SS2D_ASSIGN_OR_RETURN(const double capacity, NumberAt(item, 4));
      out->set_stamina(stamina);
      out->set_effort(effort);
      out->set_recovery(recovery);
      out->set_stamina_capacity(capacity);
    } else if (item.IsAtom("t")) {
      out->set_tackling(true);
    } else if (item.IsAtom("k")) {
      out->set_kicking(true);
    } else if (item.IsAtom("f")) {
      out->set_foul_charged(true);
    } else if (item.IsAtom("y")) {
      out->set_card(brain::v1::CARD_YELLOW);
    } else if (item.IsAtom("r")) {
      out->set_card(brain::v1::CARD_RED);
    } else if (!item.is_list()) {
      return item.Error("unknown fullstate player item");
    }
  }
  return absl::OkStatus();
}

// ((b) X Y VX VY)
absl::Status ParseFullStateBall(SexpNode entry, brain::v1::FullStateBall* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(entry, 5, 5, "fullstate ball"));
  SS2D_ASSIGN_OR_RETURN(const double x, NumberAt(entry, 1));
  SS2D_ASSIGN_OR_RETURN(const double y, NumberAt(entry, 2));
  SS2D_ASSIGN_OR_RETURN(const double vx, NumberAt(entry, 3));
  SS2D_ASSIGN_OR_RETURN(const double vy, NumberAt(entry, 4));
  out->set_x(x);
  out->set_y(y);
  out->set_vx(vx);
  out->set_vy(vy);
  return absl::OkStatus();
}

absl::Status ParseFullStateItem(SexpNode item, FullState* out) {
  if (!item.is_list() || item.size() == 0) return item.Error("malformed fullstate item");
  const SexpNode first = item[0];
  if (first.is_list()) {  // an object: ((b) ...) or ((p ...) ...)
    const std::string_view kind = Head(first);
    if (kind == "b") return ParseFullStateBall(item, out->mutable_ball());
    if (kind == "p") return ParseFullStatePlayer(item, out->add_players());
    return first.Error("unknown fullstate object");
  }
  const std::string_view name = first.text();
  if (name == "pmode") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 2, "pmode"));
    if (!item[1].is_atom()) return item[1].Error("expected a play mode");
    out->set_play_mode(std::string(item[1].text()));
  } else if (name == "vmode") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "vmode"));
    SS2D_ASSIGN_OR_RETURN(const brain::v1::ViewQuality quality, ViewQualityOf(item[1]));
    SS2D_ASSIGN_OR_RETURN(const brain::v1::ViewWidth width, ViewWidthOf(item[2]));
    out->set_view_quality(quality);
    out->set_view_width(width);
  } else if (name == "count") {
    SS2D_RETURN_IF_ERROR(ExpectList(item, 2, 16, "count"));
    out->clear_counts();
    for (size_t i = 1; i < item.size(); ++i) {
      SS2D_ASSIGN_OR_RETURN(const int count, IntegerAt(item, i));
      out->add_counts(count);
    }
  } else if (name == "arm") {
    return ParseArm(item, out->mutable_arm());
  } else if (name == "score") {
    // The server writes the listener's own team first (it swaps the two
    // for a right-side player), so the first is our score.
    SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "score"));
    SS2D_ASSIGN_OR_RETURN(const int first_score, IntegerAt(item, 1));
    SS2D_ASSIGN_OR_RETURN(const int second_score, IntegerAt(item, 2));
    out->set_score_our(first_score);
    out->set_score_their(second_score);
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ParseArm(SexpNode arm, brain::v1::ArmState* out) {
  for (size_t i = 1; i < arm.size(); ++i) {
    const SexpNode item = arm[i];
    const std::string_view name = Head(item);
    if (name == "movable") {
      SS2D_ASSIGN_OR_RETURN(const int movable, IntegerAt(item, 1));
      out->set_movable(movable);
    } else if (name == "expires") {
      SS2D_ASSIGN_OR_RETURN(const int expires, IntegerAt(item, 1));
      out->set_expires(expires);
    } else if (name == "target") {
      SS2D_RETURN_IF_ERROR(ExpectList(item, 3, 3, "arm target"));
      SS2D_ASSIGN_OR_RETURN(const double distance, NumberAt(item, 1));
      SS2D_ASSIGN_OR_RETURN(const double direction, NumberAt(item, 2));
      out->set_target_distance(distance);
      out->set_target_direction(direction);
    } else if (name == "count") {
      SS2D_ASSIGN_OR_RETURN(const int count, IntegerAt(item, 1));
      out->set_count(count);
    }
  }
  return absl::OkStatus();
}

// (sense_body T item...)
absl::Status ParseSenseBody(SexpNode message, SenseBody* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 2, kAnySize, "sense_body"));
  SS2D_ASSIGN_OR_RETURN(const int time, IntegerAt(message, 1));
  out->set_time(time);
  for (size_t i = 2; i < message.size(); ++i) {
    SS2D_RETURN_IF_ERROR(ParseSenseBodyItem(message[i], out));
  }
  return absl::OkStatus();
}

// (fullstate T item...)
absl::Status ParseFullState(SexpNode message, FullState* out) {
  SS2D_RETURN_IF_ERROR(ExpectList(message, 2, kAnySize, "fullstate"));
  SS2D_ASSIGN_OR_RETURN(const int time, IntegerAt(message, 1));
  out->set_time(time);
  for (size_t i = 2; i < message.size(); ++i) {
    SS2D_RETURN_IF_ERROR(ParseFullStateItem(message[i], out));
  }
  return absl::OkStatus();
}

}  // namespace ss2d::agent::internal
