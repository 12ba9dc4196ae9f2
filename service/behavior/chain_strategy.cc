#include "service/behavior/chain_strategy.h"

#include <algorithm>
#include <cmath>

#include "service/behavior/skills/go_to_point.h"
#include "service/behavior/skills/intercept_skill.h"
#include "service/behavior/skills/tackle_decision.h"

namespace ss2d {
namespace {

// Scan moment when not localized (a turn of 60 deg shows new flags).
constexpr double kScanMoment = 60.0;
// Distance (metres) within which a player seen kicking is the one who
// touched the ball.
constexpr double kTouchDist = 2.0;

}  // namespace

ChainStrategy::ChainStrategy(const StrategyConfig& config, std::unique_ptr<OnBallPlanner> planner)
    : config_(config),
      name_(planner ? "chain" : "rules"),
      planner_(std::move(planner)),
      rules_(config.rules, StaminaPolicy(config.stamina)),
      formation_(config.formation),
      set_play_(config.set_play),
      stamina_(config.stamina),
      support_(config.support),
      cutback_(config.support),
      assigner_(config.marking),
      channel_(config.marking),
      press_(config.press),
      goalie_(config.goalie),
      executor_(config.kick, config.dribble, config.hold),
      look_first_(config.look_first),
      view_(config.view) {}

void ChainStrategy::UpdateMemory(const WorldState& w) {
  if (!has_mode_ || w.play_mode != mode_) {
    mode_ = w.play_mode;
    mode_elapsed_ = 0;
    has_mode_ = true;
    if (!w.play_mode.IsPlayOn()) ours_touched_last_ = false;
    executor_.Reset();
  } else {
    ++mode_elapsed_;
  }
  // Touches seen this cycle.
  for (const PlayerState& t : w.teammates) {
    if ((t.kicking || t.tackling) && t.pos.Dist(w.ball.pos) < kTouchDist) ours_touched_last_ = true;
  }
  for (const PlayerState& o : w.opponents) {
    if ((o.kicking || o.tackling) && o.pos.Dist(w.ball.pos) < kTouchDist) {
      ours_touched_last_ = false;
      set_play_kicked_ = false;
    }
  }
  if (set_play_kicked_) {
    bool other_touch = false;
    for (const PlayerState& t : w.teammates) {
      other_touch =
          other_touch || ((t.kicking || t.tackling) && t.pos.Dist(w.ball.pos) < kTouchDist);
    }
    const bool restarted = !w.play_mode.IsPlayOn() && mode_elapsed_ == 0;
    if (other_touch || restarted || w.cycle - set_play_kick_cycle_ > 100 ||
        w.cycle < set_play_kick_cycle_) {
      set_play_kicked_ = false;
    }
  }
}

bool ChainStrategy::CooldownActive(const WorldState& /*w*/) const { return set_play_kicked_; }

bool ChainStrategy::OurKickOff(const WorldState& w, const ServerParam& sp) const {
  if (w.play_mode.mode == GameMode::kGoal) return w.play_mode.side == ModeSide::kTheirs;
  const int half = sp.half_time_cycles > 0 ? w.cycle / sp.half_time_cycles : 0;
  const bool left_kicks = half % 2 == 0;
  return left_kicks == (w.our_side != Side::kRight);
}

TeamPhase ChainStrategy::Phase(const DecisionContext& ctx) const {
  const PlayMode& m = ctx.world().play_mode;
  if (m.IsOurSetPlay()) return TeamPhase::kAttack;
  if (m.IsTheirSetPlay()) return TeamPhase::kDefend;
  const int ours = ctx.OurCycles();
  const int theirs = ctx.TheirCycles();
  if (ours < theirs) return TeamPhase::kAttack;
  if (theirs < ours) return TeamPhase::kDefend;
  return TeamPhase::kContested;
}

int ChainStrategy::ChaserUnum(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  int best = w.self.unum;
  int best_c = ctx.intercept().self_cycles();
  const auto& tm = ctx.intercept().teammates();
  for (size_t i = 0; i < w.teammates.size() && i < tm.size(); ++i) {
    const PlayerState& t = w.teammates[i];
    if (t.goalie || t.unum <= 0) continue;
    const int c = ctx.TeammateCycles(i, config_.teammate_staleness_factor);
    if (c < best_c || (c == best_c && t.unum < best)) {
      best_c = c;
      best = t.unum;
    }
  }
  return best;
}

bool ChainStrategy::ShouldIntercept(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  const InterceptResult& me = ctx.intercept().self();
  if (!me.reachable()) return false;
  // Not far behind their fastest (config_.chase_their_lead): below it
  // only the press in our third (press_x) still sends us.
  const bool in_time = me.cycles <= config_.chase_always_cycles ||
                       me.cycles < ctx.TheirCycles() + config_.chase_their_lead;
  if (in_time && ChaserUnum(ctx) == w.self.unum) return true;
  // Near the ball: go whoever else is faster (unless one of us has it).
  if (config_.chase_near_cycles > 0 && me.cycles <= config_.chase_near_cycles &&
      ctx.intercept().teammate_cycles() > 0) {
    return true;
  }
  // The announced receiver of a pass still on its way.
  if (config_.receiver_chase_cycles > 0 && w.heard_pass.receiver == w.self.unum &&
      w.cycle >= w.heard_pass.cycle &&
      w.cycle - w.heard_pass.cycle <= config_.receiver_chase_cycles && ctx.OurCycles() > 0) {
    return true;
  }
  // Nobody of ours controls the ball: within chase_tolerance of the fastest
  // teammate, go too when they would get it first or it is in our half.
  int others = InterceptResult::kNever;
  const auto& all = ctx.intercept().teammates();
  for (size_t i = 0; i < w.teammates.size() && i < all.size(); ++i) {
    if (!w.teammates[i].goalie) {
      others = std::min(others, ctx.TeammateCycles(i, config_.teammate_staleness_factor));
    }
  }
  if (in_time && others > 0 && me.cycles <= others + config_.chase_tolerance &&
      (ctx.TheirCycles() <= others || w.ball.pos.x < 0.0)) {
    return true;
  }
  // Press with a second player when they get the ball in our third
  // (unless that player blocks the shot lane: PressOptions::shot_zone_abs_y).
  if (w.ball.pos.x < config_.press_x && std::fabs(w.ball.pos.y) < config_.press_max_abs_y &&
      ctx.TheirCycles() < ctx.OurCycles() && press_.Role(ctx) != PressRole::kBlock) {
    int faster = 0;
    const auto& tm = ctx.intercept().teammates();
    for (size_t i = 0; i < w.teammates.size() && i < tm.size(); ++i) {
      if (!w.teammates[i].goalie &&
          ctx.TeammateCycles(i, config_.teammate_staleness_factor) < me.cycles) {
        ++faster;
      }
    }
    return faster <= 1;
  }
  return false;
}

BodyCmd ChainStrategy::GoTo(const DecisionContext& ctx, const Vector2D& target, double dist_thr,
                            RunUrgency urgency) {
  const SelfState& self = ctx.self();
  GoToPointOptions go;
  go.dist_thr = dist_thr;
  go.max_power =
      stamina_.LimitDashPower(self, ctx.type(), ctx.sp(), 100.0, urgency, ctx.HalfCyclesLeft());
  go.wide_omni_dash_dist = config_.position_omni_dash_dist;
  go.wide_omni_min_rate = config_.position_omni_min_rate;
  search_stats_.target = target;
  if (auto cmd = GoToPoint(ctx.body(), self, target, go)) return *cmd;
  return TurnTo(ctx.body(), self, ctx.ball().pos);
}

std::optional<Vector2D> ChainStrategy::MarkSpot(const DecisionContext& ctx, TeamPhase phase) {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const size_t unum = static_cast<size_t>(w.self.unum);
  const auto assign = [&] {
    TeamHomes homes{};
    const Vector2D ball = FormationBall(ctx);
    for (int u = 1; u <= 11; ++u) {
      homes[static_cast<size_t>(u)] = formation_.Home(u, w, ball, phase, sp);
    }
    return assigner_.Assign(w, homes, ChaserUnum(ctx), sp);
  };
  if (config_.shared_marking && team_ != nullptr) {
    const TeamCycle cycle = TeamCycle::Of(w);
    const TeamDecisions::MarkingPtr marking =
        team_->Marking(cycle, [&] { return TeamMarking::From(assign(), w, cycle, w.self.unum); });
    if (unum < marking->assigned.size() && marking->assigned[unum]) return marking->spot[unum];
    return std::nullopt;
  }
  const MarkAssignment marks = assign();
  if (marks.opponent[unum] >= 0 || marks.zone[unum]) return marks.spot[unum];
  return std::nullopt;
}

Vector2D ChainStrategy::FormationBall(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  if (config_.formation_reach_max_step <= 0) return w.ball.pos;
  if (!w.play_mode.IsPlayOn() && w.play_mode.mode != GameMode::kGoalKick) return w.ball.pos;
  const InterceptTable& it = ctx.intercept();
  const int step = std::min({it.self_cycles(), it.teammate_cycles(), it.opponent_cycles(),
                             config_.formation_reach_max_step});
  return ctx.models().ball().FuturePos(w.ball.pos, w.ball.vel, step);
}

BodyCmd ChainStrategy::Position(const DecisionContext& ctx, TeamPhase phase) {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const int unum = w.self.unum;
  const Vector2D formation_ball = FormationBall(ctx);
  const double back_line = formation_.BackLineX(formation_ball, phase);
  const Vector2D home = formation_.Home(unum, w, formation_ball, phase, sp);
  Vector2D target = home;
  double thr = config_.position_dist_thr;
  RunUrgency urgency = RunUrgency::kNormal;
  if (w.play_mode.IsPlayOn()) {
    if (phase == TeamPhase::kAttack) {
      const Role role = DynamicFormation::RoleOf(unum);
      if (role != Role::kCenterBack && role != Role::kSideBack) {
        const InterceptTable& it = ctx.intercept();
        const int fastest = it.fastest_teammate();
        Vector2D ball_at = w.ball.pos;
        if (fastest >= 0 && static_cast<size_t>(fastest) < it.teammates().size()) {
          ball_at = it.teammates()[static_cast<size_t>(fastest)].ball_pos;
        }
        if (auto spot = cutback_.Target(ctx, ball_at, fastest)) {
          search_stats_.intent = "support_cutback";
          target = *spot;
          urgency = RunUrgency::kCritical;
        } else {
          target = support_.SupportTarget(ctx, home, ball_at);
        }
      }
    } else if (phase == TeamPhase::kDefend) {
      // Marks everywhere in defence, or only while the ball is wide at our
      // by-line (the assigner's zone condition: cut-back and far-post
      // zones, then the opponents nearest our goal).
      const bool by_line = config_.mark_at_by_line && !assigner_.Zones(w.ball.pos).empty();
      const std::optional<Vector2D> spot =
          config_.mark_in_defence || by_line ? MarkSpot(ctx, phase) : std::nullopt;
      if (spot) {
        target = *spot;
        thr = 0.5;
        last_mark_spot_ = spot;
      } else if (const std::optional<Vector2D> guard =
                     channel_.Spot(w, unum, back_line, home, sp, ChaserUnum(ctx))) {
        search_stats_.intent = "mark_channel";
        target = *guard;
        thr = 0.5;
        last_mark_spot_ = guard;
      }
      if (w.ball.pos.x < 0.0) urgency = RunUrgency::kCritical;
    }
  } else if (config_.marking.channel_at_kick_ins && w.play_mode.mode == GameMode::kKickIn &&
             w.play_mode.side == ModeSide::kTheirs) {
    if (const std::optional<Vector2D> guard = channel_.Spot(w, unum, back_line, home, sp)) {
      search_stats_.intent = "mark_channel";
      target = DynamicFormation::OutsideCircle(*guard, w.ball.pos,
                                               formation_.options().set_play_clear_dist);
      thr = 0.5;
      urgency = RunUrgency::kCritical;
    }
  }
  if (w.self.pos.Dist(w.ball.pos) > config_.far_from_play_dist &&
      urgency != RunUrgency::kCritical) {
    urgency = RunUrgency::kRecover;
  }
  return GoTo(ctx, target, thr, urgency);
}

BodyCmd ChainStrategy::OnBall(const DecisionContext& ctx, const DecisionBudget& budget,
                              bool set_play, std::optional<KickReport>* kick,
                              std::vector<LookTarget>* look) {
  if (!set_play) {
    if (std::optional<LookFirstStep> step =
            look_first_.Step(ctx, ViewHalfAngle(view_.ChooseWidth(ctx)))) {
      search_stats_.intent = "on_ball_look";
      OnBallExecution ex = executor_.Hold(ctx, step->face);
      *kick = ex.kick;
      look->insert(look->end(), step->look.begin(), step->look.end());
      look_hold_ = true;
      return ex.body;
    }
  }
  OnBallRequest req;
  req.set_play = set_play;
  const auto soft =
      std::chrono::steady_clock::now() +
      std::chrono::microseconds(static_cast<int64_t>(config_.chain_budget_ms * 1000.0));
  req.deadline = std::min(budget.deadline, soft);
  const auto search_start = std::chrono::steady_clock::now();
  OnBallAction action = planner_ ? planner_->Plan(ctx, req) : rules_.Plan(ctx, req);
  search_stats_.nodes_expanded = action.nodes;
  search_stats_.depth_reached = action.depth;
  search_stats_.search_us = std::chrono::duration_cast<std::chrono::microseconds>(
                                std::chrono::steady_clock::now() - search_start)
                                .count();
  if (!set_play) search_stats_.intent = IntentName(action.kind);
  if (set_play &&
      (action.kind == OnBallAction::Kind::kDribble || action.kind == OnBallAction::Kind::kHold)) {
    // One kick only in set plays.
    action = rules_.Plan(ctx, req);
  }
  if (set_play) action.max_kicks = 1;
  last_action_ = action;
  OnBallExecution ex = executor_.Execute(ctx, action);
  *kick = ex.kick;
  if (action.receiver_unum > 0) {
    if (const PlayerState* r = ctx.Teammate(action.receiver_unum)) {
      look->push_back({r->pos, 3.0, r->pos_count});
    }
  }
  if (set_play && ex.kick) {
    set_play_kicked_ = true;
    set_play_kick_cycle_ = ctx.world().cycle;
  }
  if (ex.kick && ctx.world().self.goalie == false) ours_touched_last_ = true;
  return ex.body;
}

BodyCmd ChainStrategy::FieldPlayer(const DecisionContext& ctx, const DecisionBudget& budget,
                                   std::optional<KickReport>* kick, std::vector<LookTarget>* look) {
  const WorldState& w = ctx.world();
  const PlayMode& mode = w.play_mode;
  const TeamPhase phase = Phase(ctx);

  if (ctx.kickable() && mode.KickAllowed() && !mode.IsTheirSetPlay() && !CooldownActive(w)) {
    if (mode.IsPlayOn() || mode.mode == GameMode::kDropBall) {
      search_stats_.intent = "on_ball";
      return OnBall(ctx, budget, /*set_play=*/false, kick, look);
    }
    if (mode.IsOurSetPlay()) {
      if (set_play_.ReadyToKick(w, mode_elapsed_)) {
        search_stats_.intent = "set_play_kick";
        return OnBall(ctx, budget, /*set_play=*/true, kick, look);
      }
      search_stats_.intent = "set_play_wait";
      return TurnTo(ctx.body(), w.self, Vector2D(ctx.sp().pitch_length * 0.5, 0.0));
    }
  }

  if (mode.IsPlayOn() || mode.mode == GameMode::kDropBall) {
    if (auto cmd = executor_.ContinueDribble(ctx)) {
      search_stats_.intent = "dribble";
      return *cmd;
    }
    if (auto tackle = DecideTackle(ctx, config_.tackle)) {
      search_stats_.intent = "tackle";
      return *tackle;
    }
    if (!CooldownActive(w) && ShouldIntercept(ctx)) {
      if (const std::optional<Vector2D> path = press_.DribblerPathSpot(ctx)) {
        search_stats_.intent = "chase_path";
        return GoTo(ctx, *path, config_.block_dist_thr, RunUrgency::kCritical);
      }
      search_stats_.intent = "intercept";
      InterceptSkillOptions io;
      io.small_turn_dash_angle = config_.intercept_small_turn_dash_angle;
      io.max_power =
          stamina_.LimitDashPower(w.self, ctx.type(), ctx.sp(), 100.0, RunUrgency::kCritical);
      return InterceptCmd(ctx, io);
    }
    if (press_.Role(ctx) == PressRole::kBlock) {
      search_stats_.intent = "block";
      return GoTo(ctx, press_.BlockSpot(ctx), config_.block_dist_thr, RunUrgency::kCritical);
    }
    search_stats_.intent = "position";
    return Position(ctx, phase);
  }
  if (mode.IsOurSetPlay() && !CooldownActive(w) && set_play_.SelfIsTaker(w)) {
    search_stats_.intent = "set_play_go";
    GoToPointOptions go;
    go.dist_thr = std::max(0.3, ctx.type().kickable_area * 0.5);
    go.max_power = stamina_.LimitDashPower(w.self, ctx.type(), ctx.sp(), 100.0, RunUrgency::kNormal,
                                           ctx.HalfCyclesLeft());
    if (auto cmd = GoToPoint(ctx.body(), w.self, w.ball.pos, go)) return *cmd;
    return TurnTo(ctx.body(), w.self, w.ball.pos);
  }
  search_stats_.intent = "position";
  return Position(ctx, phase);
}

PlayerCommands ChainStrategy::Decide(const WorldState& world, const MatchParams& params,
                                     const DecisionBudget& budget, DecisionStats* stats) {
  PlayerCommands cmds;
  if (!models_ || !models_->SameMatch(params)) {
    models_ = std::make_unique<SkillModels>(params, config_.models);
  }
  UpdateMemory(world);
  last_mark_spot_.reset();
  if (stats != nullptr) *stats = DecisionStats{};
  search_stats_ = DecisionStats{};
  const ServerParam& sp = params.server;
  const SelfState& self = world.self;

  if (world.play_mode.mode == GameMode::kTimeOver) {
    cmds.body = TurnCmd{0.0};
    return cmds;
  }
  if (world.play_mode.AllowsMove()) {
    if (stats != nullptr) stats->intent = "move";
    const Vector2D spot = formation_.KickOffPosition(self.unum, OurKickOff(world, sp), sp);
    if (self.goalie) {
      cmds.body = MoveCmd{Vector2D(-sp.pitch_length * 0.5 + 2.5, 0.0)};
      if (self.localized &&
          self.pos.Dist(std::get<MoveCmd>(cmds.body).pos) <= config_.move_tolerance) {
        cmds.body = TurnCmd{0.0};
      }
    } else if (!self.localized || self.pos.Dist(spot) > config_.move_tolerance) {
      cmds.body = MoveCmd{spot};
    } else {
      cmds.body = TurnTo(models_->body(self.type_id), self, world.ball.pos);
    }
    if (self.localized) {
      DecisionContext ctx(world, *models_);
      view_.Apply(ctx, {}, &cmds);
    }
    return cmds;
  }
  if (!self.localized) {
    cmds.body = TurnCmd{kScanMoment};
    if (stats != nullptr) stats->intent = "localize";
    return cmds;
  }

  if (world.ball.pos_count >= config_.ball_search_after) {
    // The ball is lost: sweep with the body, neck straight (see
    // StrategyConfig::ball_search_after).
    const double speed = self.vel.Length();
    const double inertia = params.Type(self.type_id).inertia_moment;
    cmds.body = TurnCmd{std::clamp(config_.ball_search_turn * (1.0 + inertia * speed),
                                   sp.min_moment, sp.max_moment)};
    cmds.turn_neck = std::clamp(-self.neck, sp.min_neck_moment, sp.max_neck_moment);
    if (stats != nullptr) stats->intent = "ball_search";
    return cmds;
  }

  DecisionContext ctx(world, *models_);
  std::optional<KickReport> kick;
  std::vector<LookTarget> look;
  look_hold_ = false;
  if (self.goalie) {
    search_stats_.intent = "goalie";
    cmds.body = goalie_.Decide(ctx, mode_elapsed_, ours_touched_last_,
                               planner_ ? *planner_ : rules_, executor_, stamina_, &kick);
  } else {
    cmds.body = FieldPlayer(ctx, budget, &kick, &look);
  }
  if (std::holds_alternative<std::monostate>(cmds.body)) cmds.body = TurnCmd{0.0};
  if (kick) ours_touched_last_ = ours_touched_last_ || !self.goalie;

  // A look's hold keeps the ball at the feet: the neck is free for the look.
  view_.Apply(ctx, look, &cmds,
              look_hold_ && kick ? std::optional<Vector2D>(kick->ball_vel_after) : std::nullopt);
  cmds.say = DecideSay(ctx, kick, config_.say);
  // attentionto persists in the server: sent only when the choice changes.
  if (const std::optional<int> attend = DecideAttention(ctx, config_.say);
      attend && *attend != attention_unum_) {
    cmds.attention_to = *attend > 0 ? AttentionCmd{false, true, *attend} : AttentionCmd{};
    attention_unum_ = *attend;
  }
  cmds.change_focus = DecideFocus(ctx, cmds, view_.ChooseWidth(ctx), config_.focus);
  // Only this decision's search (last_action_ may be from an earlier one).
  search_stats_.self_cycles = ctx.intercept().self_cycles();
  search_stats_.teammate_cycles = ctx.intercept().teammate_cycles();
  search_stats_.opponent_cycles = ctx.intercept().opponent_cycles();
  if (stats != nullptr) *stats = search_stats_;
  return cmds;
}

}  // namespace ss2d
