#include "service/world/perception/self_model.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

void SelfModel::Reset(int unum, bool goalie) {
  state_ = SelfState{};
  state_.unum = unum;
  state_.goalie = goalie;
  speed_ = speed_dir_ = 0.0;
  face_count_ = 1000;
  pending_ = std::monostate{};
  last_turn_count_ = last_move_count_ = -1;
}

void SelfModel::OnSenseBody(const brain::v1::SenseBody& sb, const PlayerType& type,
                            const ServerParam& sp, bool moving_allowed) {
  const bool turned = last_turn_count_ >= 0 && sb.turn_count() > last_turn_count_;
  const bool moved = last_move_count_ >= 0 && sb.move_count() > last_move_count_;
  last_turn_count_ = sb.turn_count();
  last_move_count_ = sb.move_count();

  // The turn took effect with the speed the player had when it was
  // received (the last sense_body's): dtheta = moment / (1 + inertia * |v|).
  if (const auto* turn = std::get_if<TurnCmd>(&pending_); turn != nullptr && turned) {
    const double moment = std::clamp(turn->moment, sp.min_moment, sp.max_moment);
    state_.body = NormalizeAngle(state_.body + moment / (1.0 + type.inertia_moment * speed_));
  }
  bool teleported = false;
  if (const auto* move = std::get_if<MoveCmd>(&pending_); move != nullptr && moved) {
    state_.pos = move->pos;
    teleported = true;
  }
  pending_ = std::monostate{};

  state_.neck = sb.head_angle();
  state_.focus_dist = sb.focus_point_distance();
  state_.focus_dir = sb.focus_point_direction();
  state_.stamina = sb.stamina();
  state_.effort = sb.effort();
  state_.stamina_capacity = sb.stamina_capacity();
  state_.tackle_expires = sb.tackle_expires();
  state_.foul_charged = sb.foul_charged();
  speed_ = sb.speed();
  speed_dir_ = sb.speed_direction();
  state_.vel = moving_allowed ? Vector2D::Polar(speed_, face() + speed_dir_) : Vector2D();
  if (!teleported && moving_allowed && type.player_decay > 0.0) {
    state_.pos += state_.vel / type.player_decay;
    // The server never lets a player leave the pitch plus its margin
    // (rcssserver clamps the position, the velocity stays); without this a
    // player running into the boundary with no landmark in view drifts off
    // without bound.
    const double max_x = sp.pitch_length / 2.0 + sp.pitch_margin;
    const double max_y = sp.pitch_width / 2.0 + sp.pitch_margin;
    state_.pos.x = std::clamp(state_.pos.x, -max_x, max_x);
    state_.pos.y = std::clamp(state_.pos.y, -max_y, max_y);
  }
  if (state_.pos_count < 1000) ++state_.pos_count;
  if (face_count_ < 1000) ++face_count_;
}

void SelfModel::OnLocalized(const SelfPose& pose) {
  state_.pos = pose.pos;
  state_.body = NormalizeAngle(pose.face - state_.neck);
  state_.vel = Vector2D::Polar(speed_, pose.face + speed_dir_);
  state_.pos_count = 0;
  state_.localized = true;
  face_count_ = 0;
}

void SelfModel::OnCommandsSent(const PlayerCommands& commands) { pending_ = commands.body; }

}  // namespace ss2d
