#include "service/behavior/team/chain_on_ball_planner.h"

#include "service/behavior/strategy_factory.h"

namespace ss2d {

ChainOnBallPlanner::ChainOnBallPlanner(const chain::ChainConfig& config,
                                       const RuleBasedPlannerOptions& rules,
                                       double pressed_hold_dist, const StaminaPolicy& stamina)
    : config_(config), rules_(rules, stamina), pressed_hold_dist_(pressed_hold_dist) {}

OnBallAction ChainOnBallPlanner::Translate(const chain::CooperativeAction& a) {
  OnBallAction out;
  out.target = a.target;
  out.first_speed = a.first_ball_speed;
  out.max_kicks = a.kick_count > 0 ? std::min(a.kick_count + 1, 3) : 3;
  out.receiver_unum = a.receiver_unum;
  switch (a.kind) {
    case chain::ActionKind::kHold:
      out.kind = OnBallAction::Kind::kHold;
      break;
    case chain::ActionKind::kPass:
    case chain::ActionKind::kCross:
      out.kind = OnBallAction::Kind::kPass;
      break;
    case chain::ActionKind::kDribble:
      out.kind = OnBallAction::Kind::kDribble;
      out.dash_dir = a.dash_dir;
      out.turns = a.turn_count;
      out.dashes = a.dash_count;
      out.max_kicks = 1;
      break;
    case chain::ActionKind::kShoot:
      out.kind = OnBallAction::Kind::kShoot;
      break;
    case chain::ActionKind::kClear:
      out.kind = OnBallAction::Kind::kClear;
      break;
  }
  return out;
}

OnBallAction ChainOnBallPlanner::Plan(const DecisionContext& ctx, const OnBallRequest& request) {
  if (request.set_play || ctx.ball().pos.x < rules_below_x_) return rules_.Plan(ctx, request);
  if (!planner_ || built_for_ != &ctx.models()) {
    planner_.reset();
    models_ = std::make_unique<chain::ChainModels>(ctx.models().params());
    planner_ = std::make_unique<chain::ChainPlanner>(*models_, config_);
    built_for_ = &ctx.models();
  }
  const chain::ChainResult r = planner_->Plan(ctx.world(), request.deadline);
  if (r.actions.empty()) return rules_.Plan(ctx, request);
  if (pressed_hold_dist_ > 0.0 && r.actions.front().kind == chain::ActionKind::kHold) {
    const PlayerState* opp = ctx.NearestOpponent(ctx.ball().pos);
    if (opp != nullptr && opp->pos.Dist(ctx.ball().pos) <= pressed_hold_dist_) {
      return rules_.Plan(ctx, request);
    }
  }
  OnBallAction out = Translate(r.actions.front());
  out.value = r.value;
  out.nodes = r.nodes_evaluated;
  out.depth = r.depth_reached;
  // A shot the rules find open beats a chain that does not shoot.
  if (out.kind != OnBallAction::Kind::kShoot) {
    if (auto shot = rules_.BestShot(ctx, 3)) return *shot;
  }
  return out;
}

std::unique_ptr<OnBallPlanner> MakeChainOnBallPlanner(const StrategyConfig& config) {
  const chain::ChainConfig chain_config = config.chain ? *config.chain : chain::ChainConfig{};
  auto planner = std::make_unique<ChainOnBallPlanner>(
      chain_config, config.rules, config.chain_pressed_hold_dist, StaminaPolicy(config.stamina));
  planner->set_rules_below_x(config.chain_min_x);
  return planner;
}

}  // namespace ss2d
