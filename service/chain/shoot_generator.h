// ShootGenerator: the best shot at their goal (agent2d's ShootGenerator,
// rewritten and simplified).
//
// Target points are spread along the goal mouth (posts shrunk inward by
// min(1.5, 0.6 + 0.042 * distance), HB). Each is tried with the fastest
// one-kick speed and with ball_speed_max (more kicks); a shot is blocked
// when the goalie (catch area inside its penalty area) or any field player
// controls the ball before it crosses the goal line (intercept model on
// the ball's path). The unblocked shot with the largest opponent margin
// (then fewer kicks, then farthest in angle from the goalie) is returned, at most one
// per state. A shot is a final action (the predicted state scores).
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_SHOOT_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_SHOOT_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

class ShootGenerator : public ActionGenerator {
 public:
  struct Options {
    // Shots are generated while the chain has fewer than max_depth actions.
    int max_depth = 4;
    // Only within this distance of the goal centre (HB: 30 m).
    double max_dist = 30.0;
    // Target points across the goal mouth (HB: 25).
    int points = 9;
    // Blocked when an opponent controls the ball by the crossing cycle +
    // kick_count - 1 + margin.
    int opponent_margin = 0;
    // Slowest acceptable first speed (HB: 1.5, and at least
    // (dist + 5) * (1 - ball_decay)).
    double min_speed = 1.5;
  };

  explicit ShootGenerator(const ChainModels& models);
  ShootGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "shoot"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_SHOOT_GENERATOR_H_
