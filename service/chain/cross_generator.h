// CrossGenerator: fast balls from a wide attacking position to teammates
// near their goal (agent2d's CrossGenerator, rewritten).
//
// Active when the ball is beyond min_ball_x and wider than min_abs_y.
// Receivers within max_receiver_goal_dist of the goal centre; points on
// the ball->receiver line shifted by +-angle_step degrees and
// +-dist_step metres; each goes through CheckPassCourse with a high
// minimum speed and no arrival-speed cap. The safest cross per receiver
// is kept.
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_CROSS_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_CROSS_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

class CrossGenerator : public ActionGenerator {
 public:
  struct Options {
    // Crosses are generated while the chain has fewer than max_depth
    // actions (HB: first action only).
    int max_depth = 2;
    // Wide attacking area (ours; HB has no area test, only the receivers').
    double min_ball_x = 25.0;
    double min_abs_y = 10.0;
    // Receivers within this distance of the goal centre (HB: 16 m).
    double max_receiver_goal_dist = 16.0;
    // 5 angles x 3 distances around the receiver (HB: 5 angles of 3 deg,
    // 5 distances of 0.9 m).
    int half_angles = 2;
    double angle_step = 3.0;
    int half_dists = 1;
    double dist_step = 0.9;
    // Receive steps tried after the first feasible one (HB: 2..12).
    int step_range = 10;
    // HB: 0.67 * ball_speed_max.
    double min_first_speed = 2.0;
    int opponent_margin = 0;
  };

  explicit CrossGenerator(const ChainModels& models);
  CrossGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "cross"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_CROSS_GENERATOR_H_
