// SetPlay: who takes our set plays and when.
//
// Taker: the goalie for goal kicks and after its catch; the kick-off
// taker (DynamicFormation::kKickOffTaker) for kick-offs; otherwise the
// field player nearest the ball among those the world knows (ties: lower
// unum). Every player computes the same from a shared picture, so exactly
// one goes. The taker kicks once it has waited `wait_cycles` since the
// mode began (teammates take their positions) and at the latest after
// `max_wait_cycles` (rcssserver drops the ball when a set play is not
// taken within drop_ball_time = 100 cycles). Immutable; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_SET_PLAY_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_SET_PLAY_H_

#include "service/world/world_state.h"

namespace ss2d {

struct SetPlayOptions {
  // Cycles to wait before kicking (HB waits ~20-30 in free kicks).
  int wait_cycles = 15;
  int kick_off_wait_cycles = 2;
  int goalie_wait_cycles = 20;
  int max_wait_cycles = 60;
  // Players seen longer ago than this are not counted as takers (cycles).
  int max_pos_count = 10;
};

class SetPlay {
 public:
  explicit SetPlay(const SetPlayOptions& options = {}) : options_(options) {}

  // The unum of our taker for the world's (our) set play.
  int SelectTaker(const WorldState& w) const;
  bool SelfIsTaker(const WorldState& w) const { return SelectTaker(w) == w.self.unum; }
  // True when the taker should kick now, `elapsed` cycles into the mode.
  bool ReadyToKick(const WorldState& w, int elapsed) const;

  const SetPlayOptions& options() const { return options_; }

 private:
  SetPlayOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_SET_PLAY_H_
