#include "service/serving/proto_convert.h"

#include <type_traits>
#include <variant>

namespace ss2d::serving {
namespace {

namespace pb = ::ss2d::brain::v1;

pb::ViewWidth ToProto(ViewWidthCmd width) {
  switch (width) {
    case ViewWidthCmd::kNarrow:
      return pb::VIEW_WIDTH_NARROW;
    case ViewWidthCmd::kNormal:
      return pb::VIEW_WIDTH_NORMAL;
    case ViewWidthCmd::kWide:
      return pb::VIEW_WIDTH_WIDE;
  }
  return pb::VIEW_WIDTH_NORMAL;
}

std::optional<ViewWidthCmd> FromProto(pb::ViewWidth width) {
  switch (width) {
    case pb::VIEW_WIDTH_NARROW:
      return ViewWidthCmd::kNarrow;
    case pb::VIEW_WIDTH_NORMAL:
      return ViewWidthCmd::kNormal;
    case pb::VIEW_WIDTH_WIDE:
      return ViewWidthCmd::kWide;
    default:
      return std::nullopt;
  }
}

void BodyToProto(const BodyCmd& body, pb::BodyCommand* out) {
  std::visit(
      [out](const auto& cmd) {
        using T = std::decay_t<decltype(cmd)>;
        if constexpr (std::is_same_v<T, DashCmd>) {
          pb::Dash* dash = out->mutable_dash();
          dash->set_power(cmd.power);
          // Absent means straight ahead; keep the wire minimal.
          if (cmd.direction != 0.0) dash->set_direction(cmd.direction);
        } else if constexpr (std::is_same_v<T, TurnCmd>) {
          out->mutable_turn()->set_moment(cmd.moment);
        } else if constexpr (std::is_same_v<T, KickCmd>) {
          out->mutable_kick()->set_power(cmd.power);
          out->mutable_kick()->set_direction(cmd.direction);
        } else if constexpr (std::is_same_v<T, TackleCmd>) {
          out->mutable_tackle()->set_direction(cmd.direction);
          // Absent is the server's default (no foul).
          if (cmd.foul) out->mutable_tackle()->set_foul(true);
        } else if constexpr (std::is_same_v<T, CatchCmd>) {
          out->mutable_catch_()->set_direction(cmd.direction);
        } else if constexpr (std::is_same_v<T, MoveCmd>) {
          out->mutable_move()->set_x(cmd.pos.x);
          out->mutable_move()->set_y(cmd.pos.y);
        }
        // std::monostate: no body command.
      },
      body);
}

BodyCmd BodyFromProto(const pb::BodyCommand& body) {
  switch (body.command_case()) {
    case pb::BodyCommand::kDash:
      return DashCmd{body.dash().power(), body.dash().direction()};
    case pb::BodyCommand::kTurn:
      return TurnCmd{body.turn().moment()};
    case pb::BodyCommand::kKick:
      return KickCmd{body.kick().power(), body.kick().direction()};
    case pb::BodyCommand::kTackle:
      return TackleCmd{body.tackle().direction(), body.tackle().foul()};
    case pb::BodyCommand::kCatch:
      return CatchCmd{body.catch_().direction()};
    case pb::BodyCommand::kMove:
      return MoveCmd{Vector2D(body.move().x(), body.move().y())};
    case pb::BodyCommand::COMMAND_NOT_SET:
      break;
  }
  return std::monostate{};
}

}  // namespace

brain::v1::PlayerCommands ToProto(const PlayerCommands& commands) {
  pb::PlayerCommands out;
  if (!std::holds_alternative<std::monostate>(commands.body)) {
    BodyToProto(commands.body, out.mutable_body());
  }
  if (commands.turn_neck) out.mutable_turn_neck()->set_moment(*commands.turn_neck);
  if (commands.change_view) {
    out.mutable_change_view()->set_width(ToProto(*commands.change_view));
  }
  if (commands.say) out.mutable_say()->set_message(*commands.say);
  if (commands.point_to) {
    pb::PointTo* point = out.mutable_point_to();
    point->set_off(commands.point_to->off);
    if (!commands.point_to->off) {
      point->set_distance(commands.point_to->distance);
      point->set_direction(commands.point_to->direction);
    }
  }
  if (commands.attention_to) {
    pb::AttentionTo* attention = out.mutable_attention_to();
    attention->set_off(commands.attention_to->off);
    if (!commands.attention_to->off) {
      attention->set_our_team(commands.attention_to->our_team);
      attention->set_unum(commands.attention_to->unum);
    }
  }
  if (commands.change_focus) {
    pb::ChangeFocus* focus = out.mutable_change_focus();
    focus->set_distance(commands.change_focus->distance);
    focus->set_direction(commands.change_focus->direction);
  }
  return out;
}

PlayerCommands FromProto(const brain::v1::PlayerCommands& commands) {
  PlayerCommands out;
  if (commands.has_body()) out.body = BodyFromProto(commands.body());
  if (commands.has_turn_neck()) out.turn_neck = commands.turn_neck().moment();
  if (commands.has_change_view()) out.change_view = FromProto(commands.change_view().width());
  if (commands.has_say()) out.say = commands.say().message();
  if (commands.has_point_to()) {
    out.point_to = PointToCmd{commands.point_to().off(), commands.point_to().distance(),
                              commands.point_to().direction()};
  }
  if (commands.has_attention_to()) {
    out.attention_to =
        AttentionCmd{commands.attention_to().off(), commands.attention_to().our_team(),
                     commands.attention_to().unum()};
  }
  if (commands.has_change_focus()) {
    out.change_focus =
        ChangeFocusCmd{commands.change_focus().distance(), commands.change_focus().direction()};
  }
  return out;
}

}  // namespace ss2d::serving
