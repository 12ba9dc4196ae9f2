// KickExecutor: gives the ball a target velocity with 1-3 kicks (the
// physics KickPlanner), keeping it inside the kickable area and away from
// nearby opponents between kicks.
//
// Remembers the plan across cycles: while the wanted velocity is the same
// and the ball is where the plan put it (within tolerance), the next kick
// of the plan is sent; otherwise it re-plans from the observed state.
// When no plan reaches the target, the best-effort plan (smallest error)
// is used. Stateful (one per player); not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_KICK_EXECUTOR_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_KICK_EXECUTOR_H_

#include <optional>
#include <vector>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"
#include "service/physics/kick_planner.h"

namespace ss2d {

struct KickExecutorOptions {
  // The remembered plan is followed while the observed ball is within
  // these of the planned ball state (metres, m/cycle); kick noise is at
  // most ~0.1 * power/100 m/cycle per kick (kick_rand 0.1).
  double follow_pos_tolerance = 0.15;
  // A new target velocity within this of the remembered one keeps the plan.
  double same_target_tolerance = 0.05;
  // Opponents within this of the ball are kept away from (metres).
  double opponent_radius = 5.0;
  // The most kicks a plan may use (1 in set plays: a second touch is a
  // free_kick_fault).
  int max_kicks = 3;
};

struct KickExecution {
  KickCmd kick;
  // Kicks the current plan has left after this one (0 = the ball leaves).
  int kicks_left = 0;
  // True when the plan reaches the target within the planner tolerance.
  bool reaches_target = false;
  // The ball velocity right after this kick (noise-free).
  Vector2D ball_vel_after;
};

class KickExecutor {
 public:
  explicit KickExecutor(const KickExecutorOptions& options = {}) : options_(options) {}

  // The kick for this cycle toward `target_vel`, or nullopt when the ball
  // is not kickable. `max_kicks` <= 0 uses Options::max_kicks.
  std::optional<KickExecution> Execute(const DecisionContext& ctx, const Vector2D& target_vel,
                                       int max_kicks = 0);
  // Forgets the remembered plan.
  void Reset() { plan_.reset(); }
  bool has_plan() const { return plan_.has_value(); }

 private:
  struct Memory {
    int next_cycle = 0;  // the cycle the next kick belongs to
    Vector2D target_vel;
    std::vector<KickCommand> kicks;
    std::vector<Vector2D> ball_path;  // planned ball positions before kicks 1..
    std::vector<Vector2D> vel_after;  // planned velocity after each kick
    size_t next = 0;
    bool reachable = false;
  };

  KickExecutorOptions options_;
  std::optional<Memory> plan_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_KICK_EXECUTOR_H_
