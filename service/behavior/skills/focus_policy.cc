#include "service/behavior/skills/focus_policy.h"

#include <algorithm>
#include <cmath>

#include "service/behavior/skills/go_to_point.h"
#include "service/behavior/skills/view_control.h"
#include "service/geom/angle.h"

namespace ss2d {

std::optional<ChangeFocusCmd> DecideFocus(const DecisionContext& ctx,
                                          const PlayerCommands& commands, ViewWidthCmd width,
                                          const FocusOptions& options) {
  const WorldState& w = ctx.world();
  const SelfState& self = w.self;
  const ServerParam& sp = ctx.sp();
  if (!options.enabled || !self.localized || w.ball.pos_count > options.max_ball_count) {
    return std::nullopt;
  }

  // Face at the next see: body after this cycle's turn, neck after the
  // turn_neck (the focus direction is relative to body + neck).
  const double body_next = BodyAfter(ctx.body(), self, commands.body);
  const double neck_next = std::clamp(self.neck + commands.turn_neck.value_or(0.0),
                                      sp.min_neck_angle, sp.max_neck_angle);
  const double face_next = body_next + neck_next;
  const Vector2D eye = self.pos + self.vel;
  const Vector2D ball_next = w.ball.pos + w.ball.vel;
  const Vector2D rel = ball_next - eye;

  const double half = ViewHalfAngle(width);
  const double dist = std::clamp(rel.Length(), 0.0, options.max_focus_dist);
  const double dir =
      rel.Length() < 1e-6 ? 0.0 : std::clamp(AngleDiff(rel.Angle(), face_next), -half, half);
  const double d_dist = dist - self.focus_dist;
  const double d_dir = dir - self.focus_dir;
  if (std::fabs(d_dist) < options.min_dist_change && std::fabs(d_dir) < options.min_dir_change) {
    return std::nullopt;
  }
  return ChangeFocusCmd{d_dist, d_dir};
}

}  // namespace ss2d
