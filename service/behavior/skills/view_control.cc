#include "service/behavior/skills/view_control.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "service/behavior/skills/go_to_point.h"

namespace ss2d {

double ViewHalfAngle(ViewWidthCmd w) {
  switch (w) {
    case ViewWidthCmd::kNarrow:
      return 30.0;
    case ViewWidthCmd::kNormal:
      return 60.0;
    case ViewWidthCmd::kWide:
      return 90.0;
  }
  return 60.0;
}

ViewWidthCmd ViewControl::ChooseWidth(const DecisionContext& ctx) const {
  const Vector2D& ball = ctx.ball().pos;
  const double d = ctx.self().pos.Dist(ball);
  if (d < options_.narrow_ball_dist) return ViewWidthCmd::kNarrow;
  if (options_.contest_narrow_dist <= 0.0) return ViewWidthCmd::kNormal;
  // The ball where the first player of either team reaches it.
  const InterceptTable& table = ctx.intercept();
  const int reach =
      std::min({table.self().cycles, table.teammate_cycles(), table.opponent_cycles()});
  const Vector2D reach_point = reach < InterceptResult::kNever
                                   ? ctx.models().ball().FuturePos(ball, ctx.ball().vel, reach)
                                   : ball;
  const Vector2D eye = ctx.self().pos + ctx.self().vel;
  if (eye.Dist(reach_point) >= options_.contest_narrow_dist) return ViewWidthCmd::kNormal;
  const double near = options_.contest_player_dist;
  for (const std::vector<PlayerState>* team : {&ctx.world().teammates, &ctx.world().opponents}) {
    for (const PlayerState& p : *team) {
      if (p.pos.Dist(ball) < near) return ViewWidthCmd::kNarrow;
    }
  }
  return ViewWidthCmd::kNormal;
}

void ViewControl::Apply(const DecisionContext& ctx, const std::vector<LookTarget>& extra,
                        PlayerCommands* out, const std::optional<Vector2D>& kicked_ball_vel) {
  const WorldState& w = ctx.world();
  const SelfState& self = w.self;
  const ServerParam& sp = ctx.sp();

  const ViewWidthCmd width = ChooseWidth(ctx);
  if (!sent_ || width != last_ || w.cycle - last_sent_cycle_ >= options_.resend_view_cycles ||
      w.cycle < last_sent_cycle_) {
    out->change_view = width;
    sent_ = true;
    last_ = width;
    last_sent_cycle_ = w.cycle;
  }
  if (!self.localized) return;

  const double body_next = BodyAfter(ctx.body(), self, out->body);
  const Vector2D eye = self.pos + self.vel;
  const double half = ViewHalfAngle(width) - options_.cone_margin;

  std::vector<LookTarget> targets = extra;
  const double ball_dist = eye.Dist(w.ball.pos);
  const bool kick = std::holds_alternative<KickCmd>(out->body);
  const Vector2D ball_next = w.ball.pos + (kick && kicked_ball_vel ? *kicked_ball_vel : w.ball.vel);
  targets.push_back({ball_next, options_.ball_weight, w.ball.pos_count});
  for (const PlayerState& o : w.opponents) {
    const double d = eye.Dist(o.pos);
    if (d < options_.opponent_radius) {
      targets.push_back({o.pos + o.vel,
                         options_.opponent_weight * (1.0 - d / (2.0 * options_.opponent_radius)),
                         std::min(o.pos_count, options_.player_max_staleness)});
    }
  }
  for (const PlayerState& t : w.teammates) {
    if (eye.Dist(t.pos) < options_.teammate_radius) {
      targets.push_back({t.pos + t.vel, options_.teammate_weight,
                         std::min(t.pos_count, options_.player_max_staleness)});
    }
  }

  if (options_.scan_weight > 0.0) {
    for (int b = 0; b < kScanBins; ++b) {
      const double deg = -180.0 + (b + 0.5) * (360.0 / kScanBins);
      targets.push_back({eye + Vector2D::Polar(options_.scan_dist, deg), options_.scan_weight,
                         ScanStaleness(deg, w.cycle)});
    }
  }

  // (After our own kick or tackle the ball leaves: keep it in view then.)
  // A kick that says where the ball goes is judged by that (felt or not).
  const bool own_touch = (kick && !kicked_ball_vel) || std::holds_alternative<TackleCmd>(out->body);
  const bool felt =
      options_.feel_ball_dist > 0.0 && !own_touch && ball_next.Dist(eye) < options_.feel_ball_dist;
  bool glance = !own_touch && w.ball.pos_count < options_.ball_glance_cycles;
  for (const std::vector<PlayerState>* team : {&w.teammates, &w.opponents}) {
    for (const PlayerState& p : *team) {
      if (glance && ball_dist < options_.glance_check_dist &&
          (p.pos + p.vel).Dist(ball_next) < options_.glance_free_dist) {
        glance = false;
      }
    }
  }
  const bool keep_ball = ball_dist < options_.keep_ball_dist && !felt && !glance;
  const double ball_dir = (ball_next - eye).Angle();
  double best_neck = 0.0;
  double best_score = -1.0;
  for (double neck = sp.min_neck_angle; neck <= sp.max_neck_angle + 1e-9;
       neck += options_.neck_step) {
    const double face = body_next + neck;
    if (keep_ball && ball_dist > 0.5 && std::fabs(AngleDiff(ball_dir, face)) > half) continue;
    double score = 0.0;
    for (const LookTarget& t : targets) {
      if (std::fabs(AngleDiff((t.pos - eye).Angle(), face)) > half) continue;
      score += t.weight * (1.0 + std::min(t.staleness, options_.max_staleness));
    }
    // Prefer small neck moves on ties.
    score -= 1e-3 * std::fabs(neck - self.neck);
    if (score > best_score) {
      best_score = score;
      best_neck = neck;
    }
  }
  if (best_score < 0.0) {
    // No angle keeps the ball in view (it is behind): look as far toward it
    // as the neck allows.
    best_neck = std::clamp(AngleDiff(ball_dir, body_next), sp.min_neck_angle, sp.max_neck_angle);
  }
  out->turn_neck = std::clamp(best_neck - self.neck, sp.min_neck_moment, sp.max_neck_moment);
  if (options_.scan_weight > 0.0) {
    const double face = body_next + self.neck + *out->turn_neck;
    const double full = ViewHalfAngle(width);
    for (int b = 0; b < kScanBins; ++b) {
      const double deg = -180.0 + (b + 0.5) * (360.0 / kScanBins);
      if (std::fabs(AngleDiff(deg, face)) <= full) scanned_[b] = w.cycle + 1;
    }
  }
}

int ViewControl::ScanBin(double deg) const {
  const double a = NormalizeAngle(deg) + 180.0;  // [0, 360]
  return std::clamp(static_cast<int>(a / (360.0 / kScanBins)), 0, kScanBins - 1);
}

int ViewControl::ScanStaleness(double deg, int cycle) const {
  const int seen = scanned_[ScanBin(deg)];
  if (seen == 0 || cycle + 1 < seen) return 1000;
  return cycle + 1 - seen;
}

}  // namespace ss2d
