#include "service/behavior/skills/say_policy.h"

#include "service/world/perception/say_codec.h"

namespace ss2d {

std::optional<std::string> DecideSay(const DecisionContext& ctx,
                                     const std::optional<KickReport>& kick,
                                     const SayOptions& options) {
  const WorldState& w = ctx.world();
  SayMessage msg;
  msg.ball_pos = w.ball.pos;
  if (kick) {
    msg.ball_vel = kick->ball_vel_after;
    msg.kick = true;
    if (kick->receiver > 0) {
      msg.kind = SayMessage::Kind::kPass;
      msg.receiver = kick->receiver;
      msg.target = kick->target;
    }
    return EncodeSay(msg);
  }
  if (w.ball.pos_count > 0) return std::nullopt;
  const double mine = w.self.pos.Dist(w.ball.pos);
  if (mine > options.max_ball_dist) return std::nullopt;
  if (options.interval > 1 && w.cycle % options.interval != 0) return std::nullopt;
  for (const PlayerState& t : w.teammates) {
    if (t.pos_count <= 2 && t.pos.Dist(w.ball.pos) < mine) return std::nullopt;
  }
  msg.ball_vel = w.ball.vel;
  msg.sender_dist = mine;
  return EncodeSay(msg);
}

}  // namespace ss2d
