// ChainStrategy ("chain"; "rules" without the chain planner): the team
// that plays against helios-base, assembled from replaceable parts.
//
//   on the ball        LookFirst (hold and look at the stale opponents
//                      first, when nobody can take the ball soon);
//                      OnBallPlanner (chain first action, or rules) ->
//                      OnBallExecutor (kick planner, dribble, hold)
//   off the ball       DynamicFormation homes; SupportPositioner
//                      (OffBallMovement) in attack, CutbackSupport with
//                      the ball wide at their by-line; ProximityAssigner
//                      (DefensiveAssigner) marking in defence, ChannelGuard
//                      for the side backs;
//                      InterceptSkill for the fastest of us; PressPolicy
//                      block of the dribble lane by the second; tackles
//   set plays          SetPlay (taker, wait), one-kick plans
//   goalie             Goalie
//   every cycle        StaminaPolicy on every dash, ViewControl (neck +
//                      view width), SayPolicy (ball / pass messages)
// With StrategyConfig::shared_marking and a team attached (SetTeam), the
// defence follows one marking assignment per team and cycle
// (TeamDecisions::Marking).
// Memory across cycles: the play mode's start, the last set-play kick (no
// second touch), who touched the ball last (back-pass rule), the skills'
// plans. One instance per player session; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_CHAIN_STRATEGY_H_
#define SS2D_SERVICE_BEHAVIOR_CHAIN_STRATEGY_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "service/behavior/skills/decision_context.h"
#include "service/behavior/skills/look_first.h"
#include "service/behavior/strategy.h"
#include "service/behavior/strategy_config.h"
#include "service/behavior/team/channel_guard.h"
#include "service/behavior/team/cutback_support.h"
#include "service/behavior/team/on_ball_executor.h"
#include "service/behavior/team/on_ball_planner.h"
#include "service/behavior/team/team_decisions.h"

namespace ss2d {

class ChainStrategy : public Strategy {
 public:
  // `planner` may be null: the rule-based planner is used (name "rules").
  ChainStrategy(const StrategyConfig& config, std::unique_ptr<OnBallPlanner> planner);

  std::string name() const override { return name_; }
  PlayerCommands Decide(const WorldState& world, const MatchParams& params,
                        const DecisionBudget& budget, DecisionStats* stats) override;
  void SetTeam(std::shared_ptr<TeamDecisions> team) override { team_ = std::move(team); }

  // The marking spot this player went for in its last decision, if it
  // marked (for tests and logs).
  const std::optional<Vector2D>& last_mark_spot() const { return last_mark_spot_; }

  // The last on-ball action planned (for tests and logs).
  const std::optional<OnBallAction>& last_action() const { return last_action_; }

 private:
  void UpdateMemory(const WorldState& w);
  bool CooldownActive(const WorldState& w) const;
  TeamPhase Phase(const DecisionContext& ctx) const;
  int ChaserUnum(const DecisionContext& ctx) const;
  bool ShouldIntercept(const DecisionContext& ctx) const;
  bool OurKickOff(const WorldState& w, const ServerParam& sp) const;

  BodyCmd FieldPlayer(const DecisionContext& ctx, const DecisionBudget& budget,
                      std::optional<KickReport>* kick, std::vector<LookTarget>* look);
  BodyCmd OnBall(const DecisionContext& ctx, const DecisionBudget& budget, bool set_play,
                 std::optional<KickReport>* kick, std::vector<LookTarget>* look);
  BodyCmd Position(const DecisionContext& ctx, TeamPhase phase);
  // The ball the formation is placed for (config_.formation_reach_max_step):
  // where the first player will control it, or the ball now.
  Vector2D FormationBall(const DecisionContext& ctx) const;
  // Whether this player marks now, and where: its own assignment, or with
  // shared_marking the team's one for this cycle.
  std::optional<Vector2D> MarkSpot(const DecisionContext& ctx, TeamPhase phase);
  BodyCmd GoTo(const DecisionContext& ctx, const Vector2D& target, double dist_thr,
               RunUrgency urgency);

  StrategyConfig config_;
  std::string name_;
  std::unique_ptr<OnBallPlanner> planner_;
  RuleBasedOnBallPlanner rules_;
  DynamicFormation formation_;
  SetPlay set_play_;
  StaminaPolicy stamina_;
  SupportPositioner support_;
  CutbackSupport cutback_;
  ProximityAssigner assigner_;
  ChannelGuard channel_;
  PressPolicy press_;
  Goalie goalie_;
  OnBallExecutor executor_;
  LookFirst look_first_;
  ViewControl view_;
  std::unique_ptr<SkillModels> models_;
  // The team's shared decisions (null: none attached).
  std::shared_ptr<TeamDecisions> team_;

  std::optional<OnBallAction> last_action_;
  std::optional<Vector2D> last_mark_spot_;
  // This decision is a LookFirst hold (its kick keeps the ball at the feet).
  bool look_hold_ = false;
  // The on-ball search of the current decision (reset by each Decide).
  DecisionStats search_stats_;
  PlayMode mode_;
  int mode_elapsed_ = 0;
  bool has_mode_ = false;
  // Our last set-play kick: no second touch until someone else touches.
  bool set_play_kicked_ = false;
  int set_play_kick_cycle_ = 0;
  // The last touch was by a teammate or self (back-pass rule for catches).
  bool ours_touched_last_ = false;
  // The teammate we last sent attentionto for (0: off; -1: none sent yet).
  int attention_unum_ = -1;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_CHAIN_STRATEGY_H_
