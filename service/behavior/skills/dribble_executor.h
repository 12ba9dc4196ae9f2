// DribbleExecutor: the multi-cycle part of a dribble -- after the kick
// that sends the ball ahead, turn toward the dash direction (when the plan
// has turns) and dash for the planned number of cycles, then take the
// ball again.
//
// Start() registers a dribble right after its kick was sent; Continue()
// gives the next command while the dribble is on. It ends (Continue gives
// nullopt) when the dashes are done, the ball is kickable again, a cycle
// was skipped, the play mode left play_on, or the ball is no longer on
// the planned path (self would not control it by the trap cycle).
// Stateful (one per player); not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_DRIBBLE_EXECUTOR_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_DRIBBLE_EXECUTOR_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct DribblePlan {
  // Global dash direction (degrees, our frame).
  double dash_dir = 0.0;
  int turns = 0;
  int dashes = 0;
  double dash_power = 100.0;
  // Where the ball should be when the dashes are over.
  Vector2D trap_point;
};

struct DribbleExecutorOptions {
  // Abort when self's intercept estimate of the ball is this many cycles
  // later than the plan's remaining cycles (the ball went astray).
  int max_intercept_slip = 2;
};

class DribbleExecutor {
 public:
  explicit DribbleExecutor(const DribbleExecutorOptions& options = {}) : options_(options) {}

  // Registers `plan`; its kick was sent in cycle `kick_cycle`.
  void Start(const DribblePlan& plan, int kick_cycle);
  // The command for this cycle, or nullopt when the dribble is over.
  std::optional<BodyCmd> Continue(const DecisionContext& ctx);
  void Reset() { active_ = false; }
  bool active() const { return active_; }

 private:
  DribbleExecutorOptions options_;
  bool active_ = false;
  DribblePlan plan_;
  int last_cycle_ = 0;
  int turns_left_ = 0;
  int dashes_left_ = 0;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_DRIBBLE_EXECUTOR_H_
