// SayCodec: our team's compact `say` messages, within rcssserver's limits
// (say_msg_size = 10 characters from [0-9A-Za-z().+-*/?<>_ ], rcssserver
// src/player_command_tok.lpp). We use the 71 characters without space and
// parentheses (safe quoted or not) as base-71 digits; the first character
// names the message kind.
//
//   'b' + 8 digits  (9 chars): ball position (0.1 m steps over
//                   [-57.5, 57.5] x [-39, 39]), velocity (0.01 m/cycle
//                   steps over [-3, 3]^2) and the sender's distance to the
//                   ball (0.5 m steps over [0, 63.5]; how good its estimate
//                   is).
//   'p' + 9 digits (10 chars): ball position (0.2 m), velocity (0.02), a pass
//                   receiver (unum 1..11) and target point (1 m steps).
//   'o' + 9 digits (10 chars): up to three opponents the sender saw this
//                   cycle: uniform number (1..11) and position (0.6 m
//                   steps), an empty slot coded as number 0.
//   's' + 9 digits (10 chars): the sender's own position (0.25 m steps)
//                   and up to two opponents it saw this cycle (as in 'o'):
//                   what the ball holder needs to pass to the sender.
// Values are in OUR frame (sender and listeners share it). Out-of-range
// values are clamped. Maximum errors: half a step (see kBallPosStep, ...).
//
// Thread-safety: pure functions.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_SAY_CODEC_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_SAY_CODEC_H_

#include <array>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "service/geom/vector2d.h"

namespace ss2d {

inline constexpr double kSayBallPosStep = 0.1;
inline constexpr double kSayBallVelStep = 0.01;
inline constexpr double kSayPassBallPosStep = 0.2;
inline constexpr double kSayPassBallVelStep = 0.02;
inline constexpr double kSayPassTargetStep = 1.0;
inline constexpr double kSaySenderDistStep = 0.5;
inline constexpr double kSayOpponentPosStep = 0.6;
inline constexpr int kSayMaxOpponents = 3;
inline constexpr double kSaySelfPosStep = 0.25;
inline constexpr int kSaySelfMaxOpponents = 2;

struct SaidPlayer {
  int unum = 0;  // 1..11
  Vector2D pos;
};

struct SayMessage {
  enum class Kind { kBall, kPass, kOpponents, kSelf };
  Kind kind = Kind::kBall;
  Vector2D ball_pos;
  Vector2D ball_vel;
  // kBall only: the sender's distance to the ball (m); kPass: the kicker,
  // who had the ball within its kickable area (decoded as 1 m).
  double sender_dist = 0.0;
  // The sender kicked the ball at the cycle it spoke: `ball_vel` is the
  // velocity its kick gave (kPass: always). A kBall kick message is coded as
  // sender distance level 0 (other reports use level 1 or more, so a sender
  // within a quarter step of the ball reports half a step).
  bool kick = false;
  // kPass only.
  int receiver = 0;
  Vector2D target;
  // kOpponents and kSelf (the ball members are unused): the first
  // num_opponents entries; more than kSayMaxOpponents (kSelf:
  // kSaySelfMaxOpponents) are not sent.
  std::array<SaidPlayer, kSayMaxOpponents> opponents{};
  int num_opponents = 0;
  // kSelf only: where the sender is (its unum comes with the hear).
  Vector2D sender_pos;
};

// Encodes `msg`; the result is at most 10 characters.
std::string EncodeSay(const SayMessage& msg);

// Decodes a message produced by EncodeSay. Quotes around it are accepted.
// InvalidArgument for anything else (e.g. another team's messages).
absl::StatusOr<SayMessage> DecodeSay(std::string_view text);

// True when every character of `text` is allowed in a say message and it
// is not longer than 10 characters.
bool IsValidSayText(std::string_view text);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_SAY_CODEC_H_
