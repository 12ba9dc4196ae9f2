// PlayMode: the referee's play mode, seen from our side.
//
// The server names modes by side (kick_in_l, goal_r, ...); the brain works
// with "ours"/"theirs". ParsePlayMode turns the server's string and our side
// into a PlayMode.
#ifndef SS2D_SERVICE_WORLD_PLAY_MODE_H_
#define SS2D_SERVICE_WORLD_PLAY_MODE_H_

#include <string_view>

namespace ss2d {

enum class GameMode {
  kUnknown,
  kBeforeKickOff,
  kTimeOver,
  kPlayOn,
  kKickOff,
  kKickIn,
  kFreeKick,
  kIndirectFreeKick,
  kCornerKick,
  kGoalKick,
  kGoal,  // a goal was just scored (side = the scoring team)
  kDropBall,
  kOffside,  // side = the offending team
  kFoulCharge,
  kFoulPush,
  kBackPass,
  kFreeKickFault,
  kCatchFault,
  kIllegalDefense,
  kGoalieCatch,  // goalie_catch_ball_l|r (side = the goalie's team)
  kPenaltySetup,
  kPenaltyReady,
  kPenaltyTaken,
  kPenaltyMiss,
  kPenaltyScore,
};

enum class ModeSide { kNone, kOurs, kTheirs };

struct PlayMode {
  GameMode mode = GameMode::kUnknown;
  ModeSide side = ModeSide::kNone;

  bool operator==(const PlayMode& o) const { return mode == o.mode && side == o.side; }
  bool operator!=(const PlayMode& o) const { return !(*this == o); }

  // True in modes where the ball is in free play.
  bool IsPlayOn() const { return mode == GameMode::kPlayOn; }
  // True when our team restarts play (kick-off, kick-in, free kick, corner,
  // goal kick, and a free kick after the opponents' offence).
  bool IsOurSetPlay() const;
  bool IsTheirSetPlay() const;
  // True where a player may use `move` (before kick-off, after a goal).
  bool AllowsMove() const { return mode == GameMode::kBeforeKickOff || mode == GameMode::kGoal; }
  // True in the stoppages after an offence or a goal, where the clock
  // stands still and nobody may kick.
  bool IsStoppage() const;
  // True where the server accepts a kick of a kickable ball (not before
  // kick-off, after a goal, in offence stoppages or at time over).
  bool KickAllowed() const;
  // True where the server accepts a goalie's catch (play_on, penalty taken).
  bool CatchAllowed() const;
};

// `server_mode` is the server's string (e.g. "kick_in_l"); `our_side_left`
// tells which suffix is ours. The referee's goal announcement goal_l_N /
// goal_r_N parses as kGoal. Unknown strings (including referee events such
// as foul_l or yellow_card_r_3) give GameMode::kUnknown with kNone.
PlayMode ParsePlayMode(std::string_view server_mode, bool our_side_left);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PLAY_MODE_H_
