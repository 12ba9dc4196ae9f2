#include "service/physics/kick_planner.h"

#include <algorithm>
#include <cmath>

namespace ss2d {

KickPlanner::KickPlanner(const ServerParam& sp, const PlayerType& type)
    : KickPlanner(sp, type, Options()) {}

KickPlanner::KickPlanner(const ServerParam& sp, const PlayerType& type, const Options& options)
    : sp_(sp), type_(type), options_(options), kick_(sp, type), body_(sp, type) {
  const double r_min = type.player_size + sp.ball_size + options.body_margin;
  const double r_max = kick_.kickable_area() - options.edge_margin;
  const int rings = std::max(1, options.rings);
  const int angles = std::max(4, options.angles);
  for (int i = 0; i < rings; ++i) {
    const double r = rings == 1 ? 0.5 * (r_min + r_max) : r_min + (r_max - r_min) * i / (rings - 1);
    for (int j = 0; j < angles; ++j) grid_.push_back(Vector2D::Polar(r, 360.0 * j / angles));
  }
}

bool KickPlanner::SafeHold(const Vector2D& self, const Vector2D& ball,
                           const std::vector<Vector2D>& opponents) const {
  const double d = self.Dist(ball);
  if (d > kick_.kickable_area() - options_.edge_margin * 0.5) return false;
  if (d < type_.player_size + sp_.ball_size + options_.body_margin * 0.5) return false;
  const double c2 = options_.opponent_clearance * options_.opponent_clearance;
  for (const Vector2D& o : opponents) {
    if (o.SquaredDist(ball) < c2) return false;
  }
  return true;
}

KickPlanner::Last KickPlanner::FinalKick(const KickGeometry& g, const Vector2D& target,
                                         const Vector2D& self_next) const {
  Last last{HUGE_VAL, KickCommand(), Vector2D(), false};
  const double rate = kick_.KickRate(g.player_pos, g.body, g.ball_pos);
  if (rate <= 0.0) return last;
  const double max_accel = std::min(sp_.max_power * rate, sp_.ball_accel_max);
  const Vector2D need = target - g.ball_vel;
  const double need_len = need.Length();
  Vector2D accel = need;
  if (need_len > max_accel) accel = need * (max_accel / need_len);
  const Vector2D vel = kick_.ball().ApplyAccel(g.ball_vel, accel);
  // The kicked ball must not run into the kicker (it would bounce back).
  const double hit = type_.player_size + sp_.ball_size;
  if ((g.ball_pos + vel).SquaredDist(self_next) < hit * hit) return last;
  last.ok = true;
  last.vel = vel;
  last.error = (vel - target).Length();
  const double a = accel.Length();
  last.cmd.power = std::min(a / rate, sp_.max_power);
  last.cmd.dir = a > 0.0 ? AngleDiff(accel.Angle(), g.body) : 0.0;
  return last;
}

KickPlan KickPlanner::Plan(const KickPlanRequest& req) const {
  KickPlan best;
  best.error = HUGE_VAL;
  if (!kick_.Kickable(req.self.pos, req.ball.pos)) return best;

  const double body = req.self.body;
  const BodyKinematics s0 = req.self;
  const BodyKinematics s1 = body_.Step(s0);
  const BodyKinematics s2 = body_.Step(s1);
  const BodyKinematics s3 = body_.Step(s2);
  double best_power = HUGE_VAL;

  // Keeps `last` (after the `n` prefix kicks and ball positions) if it
  // beats the best plan so far; no allocation unless it does.
  auto consider = [&](const Last& last, int n, const KickCommand* prefix, const Vector2D* path) {
    if (!last.ok) return;
    double power = last.cmd.power;
    for (int i = 0; i < n; ++i) power += prefix[i].power;
    const bool better =
        last.error < best.error - 1e-9 || (last.error < best.error + 1e-9 && power < best_power);
    if (!better) return;
    best.kicks.assign(prefix, prefix + n);
    best.kicks.push_back(last.cmd);
    best.ball_path.assign(path, path + n);
    best.final_vel = last.vel;
    best.error = last.error;
    best_power = power;
  };

  // One kick.
  const KickGeometry g0{s0.pos, body, req.ball.pos, req.ball.vel};
  consider(FinalKick(g0, req.target_vel, s1.pos), 0, nullptr, nullptr);
  if (best.error <= options_.tolerance || options_.max_kicks < 2) {
    best.reachable = best.error <= options_.tolerance;
    return best;
  }

  // Two and three kicks: the first kick puts the ball at c1 (around s1).
  struct Hold {
    Vector2D pos;
    Vector2D vel;  // ball velocity at the start of the next cycle
    KickCommand cmd;
  };
  std::vector<Hold> first;
  first.reserve(grid_.size());
  for (const Vector2D& off : grid_) {
    const Vector2D c1 = s1.pos + off;
    if (!SafeHold(s1.pos, c1, req.opponents)) continue;
    const std::optional<KickCommand> k = kick_.KickForVelocity(g0, c1 - req.ball.pos);
    if (!k) continue;
    first.push_back({c1, (c1 - req.ball.pos) * sp_.ball_decay, *k});
  }
  for (const Hold& h : first) {
    const KickGeometry g1{s1.pos, body, h.pos, h.vel};
    consider(FinalKick(g1, req.target_vel, s2.pos), 1, &h.cmd, &h.pos);
  }
  if (best.error <= options_.tolerance || options_.max_kicks < 3) {
    best.reachable = best.error <= options_.tolerance;
    return best;
  }

  for (const Hold& h : first) {
    const KickGeometry g1{s1.pos, body, h.pos, h.vel};
    for (const Vector2D& off : grid_) {
      const Vector2D c2 = s2.pos + off;
      if (!SafeHold(s2.pos, c2, req.opponents)) continue;
      const std::optional<KickCommand> k = kick_.KickForVelocity(g1, c2 - h.pos);
      if (!k) continue;
      const KickGeometry g2{s2.pos, body, c2, (c2 - h.pos) * sp_.ball_decay};
      const KickCommand cmds[2] = {h.cmd, *k};
      const Vector2D path[2] = {h.pos, c2};
      consider(FinalKick(g2, req.target_vel, s3.pos), 2, cmds, path);
    }
  }
  best.reachable = best.error <= options_.tolerance;
  return best;
}

}  // namespace ss2d
