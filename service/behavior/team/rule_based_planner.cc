#include "service/behavior/team/rule_based_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "service/params/pitch_geometry.h"

namespace ss2d {
namespace {

constexpr int kNever = InterceptResult::kNever;
// Speed the multi-kick planner reliably reaches along any direction
// (KickPlanner tests: 2-3 kicks reach ball_speed_max minus noise).
constexpr double kMultiKickSpeedShare = 0.95;
// Dribble direction offsets from the goal direction (degrees).
// The first kForwardDribbles are forward; the rest are escapes
// (RuleBasedPlannerOptions::escape_dribble_min_x).
constexpr std::array<double, 12> kDribbleOffsets = {0.0,  -25.0,  25.0,  -50.0,  50.0,  -80.0,
                                                    80.0, -110.0, 110.0, -145.0, 145.0, 180.0};
constexpr size_t kForwardDribbles = 7;
// A dribble needs no turn when its direction is this close to the body.
constexpr double kDribbleNoTurnAngle = 12.0;

// Name and trace intent of each OnBallAction::Kind, in enum order.
struct KindNames {
  const char* name;
  const char* intent;
};
constexpr std::array<KindNames, 5> kKindNames = {{{"shoot", "on_ball_shoot"},
                                                  {"pass", "on_ball_pass"},
                                                  {"dribble", "on_ball_dribble"},
                                                  {"hold", "on_ball_hold"},
                                                  {"clear", "on_ball_clear"}}};

const KindNames* NamesOf(OnBallAction::Kind kind) {
  const size_t i = static_cast<size_t>(kind);
  return i < kKindNames.size() ? &kKindNames[i] : nullptr;
}

}  // namespace

const char* ToString(OnBallAction::Kind kind) {
  const KindNames* n = NamesOf(kind);
  return n != nullptr ? n->name : "?";
}

const char* IntentName(OnBallAction::Kind kind) {
  const KindNames* n = NamesOf(kind);
  return n != nullptr ? n->intent : "on_ball";
}

double RuleBasedOnBallPlanner::FieldValue(const Vector2D& p, const ServerParam& sp) const {
  // agent2d's sample field evaluator: x + max(0, 40 - distance to goal).
  const Vector2D goal(sp.pitch_length * 0.5, 0.0);
  double value = p.x + std::max(0.0, 40.0 - p.Dist(goal));
  if (options_.goal_angle_weight > 0.0 && p.x < goal.x) {
    value += options_.goal_angle_weight * TheirGoalMouthAngle(sp, p);
  }
  return value;
}

double RuleBasedOnBallPlanner::MaxSpeed(const DecisionContext& ctx, double dir,
                                        int max_kicks) const {
  const WorldState& w = ctx.world();
  const KickModel& km = ctx.models().kick(w.self.type_id);
  const KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
  const OneKickResult one = km.BestOneKick(g, dir);
  const double one_speed = one.possible ? one.speed : 0.0;
  if (max_kicks <= 1) return one_speed;
  return std::max(one_speed, ctx.sp().ball_speed_max * kMultiKickSpeedShare);
}

int RuleBasedOnBallPlanner::OpponentReach(const DecisionContext& ctx, const Vector2D& vel) const {
  return OpponentReachFrom(ctx, ctx.world().ball.pos, vel);
}

int RuleBasedOnBallPlanner::OpponentReachFrom(const DecisionContext& ctx, const Vector2D& from,
                                              const Vector2D& vel, int goalie_head_start) const {
  const WorldState& w = ctx.world();
  const BallKinematics ball{from, vel};
  const double factor = from.x >= options_.attack_staleness_min_x
                            ? options_.attack_staleness_factor
                            : options_.opponent_staleness_factor;
  int best = kNever;
  for (const PlayerState& o : w.opponents) {
    InterceptPlayer ip = ctx.AsInterceptPlayer(o);
    const InterceptResult r = ctx.models().intercept().Estimate(ip, ball);
    if (!r.reachable()) continue;
    const int stale =
        static_cast<int>(factor * std::min(o.pos_count, 10)) + (o.goalie ? goalie_head_start : 0);
    best = std::min(best, std::max(0, r.cycles - stale));
  }
  return best;
}

Vector2D RuleBasedOnBallPlanner::ShootPoint(const ServerParam& sp, int i) const {
  const double half = sp.goal_width * 0.5 - options_.shoot_post_inset;
  const double y =
      options_.shoot_points == 1 ? 0.0 : -half + 2.0 * half * i / (options_.shoot_points - 1);
  return {sp.pitch_length * 0.5, y};
}

bool RuleBasedOnBallPlanner::OpenShotFrom(const DecisionContext& ctx, const Vector2D& from,
                                          int head_start) const {
  const ServerParam& sp = ctx.sp();
  const Vector2D goal(sp.pitch_length * 0.5, 0.0);
  if (from.Dist(goal) > options_.shoot_max_dist) return false;
  // The receiver's shot: two kicks (one to set the ball, one at the fastest
  // speed the multi-kick planner reaches), so one cycle of delay.
  const double speed = sp.ball_speed_max * kMultiKickSpeedShare;
  for (int i = 0; i < options_.shoot_points; ++i) {
    const Vector2D target = ShootPoint(sp, i);
    const std::optional<int> travel = ctx.models().ball().CyclesToTravel(target.Dist(from), speed);
    if (!travel) continue;
    const int opp = OpponentReachFrom(ctx, from, Vector2D::Polar(speed, (target - from).Angle()));
    const int margin = (opp == kNever ? 100 : opp - head_start - 1) - *travel;
    if (margin >= options_.shot_margin) return true;
  }
  return false;
}

int RuleBasedOnBallPlanner::TeammateReach(const DecisionContext& ctx, const Vector2D& vel) const {
  const WorldState& w = ctx.world();
  const BallKinematics ball{w.ball.pos, vel};
  int best = kNever;
  for (const PlayerState& t : w.teammates) {
    if (t.unum <= 0 || t.pos_count > options_.max_receiver_pos_count) continue;
    InterceptPlayer ip = ctx.AsInterceptPlayer(t);
    const InterceptResult r = ctx.models().intercept().Estimate(ip, ball);
    if (r.reachable()) best = std::min(best, r.cycles);
  }
  return best;
}

std::optional<OnBallAction> RuleBasedOnBallPlanner::BestShot(const DecisionContext& ctx,
                                                             int max_kicks) const {
  return BestShotAtMargin(ctx, max_kicks, options_.shot_margin, options_.shoot_max_dist);
}

std::optional<OnBallAction> RuleBasedOnBallPlanner::BestShotAtMargin(const DecisionContext& ctx,
                                                                     int max_kicks, int need_margin,
                                                                     double max_dist) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const Vector2D goal(sp.pitch_length * 0.5, 0.0);
  if (w.ball.pos.Dist(goal) > max_dist) return std::nullopt;
  const KickModel& km = ctx.models().kick(w.self.type_id);
  const KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
  std::optional<OnBallAction> best;
  int best_margin = std::numeric_limits<int>::min();
  for (int i = 0; i < options_.shoot_points; ++i) {
    const Vector2D target = ShootPoint(sp, i);
    const double dir = (target - w.ball.pos).Angle();
    const double speed = MaxSpeed(ctx, dir, max_kicks);
    if (speed < 1.0) continue;
    const double dist = target.Dist(w.ball.pos);
    const std::optional<int> travel = ctx.models().ball().CyclesToTravel(dist, speed);
    if (!travel) continue;
    const OneKickResult one = km.BestOneKick(g, dir);
    const int delay = (one.possible && one.speed >= speed - 1e-6) ? 0 : 1;
    const int opp = OpponentReach(ctx, Vector2D::Polar(speed, dir));
    const int margin = (opp == kNever ? 100 : opp - delay) - *travel;
    if (margin < need_margin) continue;
    // Prefer the larger margin, then the point nearer the middle.
    if (margin > best_margin ||
        (margin == best_margin && best && std::fabs(target.y) < std::fabs(best->target.y))) {
      best_margin = margin;
      OnBallAction a;
      a.kind = OnBallAction::Kind::kShoot;
      a.target = target;
      a.first_speed = speed;
      a.max_kicks = max_kicks;
      a.value = 1000.0 + margin;
      best = a;
    }
  }
  return best;
}

std::optional<OnBallAction> RuleBasedOnBallPlanner::BestPass(const DecisionContext& ctx,
                                                             int max_kicks) const {
  const WorldState& w = ctx.world();
  int need_margin = w.from_fullstate ? options_.pass_margin : options_.perception_pass_margin;
  if (w.ball.pos.x >= options_.attack_pass_min_x) {
    need_margin = std::min(need_margin, options_.attack_pass_margin);
  }
  if (w.ball.pos.x <= options_.defence_pass_max_x) {
    need_margin = std::max(need_margin, options_.defence_pass_margin);
  }
  return BestPassAtMargin(ctx, max_kicks, need_margin);
}

std::optional<OnBallAction> RuleBasedOnBallPlanner::BestPassAtMargin(const DecisionContext& ctx,
                                                                     int max_kicks,
                                                                     int need_margin) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const KickModel& km = ctx.models().kick(w.self.type_id);
  const KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
  const double half_l = sp.pitch_length * 0.5 - 1.0;
  const double half_w = sp.pitch_width * 0.5 - 1.0;
  std::optional<OnBallAction> best;
  // No wing_pass_bonus from this holder: his own lane is open (he runs,
  // wing_dribble_bonus), or he is wide himself (wing_pass_max_holder_abs_y).
  const bool no_wing_bonus = (options_.wing_dribble_bonus > 0.0 && OpenWingLane(ctx, w.ball.pos)) ||
                             std::fabs(w.ball.pos.y) >= options_.wing_pass_max_holder_abs_y;
  // One buffer for every receiver's points (no allocation per receiver).
  std::vector<Vector2D> points;
  for (const PlayerState& t : w.teammates) {
    if (t.unum <= 0 || t.pos_count > options_.max_receiver_pos_count) continue;
    if (t.goalie && t.pos.x < -sp.pitch_length * 0.5 + sp.penalty_area_length + 5.0) continue;
    if (t.pos.x > w.offside_line_x && t.pos.x > w.ball.pos.x) continue;  // offside
    const double d0 = t.pos.Dist(w.ball.pos);
    if (d0 < options_.pass_min_dist || d0 > options_.pass_max_dist) continue;
    const InterceptPlayer receiver = ctx.AsInterceptPlayer(t);
    const Vector2D to_goal = (Vector2D(sp.pitch_length * 0.5, 0.0) - t.pos).WithLength(1.0);
    const size_t onside_points = 4;
    points.assign({t.pos + t.vel, t.pos + to_goal * options_.lead_dist,
                   t.pos + Vector2D(options_.lead_dist, 0.0),
                   t.pos + Vector2D(0.0, t.pos.y > 0 ? -options_.lead_dist : options_.lead_dist)});
    if (options_.through_pass_max_move > 0.0 && options_.through_pass_move_step > 0.0 &&
        options_.through_pass_angles > 0 &&
        t.pos.x <= w.offside_line_x - options_.through_pass_onside_margin) {
      const double goal_dir = to_goal.Angle();
      for (double move = options_.through_pass_move_step;
           move <= options_.through_pass_max_move + 1e-9; move += options_.through_pass_move_step) {
        for (int k = 0; k < options_.through_pass_angles; ++k) {
          const double ang =
              options_.through_pass_angles == 1
                  ? 0.0
                  : -options_.through_pass_half_angle + 2.0 * options_.through_pass_half_angle * k /
                                                            (options_.through_pass_angles - 1);
          points.push_back(t.pos + Vector2D::Polar(move, goal_dir + ang));
        }
      }
    }
    for (size_t pi = 0; pi < points.size(); ++pi) {
      const Vector2D& p = points[pi];
      if (std::fabs(p.x) > half_l || std::fabs(p.y) > half_w) continue;
      if (pi < onside_points && p.x > w.offside_line_x + 0.5 && p.x > w.ball.pos.x) continue;
      const double dist = p.Dist(w.ball.pos);
      const double dir = (p - w.ball.pos).Angle();
      const double max_speed = MaxSpeed(ctx, dir, max_kicks);
      const OneKickResult one = km.BestOneKick(g, dir);
      const std::array<double, 2> end_speeds = {options_.pass_end_speed,
                                                options_.pass_fast_end_speed};
      double tried_speed = -1.0;
      for (const double end_speed : end_speeds) {
        if (end_speed <= 0.0) continue;
        const double want = end_speed + dist * (1.0 - sp.ball_decay);
        const double speed = std::min(want, max_speed);
        // Both capped at the fastest kick: the same ball, already scored.
        if (speed < 0.6 || std::fabs(speed - tried_speed) < 1e-9) continue;
        tried_speed = speed;
        const Vector2D vel = Vector2D::Polar(speed, dir);
        const InterceptResult tr = ctx.models().intercept().Estimate(receiver, {w.ball.pos, vel});
        if (!tr.reachable()) continue;
        const int delay = (one.possible && one.speed >= speed - 1e-6) ? 0 : 1;
        const int opp = OpponentReachFrom(ctx, w.ball.pos, vel, options_.goalie_pass_margin);
        const int margin = (opp == kNever ? 100 : opp - delay) - tr.cycles;
        if (margin < need_margin) continue;
        double value = FieldValue(tr.ball_pos, sp) + 0.3 * std::min(margin, 5);
        if (options_.pass_shot_bonus > 0.0 &&
            OpenShotFrom(ctx, tr.ball_pos,
                         static_cast<int>(options_.pass_shot_lead_share * tr.cycles) + 1)) {
          value += options_.pass_shot_bonus;
        }
        if (options_.wing_pass_bonus > 0.0 && !no_wing_bonus && OpenWingLane(ctx, tr.ball_pos)) {
          value += options_.wing_pass_bonus;
        }
        if (!best || value > best->value) {
          OnBallAction a;
          a.kind = OnBallAction::Kind::kPass;
          a.target = tr.ball_pos;
          a.first_speed = speed;
          a.max_kicks = max_kicks;
          a.receiver_unum = t.unum;
          a.value = value;
          best = a;
        }
      }
    }
  }
  return best;
}

bool RuleBasedOnBallPlanner::OpenWingLane(const DecisionContext& ctx, const Vector2D& p) const {
  if (std::fabs(p.y) < options_.wing_min_abs_y || p.x < options_.wing_min_x ||
      p.x > options_.wing_max_x) {
    return false;
  }
  constexpr double kBehind = 2.0;
  for (const PlayerState& o : ctx.world().opponents) {
    if (o.pos.x >= p.x - kBehind && o.pos.x <= p.x + options_.wing_lane_length &&
        std::fabs(o.pos.y - p.y) < options_.wing_lane_half_width) {
      return false;
    }
  }
  return true;
}

std::optional<OnBallAction> RuleBasedOnBallPlanner::BestDribble(const DecisionContext& ctx) const {
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const PlayerModel& model = ctx.body();
  const PlayerType& type = ctx.type();
  const KickModel& km = ctx.models().kick(w.self.type_id);
  const KickGeometry g{w.self.pos, w.self.body, w.ball.pos, w.ball.vel};
  const double goal_dir = (Vector2D(sp.pitch_length * 0.5, 0.0) - w.self.pos).Angle();
  const double trap_r =
      type.player_size + sp.ball_size + options_.dribble_trap_factor * type.kickable_margin;
  const double half_l = sp.pitch_length * 0.5 - 1.0;
  const double half_w = sp.pitch_width * 0.5 - 1.0;
  std::optional<OnBallAction> best;
  // Escapes replace the clear: only when pressed (see Plan).
  size_t directions = kForwardDribbles;
  if (w.ball.pos.x >= options_.escape_dribble_min_x) {
    const PlayerState* presser = ctx.NearestOpponent(w.ball.pos);
    if (presser != nullptr && presser->pos.Dist(w.ball.pos) <= options_.hold_safe_dist) {
      directions = kDribbleOffsets.size();
    }
  }
  const int margin = w.ball.pos.x >= options_.attack_dribble_min_x
                         ? std::min(options_.dribble_margin, options_.attack_dribble_margin)
                         : options_.dribble_margin;
  for (size_t oi = 0; oi < directions; ++oi) {
    // Escapes only when no forward dribble is safe.
    if (oi == kForwardDribbles && best) break;
    const double off = kDribbleOffsets[oi];
    const double dash_dir = NormalizeAngle(goal_dir + off);
    const double diff = AngleDiff(dash_dir, w.self.body);
    int turns = 0;
    if (std::fabs(diff) > kDribbleNoTurnAngle) {
      // One turn after the kick, at the drift speed of that cycle.
      const double speed_then = w.self.vel.Length() * type.player_decay;
      if (model.MaxTurn(speed_then) < std::fabs(diff) - kDribbleNoTurnAngle) continue;
      turns = 1;
    }
    for (int n = options_.dribble_max_dash; n >= options_.dribble_min_dash; --n) {
      const double power = stamina_.PlannedRunPower(w.self, type, sp, n);
      BodyKinematics b = ctx.SelfBody();
      b = model.Step(b);  // the kick cycle
      if (turns > 0)
        b = model.StepTurn(b, model.MomentForTurn(AngleDiff(dash_dir, b.body), b.vel.Length()));
      const double dir_rel = model.NormalizeDashDir(AngleDiff(dash_dir, b.body));
      for (int i = 0; i < n; ++i) b = model.StepDash(b, power, dir_rel, w.self.effort);
      const Vector2D trap = b.pos + Vector2D::Polar(trap_r, dash_dir);
      if (std::fabs(trap.x) > half_l || std::fabs(trap.y) > half_w) continue;
      const int total = 1 + turns + n;
      const double dist = trap.Dist(w.ball.pos);
      const double speed = ctx.models().ball().FirstSpeedForDistance(dist, total);
      const Vector2D vel = Vector2D::Polar(speed, (trap - w.ball.pos).Angle());
      if (!km.KickForVelocity(g, vel)) continue;
      // The kicked ball must not run into the player next cycle.
      const Vector2D self_next = w.self.pos + w.self.vel;
      if ((w.ball.pos + vel).Dist(self_next) < type.player_size + sp.ball_size + 0.05) continue;
      const int opp = OpponentReach(ctx, vel);
      if (opp != kNever && opp <= total + margin) continue;
      OnBallAction a;
      a.kind = OnBallAction::Kind::kDribble;
      a.target = trap;
      a.first_speed = speed;
      a.max_kicks = 1;
      a.dash_dir = dash_dir;
      a.turns = turns;
      a.dashes = n;
      a.dash_power = power;
      a.value = FieldValue(trap, sp);
      if (options_.wing_dribble_bonus > 0.0 && OpenWingLane(ctx, trap)) {
        a.value += options_.wing_dribble_bonus;
      }
      if (!best || a.value > best->value) best = a;
      break;  // the longest safe dribble of this direction
    }
  }
  return best;
}

OnBallAction RuleBasedOnBallPlanner::Clear(const DecisionContext& ctx, int max_kicks) const {
  const WorldState& w = ctx.world();
  OnBallAction best;
  best.kind = OnBallAction::Kind::kClear;
  double best_score = -std::numeric_limits<double>::max();
  const double step = std::max(options_.clear_angle_step, 1.0);
  for (double off = -options_.clear_half_angle; off <= options_.clear_half_angle + 1e-9;
       off += step) {
    const double max_speed = MaxSpeed(ctx, off, max_kicks);
    if (max_speed <= 0.0) continue;
    const std::array<double, 2> speeds = {max_speed, max_speed * options_.clear_slow_share};
    for (const double speed : speeds) {
      if (speed <= 0.0) continue;
      const Vector2D vel = Vector2D::Polar(speed, off);
      int opp = OpponentReach(ctx, vel);
      const Vector2D land = ctx.models().ball().FuturePos(w.ball.pos, vel, 30);
      // Out over the touch line is fine only when nothing else is.
      bool out = std::fabs(land.y) > ctx.sp().pitch_width * 0.5;
      if (options_.clear_out_cycles > 0) {
        out = out || land.x > ctx.sp().pitch_length * 0.5;
        if (out) opp = std::min(opp, options_.clear_out_cycles);
      }
      double score = std::min(opp, 30) + 5.0 * std::cos(DegToRad(off)) - (out ? 5.0 : 0.0);
      if (options_.clear_teammate_first_bonus > 0.0 && !out && TeammateReach(ctx, vel) < opp) {
        score += options_.clear_teammate_first_bonus;
      }
      if (score > best_score) {
        best_score = score;
        best.target = land;
        best.first_speed = speed;
        best.max_kicks = max_kicks;
        best.value = score;
      }
    }
  }
  if (best_score == -std::numeric_limits<double>::max()) {
    best.target = w.ball.pos + Vector2D(20.0, 0.0);
    best.first_speed = ctx.sp().ball_speed_max;
  }
  return best;
}

int RuleBasedOnBallPlanner::KicksAllowed(const DecisionContext& ctx,
                                         const OnBallRequest& request) const {
  if (request.set_play) return 1;
  if (options_.one_kick_pressure_cycles <= 0 && options_.two_kick_pressure_cycles <= 0) return 3;
  const int reach = OpponentReach(ctx, ctx.ball().vel);
  if (reach <= options_.one_kick_pressure_cycles) return 1;
  if (reach <= options_.two_kick_pressure_cycles) return 2;
  return 3;
}

OnBallAction RuleBasedOnBallPlanner::Plan(const DecisionContext& ctx,
                                          const OnBallRequest& request) {
  const int max_kicks = KicksAllowed(ctx, request);
  if (auto shot = BestShot(ctx, max_kicks)) return *shot;
  std::optional<OnBallAction> pass = BestPass(ctx, max_kicks);
  std::optional<OnBallAction> dribble;
  if (!request.set_play) dribble = BestDribble(ctx);
  if (pass && dribble) {
    return pass->value > dribble->value + options_.pass_over_dribble ? *pass : *dribble;
  }
  if (pass) return *pass;
  if (dribble) return *dribble;
  if (!request.set_play) {
    const PlayerState* opp = ctx.NearestOpponent(ctx.ball().pos);
    if (opp == nullptr || opp->pos.Dist(ctx.ball().pos) > options_.hold_safe_dist ||
        ctx.ball().pos.x >= options_.pressed_hold_min_x) {
      OnBallAction hold;
      hold.kind = OnBallAction::Kind::kHold;
      hold.target = ctx.ball().pos;
      hold.value = FieldValue(ctx.ball().pos, ctx.sp());
      return hold;
    }
  }
  const int safe_margin =
      ctx.world().from_fullstate ? options_.pass_margin : options_.perception_pass_margin;
  if (!request.set_play && options_.pressed_pass_margin < safe_margin) {
    if (auto risky = BestPassAtMargin(ctx, max_kicks, options_.pressed_pass_margin)) {
      return *risky;
    }
  }
  if (!request.set_play && options_.pressed_shot_dist > 0.0) {
    // Any margin: the shot with the largest one.
    if (auto shot = BestShotAtMargin(ctx, max_kicks, std::numeric_limits<int>::min() / 2,
                                     options_.pressed_shot_dist)) {
      return *shot;
    }
  }
  return Clear(ctx, max_kicks);
}

}  // namespace ss2d
