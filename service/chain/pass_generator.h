// PassGenerator: direct, lead and through passes from the holder to every
// eligible teammate (agent2d's StrictCheckPassGenerator, rewritten).
//
//   direct   to the receiver's position;
//   lead     to points on rings around the receiver;
//   through  into space ahead of the receiver (toward +x).
// Receivers: not the holder, known unum, within max_receiver_dist of the
// ball, onside, not our goalie inside our penalty area. Each receive point
// goes through CheckPassCourse (ball speed from the receive step, the
// receiver's reach from the intercept model of its type, rejected when any
// opponent controls the ball first). Per receiver the direct pass plus the
// best max_per_receiver lead/through passes (by x progress and safety) are
// kept, which bounds the branching of the search.
// Immutable after construction; thread-safe.
#ifndef SS2D_SERVICE_CHAIN_PASS_GENERATOR_H_
#define SS2D_SERVICE_CHAIN_PASS_GENERATOR_H_

#include "service/chain/action_generator.h"
#include "service/chain/chain_models.h"

namespace ss2d::chain {

class PassGenerator : public ActionGenerator {
 public:
  struct Options {
    // Passes are generated while the chain has fewer than max_depth
    // actions; lead and through passes only below lead_through_max_depth
    // (agent2d generates every pass for the first action only; direct
    // passes deeper keep the per-node cost low).
    int max_depth = 4;
    int lead_through_max_depth = 1;
    bool direct = true;
    bool lead = true;
    bool through = true;

    // Receivers farther than this from the ball are ignored (HB: 40 m).
    double max_receiver_dist = 40.0;
    // Pass length limits: direct >= 2.2 * kickable area, lead >= 3 m,
    // through >= 5 m (HB); all <= max_dist_factor * the longest a
    // ball_speed_max ball travels (HB 0.8; 0.9 for through).
    double direct_min_dist_kickable_factor = 2.2;
    double lead_min_dist = 3.0;
    double through_min_dist = 5.0;
    double max_dist_factor = 0.8;
    double through_max_dist_factor = 0.9;

    // Receive steps tried after the first feasible one (HB: +2 direct,
    // +3 lead and through).
    int direct_step_range = 2;
    int lead_step_range = 3;
    int through_step_range = 3;

    // First ball speed floor (HB: the default type's real speed max ~1.0;
    // 1.4 for through passes) and arrival speed cap (HB: kickable area +
    // max_dash_power * dash_power_rate * effort_max * 1.8 (direct) or 1.5
    // (others) = 2.17 / 1.99 for the default type).
    double min_first_speed = 1.0;
    double through_min_first_speed = 1.4;
    double direct_max_receive_speed = 2.17;
    double max_receive_speed = 1.99;

    // Lead points: rings of lead_ring_step metres x lead_angles directions
    // around the receiver (HB: 4 rings of 1.1 m x 24 angles; fewer here).
    int lead_rings = 3;
    double lead_ring_step = 1.5;
    int lead_angles = 12;

    // Through points: through_angles directions spread over
    // +-through_half_angle around +x, at through_min_move ..
    // through_max_move metres ahead of the receiver in through_move_step
    // steps (HB: 15 angles over +-40 deg, 6..30 m by 2 m).
    int through_angles = 9;
    double through_half_angle = 40.0;
    double through_min_move = 6.0;
    double through_max_move = 26.0;
    double through_move_step = 4.0;

    // Reject when an opponent controls the ball by receive step +
    // kick_count - 1 + margin (HB: margin 0).
    int opponent_margin = 0;
    // Receive points must be this far inside the pitch lines (metres).
    double pitch_margin = 1.0;
    // Lead/through passes kept per receiver (ours; bounds the branching).
    int max_per_receiver = 4;
  };

  explicit PassGenerator(const ChainModels& models);
  PassGenerator(const ChainModels& models, const Options& options);

  const char* name() const override { return "pass"; }
  void Generate(const PredictState& state, int depth,
                std::vector<CooperativeAction>* out) const override;

 private:
  bool Eligible(const PredictState& state, const PlayerSnap& receiver) const;

  const ChainModels& models_;
  Options options_;
};

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_PASS_GENERATOR_H_
