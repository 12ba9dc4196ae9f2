#include "service/behavior/formation.h"

#include <algorithm>

namespace ss2d {
namespace {

// Base positions with the ball at the centre spot, index = unum.
constexpr std::array<Vector2D, 12> kBase = {{
    {0.0, 0.0},      // unused
    {-50.0, 0.0},    // 1 goalie
    {-36.0, -7.0},   // 2 centre back
    {-36.0, 7.0},    // 3 centre back
    {-33.0, -20.0},  // 4 full back
    {-33.0, 20.0},   // 5 full back
    {-24.0, 0.0},    // 6 holding midfielder
    {-15.0, -12.0},  // 7 midfielder
    {-15.0, 12.0},   // 8 midfielder
    {-4.0, -22.0},   // 9 winger
    {-2.0, 0.0},     // 10 centre forward
    {-4.0, 22.0},    // 11 winger
}};

}  // namespace

Vector2D Formation::Base(int unum) {
  if (unum < 1 || unum > 11) unum = 10;
  return kBase[static_cast<size_t>(unum)];
}

Vector2D Formation::Home(int unum, const Vector2D& ball, double offside_line_x,
                         const ServerParam& sp) const {
  const double half_l = sp.pitch_length * 0.5;
  const double half_w = sp.pitch_width * 0.5;
  if (unum == 1) {
    // The goalie positions itself (see the strategy); its home is the goal.
    return {-half_l + options_.goalie_x_offset, 0.0};
  }
  const Vector2D base = Base(unum);
  double x = base.x + ball.x * options_.ball_x_share;
  double y = base.y + ball.y * options_.ball_y_share;
  x = std::clamp(x, options_.min_field_x, half_l - options_.pitch_inset);
  x = std::min(x, offside_line_x - options_.offside_margin);
  y = std::clamp(y, -half_w + options_.pitch_inset, half_w - options_.pitch_inset);
  return {x, y};
}

Vector2D Formation::KickOff(int unum, bool our_kickoff, const ServerParam& sp) const {
  if (unum == kKickOffTaker && our_kickoff) return {options_.kicker_x, 0.0};
  Vector2D p = Base(unum);
  p.x = std::min(p.x, -options_.pitch_inset * 0.5);
  const double clear = sp.center_circle_r + options_.circle_margin;
  if (p.Length() < clear) p = p.Length() > 0.0 ? p.WithLength(clear) : Vector2D(-clear, 0.0);
  return p;
}

}  // namespace ss2d
