#include "service/behavior/team/dynamic_formation.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ss2d {
namespace {

// Base positions with the ball at the centre spot, index = unum.
constexpr std::array<Vector2D, 12> kBase = {{
    {0.0, 0.0},      // unused
    {-50.0, 0.0},    // 1 goalie
    {-36.0, -6.0},   // 2 centre back
    {-36.0, 6.0},    // 3 centre back
    {-34.0, -18.0},  // 4 full back
    {-34.0, 18.0},   // 5 full back
    {-25.0, 0.0},    // 6 holding midfielder
    {-15.0, -11.0},  // 7 midfielder
    {-15.0, 11.0},   // 8 midfielder
    {-3.0, -21.0},   // 9 winger
    {-1.0, 0.0},     // 10 centre forward
    {-3.0, 21.0},    // 11 winger
}};

bool IsBack(Role r) { return r == Role::kCenterBack || r == Role::kSideBack; }

// The line's base x from the options (the backs' is the back line's).
double BaseX(Role r, const DynamicFormationOptions& o) {
  switch (r) {
    case Role::kDefensiveMid:
      return o.holding_mid_base_x;
    case Role::kMidfielder:
      return o.mid_base_x;
    case Role::kWing:
      return o.wing_base_x;
    case Role::kForward:
      return o.forward_base_x;
    default:
      return o.back_line_base_x;
  }
}

}  // namespace

Role DynamicFormation::RoleOf(int unum) {
  switch (unum) {
    case 1:
      return Role::kGoalie;
    case 2:
    case 3:
      return Role::kCenterBack;
    case 4:
    case 5:
      return Role::kSideBack;
    case 6:
      return Role::kDefensiveMid;
    case 7:
    case 8:
      return Role::kMidfielder;
    case 9:
    case 11:
      return Role::kWing;
    default:
      return Role::kForward;
  }
}

Vector2D DynamicFormation::Base(int unum) {
  if (unum < 1 || unum > 11) unum = 10;
  return kBase[static_cast<size_t>(unum)];
}

Vector2D DynamicFormation::OutsideCircle(const Vector2D& p, const Vector2D& center, double r) {
  const Vector2D away = p - center;
  if (away.Length() >= r) return p;
  const Vector2D dir = away.Length() > 1e-6 ? away : Vector2D(-1.0, 0.0);
  return center + dir.WithLength(r);
}

double DynamicFormation::BackLineX(const Vector2D& ball, TeamPhase phase) const {
  const DynamicFormationOptions& o = options_;
  // One line, goal-side of the ball.
  double line = o.back_line_base_x + ball.x * o.back_x_share +
                (phase == TeamPhase::kAttack ? o.attack_shift : 0.0) -
                (phase == TeamPhase::kDefend ? o.defend_shift : 0.0);
  if (phase != TeamPhase::kAttack || ball.x < 0.0)
    line = std::min(line, ball.x - o.line_behind_ball);
  line = std::max(line, std::min(ball.x - o.max_line_gap, o.max_step_up_line_x));
  return std::clamp(line, o.min_back_line_x, o.max_back_line_x);
}

Vector2D DynamicFormation::Home(int unum, const WorldState& w, const Vector2D& ball,
                                TeamPhase phase, const ServerParam& sp) const {
  const DynamicFormationOptions& o = options_;
  const double half_l = sp.pitch_length * 0.5;
  const double half_w = sp.pitch_width * 0.5;
  const Role role = RoleOf(unum);
  const Vector2D base = Base(unum);
  if (role == Role::kGoalie) return {-half_l + 2.5, 0.0};

  const double share = IsBack(role)                                      ? o.back_x_share
                       : (role == Role::kWing || role == Role::kForward) ? o.front_x_share
                                                                         : o.mid_x_share;
  double narrow = 1.0;
  const bool mid = role == Role::kDefensiveMid || role == Role::kMidfielder;
  if ((IsBack(role) || mid) && o.narrow_start_x > o.narrow_full_x) {
    const double t =
        std::clamp((o.narrow_start_x - ball.x) / (o.narrow_start_x - o.narrow_full_x), 0.0, 1.0);
    narrow = 1.0 - t * (1.0 - (IsBack(role) ? o.back_narrow_min : o.mid_narrow_min));
  }
  double x = BaseX(role, o) + ball.x * share;
  double y = base.y * narrow + ball.y * o.y_share;
  if (phase == TeamPhase::kAttack) x += o.attack_shift;
  if (phase == TeamPhase::kDefend) x -= o.defend_shift;

  if (IsBack(role)) {
    x = BackLineX(ball, phase) + (role == Role::kSideBack ? 1.0 : 0.0);
  } else if (role == Role::kDefensiveMid || role == Role::kMidfielder) {
    // In front of the back line (a screen), also when the ball is deeper:
    // the edge of the box is where the cut-backs are shot from.
    const double gap = role == Role::kDefensiveMid ? o.holding_mid_gap : o.mid_gap;
    if (gap > 0.0) x = std::max(x, BackLineX(ball, phase) + gap);
  }
  if (phase == TeamPhase::kAttack && ball.x >= o.attack_support_min_ball_x) {
    if (role == Role::kWing || role == Role::kForward) {
      x = std::max(x, std::min(ball.x + o.attack_front_ahead, o.attack_front_max_x));
    } else if (role == Role::kMidfielder) {
      x = std::max(x, std::min(ball.x + o.attack_mid_ahead, o.attack_mid_max_x));
    } else if (role == Role::kDefensiveMid) {
      x = std::max(x, std::min(ball.x + o.attack_dm_ahead, o.attack_dm_max_x));
    }
  }

  // Play-mode rules.
  const PlayMode& m = w.play_mode;
  if (m.mode == GameMode::kGoalKick && m.side == ModeSide::kTheirs) {
    x = std::min(x, half_l - sp.penalty_area_length - o.goal_kick_margin);
  }
  x = std::clamp(x, -half_l + o.pitch_inset, half_l - o.pitch_inset);
  x = std::min(x, w.offside_line_x - o.offside_margin);
  y = std::clamp(y, -half_w + o.pitch_inset, half_w - o.pitch_inset);
  Vector2D p(x, y);
  if (m.IsTheirSetPlay() || m.mode == GameMode::kKickOff) {
    if (m.mode == GameMode::kKickOff) p.x = std::min(p.x, -o.kickoff_half_margin);
    if (m.IsTheirSetPlay()) p = OutsideCircle(p, w.ball.pos, o.set_play_clear_dist);
  }
  return p;
}

Vector2D DynamicFormation::KickOffPosition(int unum, bool our_kickoff,
                                           const ServerParam& sp) const {
  if (our_kickoff && unum == kKickOffTaker) return {-0.3, 0.0};
  Vector2D p = Base(unum);
  p.x = std::min(p.x, -options_.kickoff_half_margin - 1.0);
  return OutsideCircle(p, Vector2D(0.0, 0.0), sp.center_circle_r + options_.circle_margin);
}

}  // namespace ss2d
