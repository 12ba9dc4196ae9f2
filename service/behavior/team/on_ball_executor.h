// OnBallExecutor: turns the planner's OnBallAction into this cycle's body
// command with the skills -- kicks through the KickExecutor (1-3 kicks to
// the wanted velocity, remembered across cycles), dribbles through the
// kick then the DribbleExecutor's turn/dash cycles, holds through
// HoldBall -- and reports the kick for the say message.
//
// Owns the stateful skills; one per player; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_EXECUTOR_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_EXECUTOR_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/dribble_executor.h"
#include "service/behavior/skills/hold_ball.h"
#include "service/behavior/skills/kick_executor.h"
#include "service/behavior/skills/say_policy.h"
#include "service/behavior/team/on_ball_planner.h"

namespace ss2d {

struct OnBallExecution {
  BodyCmd body;
  // Set when the ball leaves self this cycle (or a kick of a plan is sent).
  std::optional<KickReport> kick;
};

class OnBallExecutor {
 public:
  OnBallExecutor(const KickExecutorOptions& kick = {}, const DribbleExecutorOptions& dribble = {},
                 const HoldBallOptions& hold = {})
      : kick_(kick), dribble_(dribble), hold_(hold) {}

  // REQUIRES: ctx.kickable().
  OnBallExecution Execute(const DecisionContext& ctx, const OnBallAction& action);
  // Keeps the ball one more cycle (HoldBall), facing `face` when it is
  // safe; forgets any kick plan. REQUIRES: ctx.kickable().
  OnBallExecution Hold(const DecisionContext& ctx, const Vector2D& face);
  // The command of a running dribble, or nullopt when none runs.
  std::optional<BodyCmd> ContinueDribble(const DecisionContext& ctx) {
    return dribble_.Continue(ctx);
  }
  void Reset() {
    kick_.Reset();
    dribble_.Reset();
  }

 private:
  KickExecutor kick_;
  DribbleExecutor dribble_;
  HoldBallOptions hold_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_ON_BALL_EXECUTOR_H_
