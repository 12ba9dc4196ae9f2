// SkillModels: the exact physics models the skills use, built once per
// match from its MatchParams -- the ball model, an InterceptEstimator, and
// per player type a PlayerModel and a KickPlanner (which owns the type's
// KickModel).
//
// Immutable after construction; safe to share between threads. A strategy
// builds one lazily on its first decision and rebuilds it only when the
// match parameters change (SameMatch).
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_SKILL_MODELS_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_SKILL_MODELS_H_

#include <cstddef>  // size_t (match_params.h uses it)
#include <vector>

#include "service/params/match_params.h"
#include "service/physics/ball_model.h"
#include "service/physics/intercept_table.h"
#include "service/physics/kick_model.h"
#include "service/physics/kick_planner.h"
#include "service/physics/player_model.h"

namespace ss2d {

struct SkillModelOptions {
  KickPlanner::Options kick_planner;
  InterceptEstimator::Options intercept{
      /*max_cycles=*/60,            // passes and loose balls settle within 60 cycles
      /*allow_back_dash=*/true,     // short backward runs (HB intercept does the same)
      /*max_back_dash_cycles=*/6,   // a back dash is 0.7 as strong; only short ones pay
      /*control_buffer=*/0.1,       // metres of kickable area kept in reserve (kick noise)
      /*use_catch_area=*/true,      // goalies in their own penalty area catch
      /*seen_tackling_frozen=*/5};  // half of tackle_cycles = 10
};

class SkillModels {
 public:
  explicit SkillModels(const MatchParams& params, const SkillModelOptions& options = {});

  const MatchParams& params() const { return params_; }
  const ServerParam& server() const { return params_.server; }
  const BallModel& ball() const { return ball_; }
  const InterceptEstimator& intercept() const { return intercept_; }
  // Models of type `type_id`; the default type for unknown ids.
  const PlayerType& type(int type_id) const { return types_[Index(type_id)]; }
  const PlayerModel& body(int type_id) const { return bodies_[Index(type_id)]; }
  const KickPlanner& planner(int type_id) const { return planners_[Index(type_id)]; }
  const KickModel& kick(int type_id) const { return planners_[Index(type_id)].kick_model(); }

  // True when `params` has the same types and key physics as the params
  // these models were built from.
  bool SameMatch(const MatchParams& params) const;

 private:
  size_t Index(int type_id) const;

  MatchParams params_;
  BallModel ball_;
  InterceptEstimator intercept_;
  std::vector<PlayerType> types_;
  std::vector<PlayerModel> bodies_;
  std::vector<KickPlanner> planners_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_SKILL_MODELS_H_
