#include "service/behavior/skills/hold_ball.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "service/behavior/skills/go_to_point.h"

namespace ss2d {

std::optional<BodyCmd> HoldBallCmd(const DecisionContext& ctx, const Vector2D& face,
                                   const HoldBallOptions& options) {
  if (!ctx.kickable()) return std::nullopt;
  const WorldState& w = ctx.world();
  const ServerParam& sp = ctx.sp();
  const PlayerType& type = ctx.type();
  const SelfState& self = w.self;
  const Vector2D self_next = self.pos + self.vel;

  std::vector<Vector2D> opp_next;
  for (const PlayerState& o : w.opponents) {
    if (o.pos.Dist(w.ball.pos) < 10.0) opp_next.push_back(o.pos + o.vel);
  }
  auto danger_dist = [&](const Vector2D& p) {
    double d = std::numeric_limits<double>::max();
    for (const Vector2D& o : opp_next) d = std::min(d, o.Dist(p));
    return d;
  };
  const double half_l = sp.pitch_length * 0.5 - options.pitch_margin;
  const double half_w = sp.pitch_width * 0.5 - options.pitch_margin;

  // Safe already: the ball stays kickable next cycle and nobody is near.
  const Vector2D ball_next = w.ball.pos + w.ball.vel;
  const double hit = type.player_size + sp.ball_size;
  const double keep_r = type.kickable_area - options.edge_margin;
  if (danger_dist(ball_next) > options.safe_dist && ball_next.Dist(self_next) < keep_r &&
      ball_next.Dist(self_next) > hit) {
    return BodyCmd{TurnTo(ctx.body(), self, face)};
  }

  const KickModel& km = ctx.models().kick(self.type_id);
  const KickGeometry g{self.pos, self.body, w.ball.pos, w.ball.vel};
  const double r_min = hit + options.body_margin;
  const double r_max = keep_r;
  double best_score = -std::numeric_limits<double>::max();
  std::optional<KickCmd> best;
  for (int i = 0; i < options.rings; ++i) {
    const double r = options.rings == 1 ? 0.5 * (r_min + r_max)
                                        : r_min + (r_max - r_min) * i / (options.rings - 1);
    for (int j = 0; j < options.angles; ++j) {
      const Vector2D p = self_next + Vector2D::Polar(r, 360.0 * j / options.angles);
      if (std::fabs(p.x) > half_l || std::fabs(p.y) > half_w) continue;
      auto cmd = km.KickForVelocity(g, p - w.ball.pos);
      if (!cmd) continue;
      // The ball must stay kickable one more cycle after that (it decays).
      const Vector2D after = p + (p - w.ball.pos) * sp.ball_decay;
      const Vector2D self_after = self_next + self.vel * type.player_decay;
      const double keep = after.Dist(self_after) < keep_r ? 0.5 : 0.0;
      const double score =
          std::min(danger_dist(p), 10.0) + keep - 0.1 * std::fabs(cmd->power) / 100.0;
      if (score > best_score) {
        best_score = score;
        best = KickCmd{cmd->power, cmd->dir};
      }
    }
  }
  if (best) return BodyCmd{*best};
  return BodyCmd{TurnTo(ctx.body(), self, face)};
}

}  // namespace ss2d
