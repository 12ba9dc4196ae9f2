#include "service/behavior/team/set_play.h"

#include "service/behavior/team/dynamic_formation.h"

namespace ss2d {
namespace {

int GoalieUnum(const WorldState& w) {
  if (w.self.goalie) return w.self.unum;
  for (const PlayerState& t : w.teammates) {
    if (t.goalie) return t.unum;
  }
  return 1;
}

}  // namespace

int SetPlay::SelectTaker(const WorldState& w) const {
  const GameMode m = w.play_mode.mode;
  if (m == GameMode::kGoalKick || m == GameMode::kGoalieCatch) return GoalieUnum(w);
  if (m == GameMode::kKickOff) return DynamicFormation::kKickOffTaker;
  if (m == GameMode::kFreeKick && w.self.goalie && w.self.pos.Dist(w.ball.pos) < 2.0) {
    return w.self.unum;  // our goalie's free kick after a catch
  }
  int best = w.self.goalie ? 0 : w.self.unum;
  double best_d = w.self.goalie ? 1e9 : w.self.pos.Dist(w.ball.pos);
  for (const PlayerState& t : w.teammates) {
    if (t.goalie || t.unum <= 0 || t.pos_count > options_.max_pos_count) continue;
    const double d = t.pos.Dist(w.ball.pos);
    if (d < best_d - 1e-9 || (d < best_d + 1e-9 && t.unum < best)) {
      best_d = d;
      best = t.unum;
    }
  }
  return best;
}

bool SetPlay::ReadyToKick(const WorldState& w, int elapsed) const {
  if (elapsed >= options_.max_wait_cycles) return true;
  const GameMode m = w.play_mode.mode;
  if (m == GameMode::kKickOff) return elapsed >= options_.kick_off_wait_cycles;
  if (m == GameMode::kGoalKick || m == GameMode::kGoalieCatch || w.self.goalie) {
    return elapsed >= options_.goalie_wait_cycles;
  }
  return elapsed >= options_.wait_cycles;
}

}  // namespace ss2d
