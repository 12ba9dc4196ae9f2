#include "service/behavior/baseline_strategy.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ss2d {
namespace {

bool InOurPenaltyArea(const Vector2D& p, const ServerParam& sp) {
  const double half_l = sp.pitch_length * 0.5;
  return p.x <= -half_l + sp.penalty_area_length && std::fabs(p.y) <= sp.penalty_area_width * 0.5;
}

Vector2D BallAt(const BallState& ball, int t, const ServerParam& sp) {
  const double decay_t = std::pow(sp.ball_decay, t);
  return ball.pos + ball.vel * ((1.0 - decay_t) / (1.0 - sp.ball_decay));
}

BodyCmd StandStill() { return TurnCmd{0.0}; }

}  // namespace

BaselineStrategy::BaselineStrategy(BaselineOptions options)
    : options_(options), formation_(options.formation) {}

PlayerCommands BaselineStrategy::Decide(const WorldState& world, const MatchParams& params,
                                        const DecisionBudget& /*budget*/, DecisionStats* stats) {
  PlayerCommands cmds;
  cmds.body = DecideBody(world, params);
  if (std::holds_alternative<std::monostate>(cmds.body)) cmds.body = StandStill();

  if (world.self.localized) {
    // Look at the ball, accounting for the body turn of this cycle.
    double body_turn = 0.0;
    if (const TurnCmd* turn = std::get_if<TurnCmd>(&cmds.body)) {
      const PlayerType& type = params.Type(world.self.type_id);
      body_turn = turn->moment / (1.0 + type.inertia_moment * world.self.vel.Length());
    }
    cmds.turn_neck = NeckToPoint(world.self, params.server, world.ball.pos, body_turn);
  }
  if (stats != nullptr) {
    stats->nodes_expanded = 0;
    stats->depth_reached = 0;
  }
  return cmds;
}

bool BaselineStrategy::OurKickOff(const WorldState& w, const ServerParam& sp) const {
  if (w.play_mode.mode == GameMode::kGoal) return w.play_mode.side == ModeSide::kTheirs;
  // Before kick-off: the left team kicks off the first half, the right team
  // the second, alternating after that.
  const int half = sp.half_time_cycles > 0 ? w.cycle / sp.half_time_cycles : 0;
  const bool left_kicks = half % 2 == 0;
  return left_kicks == (w.our_side != Side::kRight);
}

bool BaselineStrategy::CooldownActive(const WorldState& w) {
  if (last_set_play_kick_cycle_ < 0) return false;
  const bool same_play = w.play_mode.IsPlayOn() || w.play_mode == set_play_mode_;
  const bool expired = w.cycle - last_set_play_kick_cycle_ > options_.set_play_cooldown_cycles ||
                       w.cycle < last_set_play_kick_cycle_;
  bool touched = false;
  for (const auto* group : {&w.teammates, &w.opponents}) {
    for (const PlayerState& p : *group) touched = touched || p.kicking || p.tackling;
  }
  if (!same_play || expired || (w.play_mode.IsPlayOn() && touched)) {
    // Another player touched the ball or play restarted: the set play is over.
    last_set_play_kick_cycle_ = -1;
    return false;
  }
  return true;
}

BodyCmd BaselineStrategy::DecideBody(const WorldState& w, const MatchParams& mp) {
  const ServerParam& sp = mp.server;
  const SelfState& self = w.self;
  const PlayMode& mode = w.play_mode;

  if (mode.mode == GameMode::kTimeOver) return StandStill();
  if (mode.AllowsMove()) {
    const Vector2D spot = formation_.KickOff(self.unum, OurKickOff(w, sp), sp);
    if (!self.localized || self.pos.Dist(spot) > options_.move_tolerance) return MoveCmd{spot};
    return TurnBodyTo(self, mp.Type(self.type_id), sp, w.ball.pos);
  }
  if (!self.localized) return StandStill();
  if (self.goalie) return GoalieBody(w, mp);

  const PlayerType& type = mp.Type(self.type_id);
  const bool kickable = self.pos.Dist(w.ball.pos) <= type.kickable_area;
  const bool cooldown = CooldownActive(w);
  if (kickable && mode.KickAllowed() && !mode.IsTheirSetPlay() && !cooldown) {
    return KickBody(w, mp);
  }

  if (mode.IsPlayOn() || mode.mode == GameMode::kDropBall) {
    if (!cooldown && SelfIsFastest(w, mp, /*with_goalie=*/false)) return ChaseBall(w, mp);
    return GoHome(w, mp);
  }
  if (mode.IsOurSetPlay() && !cooldown && SelfIsNearest(w, /*with_goalie=*/false)) {
    return ChaseBall(w, mp);
  }
  return GoHome(w, mp);
}

BodyCmd BaselineStrategy::KickBody(const WorldState& w, const MatchParams& mp) {
  const ServerParam& sp = mp.server;
  const SelfState& self = w.self;
  const PlayerType& type = mp.Type(self.type_id);
  const double half_l = sp.pitch_length * 0.5;
  const Vector2D goal(half_l, 0.0);

  std::optional<KickCmd> kick;
  if (!w.play_mode.IsPlayOn()) {
    // Set play: pass to the most advanced teammate in range.
    const PlayerState* best = nullptr;
    for (const PlayerState& p : w.teammates) {
      const double d = p.pos.Dist(w.ball.pos);
      if (p.goalie || d < options_.pass_min_dist || d > options_.pass_max_dist) continue;
      if (best == nullptr || p.pos.x > best->pos.x) best = &p;
    }
    if (best != nullptr) {
      const double speed = PassSpeed(best->pos.Dist(w.ball.pos), options_.pass_end_speed, sp);
      kick = KickTo(self, type, sp, w.ball, best->pos, speed);
    } else {
      kick = KickTo(self, type, sp, w.ball, goal, sp.ball_speed_max);
    }
    if (kick) {
      last_set_play_kick_cycle_ = w.cycle;
      set_play_mode_ = w.play_mode;
    }
  } else if (self.pos.Dist(goal) < options_.shoot_dist) {
    // Shoot at the post farther from their goalie.
    double goalie_y = 0.0;
    for (const PlayerState& p : w.opponents) {
      if (p.goalie) goalie_y = p.pos.y;
    }
    const double post_y = sp.goal_width * 0.5 - options_.shoot_post_inset;
    const Vector2D target(half_l, goalie_y > 0.0 ? -post_y : post_y);
    kick = KickTo(self, type, sp, w.ball, target, sp.ball_speed_max);
  } else {
    const Vector2D target = self.pos + (goal - self.pos).WithLength(options_.advance_ahead);
    kick = KickTo(self, type, sp, w.ball, target, options_.advance_speed);
  }
  if (kick) return *kick;
  return TurnBodyTo(self, type, sp, w.ball.pos);
}

int BaselineStrategy::InterceptCycles(const Vector2D& pos, double body, bool body_known,
                                      const PlayerType& type, const WorldState& w,
                                      const ServerParam& sp) const {
  for (int t = 0; t <= options_.intercept_max_cycles; ++t) {
    const Vector2D ball = BallAt(w.ball, t, sp);
    const Vector2D rel = ball - pos;
    const double dist = rel.Length() - type.kickable_area;
    int move_cycles = t;
    if (body_known && dist > 0.0 &&
        std::fabs(AngleDiff(rel.Angle(), body)) > options_.intercept_turn_angle) {
      move_cycles -= options_.intercept_turn_cycles;
    }
    if (dist <= type.real_speed_max * std::max(0, move_cycles)) return t;
  }
  return options_.intercept_max_cycles + 1;
}

bool BaselineStrategy::SelfIsFastest(const WorldState& w, const MatchParams& mp,
                                     bool with_goalie) const {
  const ServerParam& sp = mp.server;
  const int mine = InterceptCycles(w.self.pos, w.self.body, true, mp.Type(w.self.type_id), w, sp);
  for (const PlayerState& p : w.teammates) {
    if (p.goalie && !with_goalie) continue;
    if (p.charged || p.tackling) continue;
    const int theirs = InterceptCycles(p.pos, p.body, p.body_count == 0, mp.Type(p.type_id), w, sp);
    if (theirs < mine || (theirs == mine && p.unum < w.self.unum)) return false;
  }
  return true;
}

bool BaselineStrategy::SelfIsNearest(const WorldState& w, bool with_goalie) const {
  const double mine = w.self.pos.Dist(w.ball.pos);
  for (const PlayerState& p : w.teammates) {
    if (p.goalie && !with_goalie) continue;
    const double d = p.pos.Dist(w.ball.pos);
    if (d < mine || (d == mine && p.unum < w.self.unum)) return false;
  }
  return true;
}

BodyCmd BaselineStrategy::ChaseBall(const WorldState& w, const MatchParams& mp) {
  const ServerParam& sp = mp.server;
  const PlayerType& type = mp.Type(w.self.type_id);
  const int t = InterceptCycles(w.self.pos, w.self.body, true, type, w, sp);
  const Vector2D target = BallAt(w.ball, std::min(t, options_.intercept_max_cycles), sp);
  if (auto cmd = GoToPoint(w.self, type, sp, target, options_.chase)) return *cmd;
  // At the intercept point but the ball is not yet kickable: face it.
  return TurnBodyTo(w.self, type, sp, w.ball.pos);
}

BodyCmd BaselineStrategy::GoHome(const WorldState& w, const MatchParams& mp) {
  const ServerParam& sp = mp.server;
  const PlayerType& type = mp.Type(w.self.type_id);
  Vector2D home = formation_.Home(w.self.unum, w.ball.pos, w.offside_line_x, sp);
  if (w.play_mode.IsTheirSetPlay() && home.Dist(w.ball.pos) < options_.set_play_clear_dist) {
    const Vector2D away = home - w.ball.pos;
    home =
        w.ball.pos +
        (away.Length() > 0.0 ? away : Vector2D(-1.0, 0.0)).WithLength(options_.set_play_clear_dist);
  }
  if (auto cmd = GoToPoint(w.self, type, sp, home, options_.position)) return *cmd;
  return TurnBodyTo(w.self, type, sp, w.ball.pos);
}

BodyCmd BaselineStrategy::GoalieBody(const WorldState& w, const MatchParams& mp) {
  const ServerParam& sp = mp.server;
  const SelfState& self = w.self;
  const PlayerType& type = mp.Type(self.type_id);
  const PlayMode& mode = w.play_mode;
  const Vector2D rel = w.ball.pos - self.pos;
  const double dist = rel.Length();
  const bool ball_in_area = InOurPenaltyArea(w.ball.pos, sp);

  // Catch.
  const double delta = sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  const double l_min = sp.catchable_area_l - delta;
  const double catch_dist = l_min + 2.0 * delta * (1.0 - options_.min_catch_probability);
  if (mode.CatchAllowed() && ball_in_area && dist <= catch_dist &&
      w.cycle - last_catch_cycle_ >= sp.catch_ban_cycle) {
    const double dir = AngleDiff(rel.Angle(), self.body);
    if (dir >= sp.min_catch_angle && dir <= sp.max_catch_angle) {
      last_catch_cycle_ = w.cycle;
      return CatchCmd{dir};
    }
  }

  // Holding the ball (or able to kick it where kicks count): clear it long.
  const bool kickable = dist <= type.kickable_area;
  if (kickable && mode.KickAllowed() && !mode.IsTheirSetPlay()) {
    const double side = w.ball.pos.y >= 0.0 ? 1.0 : -1.0;
    const Vector2D target(options_.goalie_clear_x, side * options_.goalie_clear_y);
    if (auto kick = KickTo(self, type, sp, w.ball, target, sp.ball_speed_max)) return *kick;
  }

  // Our restart near the goal (goal kick, our catch): fetch the ball.
  if (mode.IsOurSetPlay() && ball_in_area && SelfIsNearest(w, /*with_goalie=*/true)) {
    return ChaseBall(w, mp);
  }
  // A loose ball in the penalty area that the goalie reaches first.
  if (mode.IsPlayOn() && ball_in_area && SelfIsFastest(w, mp, /*with_goalie=*/true)) {
    return ChaseBall(w, mp);
  }

  // Guard: on the line from the goal centre to the ball.
  const double half_l = sp.pitch_length * 0.5;
  const Vector2D goal(-half_l, 0.0);
  const Vector2D to_ball = w.ball.pos - goal;
  Vector2D guard = goal + (to_ball.Length() > 0.0 ? to_ball : Vector2D(1.0, 0.0))
                              .WithLength(options_.goalie_guard_dist);
  guard.x = std::max(guard.x, -half_l + 0.5);
  GoToOptions go = options_.position;
  go.dist_thr = 0.5;
  go.dash_power = options_.chase.dash_power;
  if (auto cmd = GoToPoint(self, type, sp, guard, go)) return *cmd;
  return TurnBodyTo(self, type, sp, w.ball.pos);
}

std::unique_ptr<Strategy> MakeBaselineStrategy() { return std::make_unique<BaselineStrategy>(); }

}  // namespace ss2d
