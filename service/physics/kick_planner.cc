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
  const double decay = sp_.ball_decay;
  const double smax = sp_.ball_speed_max;
  const double hit2 = (type_.player_size + sp_.ball_size) * (type_.player_size + sp_.ball_size);
  const Vector2D target = req.target_vel;
  const BodyKinematics s0 = req.self;
  const BodyKinematics s1 = body_.Step(s0);
  const BodyKinematics s2 = body_.Step(s1);
  const BodyKinematics s3 = body_.Step(s2);

  // A place the ball can be kicked from: its position, the max accel a
  // kick there gives (kick rate * max_power, capped) and the rate.
  struct Spot {
    Vector2D pos;
    double rate;
    double max_accel;
  };
  auto spot = [&](const Vector2D& self, const Vector2D& ball) {
    const double rate = kick_.KickRate(self, body, ball);
    return Spot{ball, rate, std::min(sp_.max_power * rate, sp_.ball_accel_max)};
  };
  // The velocity right after a kick from `v` aiming at `want` (clipped to
  // the reachable disc and the speed cap) -- FinalKick without the trig.
  auto final_vel = [&](const Vector2D& v, double max_accel) {
    const Vector2D need = target - v;
    const double len2 = need.SquaredLength();
    Vector2D out = len2 > max_accel * max_accel ? v + need * (max_accel / std::sqrt(len2)) : target;
    const double speed2 = out.SquaredLength();
    if (speed2 > smax * smax) out *= smax / std::sqrt(speed2);
    return out;
  };
  // Whether a kick from `from` (ball velocity `v`, max accel `max_accel`)
  // can send the ball to `to`; a legal step is at most smax long.
  auto can_move = [&](const Vector2D& from, const Vector2D& v, double max_accel,
                      const Vector2D& to) {
    const Vector2D step = to - from;
    return step.SquaredLength() <= smax * smax &&
           (step - v).SquaredLength() <= max_accel * max_accel * (1.0 + 1e-12);
  };

  // Scores: the final error, then the total kick power.
  double best_power = HUGE_VAL;
  int best_kicks = 0, best_i1 = -1, best_i2 = -1;
  auto better = [&](double error, double power) {
    return error < best.error - 1e-9 || (error < best.error + 1e-9 && power < best_power);
  };
  auto power_of = [](const Vector2D& accel, double rate) { return accel.Length() / rate; };

  const Spot start = spot(s0.pos, req.ball.pos);
  {
    const Vector2D v = final_vel(req.ball.vel, start.max_accel);
    if ((req.ball.pos + v).SquaredDist(s1.pos) >= hit2) {
      best.error = (v - target).Length();
      best_power = power_of(v - req.ball.vel, start.rate);
      best_kicks = 1;
    }
  }

  std::vector<Spot> holds1, holds2;
  if (best.error > options_.tolerance && options_.max_kicks >= 2) {
    holds1.reserve(grid_.size());
    for (const Vector2D& off : grid_) {
      const Vector2D c1 = s1.pos + off;
      if (!SafeHold(s1.pos, c1, req.opponents)) continue;
      if (!can_move(req.ball.pos, req.ball.vel, start.max_accel, c1)) continue;
      holds1.push_back(spot(s1.pos, c1));
    }
    for (size_t i = 0; i < holds1.size(); ++i) {
      const Spot& h = holds1[i];
      const Vector2D v1 = (h.pos - req.ball.pos) * decay;
      const Vector2D v = final_vel(v1, h.max_accel);
      if ((h.pos + v).SquaredDist(s2.pos) < hit2) continue;
      const double error = (v - target).Length();
      const double power =
          power_of(h.pos - req.ball.pos - req.ball.vel, start.rate) + power_of(v - v1, h.rate);
      if (better(error, power)) {
        best.error = error;
        best_power = power;
        best_kicks = 2;
        best_i1 = static_cast<int>(i);
      }
    }
  }

  if (best.error > options_.tolerance && options_.max_kicks >= 3) {
    holds2.reserve(grid_.size());
    for (const Vector2D& off : grid_) {
      const Vector2D c2 = s2.pos + off;
      if (SafeHold(s2.pos, c2, req.opponents)) holds2.push_back(spot(s2.pos, c2));
    }
    for (size_t i = 0; i < holds1.size(); ++i) {
      const Spot& h1 = holds1[i];
      const Vector2D v1 = (h1.pos - req.ball.pos) * decay;
      const double power0 = power_of(h1.pos - req.ball.pos - req.ball.vel, start.rate);
      for (size_t j = 0; j < holds2.size(); ++j) {
        const Spot& h2 = holds2[j];
        if (!can_move(h1.pos, v1, h1.max_accel, h2.pos)) continue;
        const Vector2D v2 = (h2.pos - h1.pos) * decay;
        const Vector2D v = final_vel(v2, h2.max_accel);
        if ((h2.pos + v).SquaredDist(s3.pos) < hit2) continue;
        const double error = (v - target).Length();
        if (error > best.error + 1e-9) continue;
        const double power =
            power0 + power_of(h2.pos - h1.pos - v1, h1.rate) + power_of(v - v2, h2.rate);
        if (better(error, power)) {
          best.error = error;
          best_power = power;
          best_kicks = 3;
          best_i1 = static_cast<int>(i);
          best_i2 = static_cast<int>(j);
        }
      }
    }
  }

  if (best_kicks == 0) return best;
  // Rebuild the winning sequence with the exact commands.
  KickGeometry g{s0.pos, body, req.ball.pos, req.ball.vel};
  const BodyKinematics* selves[3] = {&s1, &s2, &s3};
  for (int k = 0; k + 1 < best_kicks; ++k) {
    const Vector2D to =
        (k == 0 ? holds1[static_cast<size_t>(best_i1)] : holds2[static_cast<size_t>(best_i2)]).pos;
    const std::optional<KickCommand> cmd = kick_.KickForVelocity(g, to - g.ball_pos);
    if (!cmd) return KickPlan{};  // cannot happen: checked by can_move
    best.kicks.push_back(*cmd);
    best.ball_path.push_back(to);
    g = KickGeometry{selves[k]->pos, body, to, (to - g.ball_pos) * decay};
  }
  const Last last = FinalKick(g, target, selves[best_kicks - 1]->pos);
  best.kicks.push_back(last.cmd);
  best.final_vel = last.vel;
  best.error = last.error;
  best.reachable = best.error <= options_.tolerance;
  return best;
}

}  // namespace ss2d
