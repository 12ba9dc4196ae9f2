#include "client-agent/runtime/fallback_policy.h"

#include <array>
#include <cmath>
#include <string_view>

namespace ss2d::agent {
namespace {

// Forget the ball after this many decision points without seeing it.
constexpr int64_t kBallMemory = 10;
constexpr double kAheadDegrees = 15;
constexpr double kCloseMeters = 20;
constexpr double kSearchTurn = 60;
constexpr double kDashPower = 80;

bool StartsWith(const std::string& text, std::string_view prefix) {
  return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

double NormalizeDegrees(double angle) {
  angle = std::fmod(angle + 180.0, 360.0);
  if (angle < 0) angle += 360.0;
  return angle - 180.0;
}

// Referee messages that change the play mode to one where move is not
// allowed (everything the referee says that is a play mode).
constexpr std::array<std::string_view, 21> kNoMovePrefixes = {
    "play_on",    "kick_off_",        "kick_in_",     "free_kick_",       "corner_kick_",
    "goal_kick_", "drop_ball",        "offside_",     "foul_charge_",     "foul_push_",
    "back_pass_", "free_kick_fault_", "catch_fault_", "illegal_defense_", "indirect_free_kick_",
    "penalty_",   "time_over",        "time_up",      "first_half_over",  "pause",
    "human_judge"};

}  // namespace

FormationSpot FormationSpotFor(int unum) {
  // A 4-4-2 in our own half; kick-off safe (outside the center circle).
  static constexpr std::array<FormationSpot, 11> kSpots = {{
      {-50.0, 0.0},    // 1 goalie
      {-38.0, -20.0},  // 2
      {-40.0, -7.0},   // 3
      {-40.0, 7.0},    // 4
      {-38.0, 20.0},   // 5
      {-25.0, -20.0},  // 6
      {-26.0, -6.0},   // 7
      {-26.0, 6.0},    // 8
      {-25.0, 20.0},   // 9
      {-12.0, -8.0},   // 10
      {-12.0, 8.0},    // 11
  }};
  if (unum < 1 || unum > 11) return {-20.0, 0.0};
  return kSpots[static_cast<size_t>(unum - 1)];
}

bool PlayModeAllowsMove(const std::string& play_mode) {
  if (play_mode == "before_kick_off" || play_mode == "half_time" || play_mode == "goal_l" ||
      play_mode == "goal_r" || StartsWith(play_mode, "goal_l_") ||
      StartsWith(play_mode, "goal_r_")) {
    return true;
  }
  return false;
}

void FallbackPolicy::SetInit(const brain::v1::InitReply& init) {
  unum_ = init.unum();
  move_allowed_ = PlayModeAllowsMove(init.play_mode());
}

void FallbackPolicy::Observe(const brain::v1::ServerMessage& message) {
  if (message.has_hear() && message.hear().has_referee()) {
    const std::string& referee = message.hear().referee();
    if (PlayModeAllowsMove(referee)) {
      move_allowed_ = true;
    } else {
      for (std::string_view prefix : kNoMovePrefixes) {
        if (StartsWith(referee, prefix)) {
          move_allowed_ = false;
          break;
        }
      }
    }
  } else if (message.has_fullstate()) {
    move_allowed_ = PlayModeAllowsMove(message.fullstate().play_mode());
  } else if (message.has_sense_body()) {
    head_angle_ = message.sense_body().head_angle();
  } else if (message.has_see()) {
    const brain::v1::See& see = message.see();
    if (see.ball_seen()) {
      ball_known_ = true;
      ball_direction_body_ = NormalizeDegrees(see.ball().direction() + head_angle_);
      ball_distance_ = see.ball().distance();
      decisions_since_ball_ = 0;
    }
  }
}

void FallbackPolicy::NoteSent(const brain::v1::PlayerCommands& sent) {
  ++decisions_since_ball_;
  if (sent.has_body() && sent.body().has_turn()) {
    ball_direction_body_ = NormalizeDegrees(ball_direction_body_ - sent.body().turn().moment());
  }
}

brain::v1::PlayerCommands FallbackPolicy::Decide() {
  ++count_;
  brain::v1::PlayerCommands commands;
  brain::v1::BodyCommand* body = commands.mutable_body();
  if (move_allowed_) {
    const FormationSpot spot = FormationSpotFor(unum_);
    body->mutable_move()->set_x(spot.x);
    body->mutable_move()->set_y(spot.y);
    return commands;
  }
  if (ball_known_ && decisions_since_ball_ <= kBallMemory) {
    if (std::abs(ball_direction_body_) > kAheadDegrees || ball_distance_ > kCloseMeters) {
      body->mutable_turn()->set_moment(ball_direction_body_);
    } else {
      body->mutable_dash()->set_power(kDashPower);
      body->mutable_dash()->set_direction(ball_direction_body_);
    }
    return commands;
  }
  body->mutable_turn()->set_moment(kSearchTurn);
  return commands;
}

}  // namespace ss2d::agent
