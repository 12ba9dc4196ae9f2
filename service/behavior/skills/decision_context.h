// DecisionContext: everything one decision of one player reads -- the
// world, the match parameters, the physics models, the intercept table of
// this cycle and derived facts about self (type, body model, kickable).
//
// Built once at the start of a decision and passed by const& to the skills
// and team parts; holds references, so the WorldState, MatchParams and
// SkillModels must outlive it. Not synchronized (one decision, one thread).
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_DECISION_CONTEXT_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_DECISION_CONTEXT_H_

#include <vector>

#include "service/behavior/skills/skill_models.h"
#include "service/physics/intercept_table.h"
#include "service/world/world_state.h"

namespace ss2d {

class DecisionContext {
 public:
  DecisionContext(const WorldState& world, const SkillModels& models);

  const WorldState& world() const { return world_; }
  const SelfState& self() const { return world_.self; }
  const BallState& ball() const { return world_.ball; }
  const SkillModels& models() const { return models_; }
  const ServerParam& sp() const { return models_.server(); }
  const PlayerType& type() const { return models_.type(world_.self.type_id); }
  const PlayerModel& body() const { return models_.body(world_.self.type_id); }
  const InterceptTable& intercept() const { return intercept_; }

  // Cycles to the end of the current half (half_time_cycles apart; -1
  // when the server sets no half time).
  int HalfCyclesLeft() const;

  // The ball is inside self's kickable area now.
  bool kickable() const { return kickable_; }
  // Self's moving state and stamina as the physics models take them.
  BodyKinematics SelfBody() const;
  StaminaState SelfStamina() const;
  BallKinematics Ball() const { return {world_.ball.pos, world_.ball.vel}; }
  // An InterceptPlayer for a teammate or opponent of the world.
  InterceptPlayer AsInterceptPlayer(const PlayerState& p) const;

  // Opponent positions within `radius` of `center` (for the kick planner).
  std::vector<Vector2D> OpponentsNear(const Vector2D& center, double radius) const;
  // The opponent nearest `p`, or nullptr.
  const PlayerState* NearestOpponent(const Vector2D& p) const;
  // The teammate (not self) with `unum`, or nullptr.
  const PlayerState* Teammate(int unum) const;

  // Cycles until our team / theirs controls the ball (self included for
  // ours); InterceptResult::kNever when nobody does.
  int OurCycles() const;
  // Teammate i's (index into world().teammates) intercept cycles plus
  // `staleness_factor` per cycle since it was seen (capped at 10): an old
  // position may be far from where the teammate is now, so who chases is
  // decided against the fresher picture. kNever stays kNever.
  int TeammateCycles(size_t i, double staleness_factor) const;
  int TheirCycles() const { return intercept_.opponent_cycles(); }
  // Where their fastest player controls the ball (the ball itself when no
  // opponent reaches it).
  Vector2D TheirBallPoint() const;

 private:
  const WorldState& world_;
  const SkillModels& models_;
  InterceptTable intercept_;
  bool kickable_ = false;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_DECISION_CONTEXT_H_
