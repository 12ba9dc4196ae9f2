// Formation: where each of our players stands, by uniform number.
//
// A 4-3-3: 1 goalie; 2,3 centre backs; 4,5 full backs; 6 holding
// midfielder; 7,8 midfielders; 9,11 wingers; 10 centre forward. The home
// position in play follows the ball (a share of its x and y), stays on the
// pitch and, for field players, behind the offside line. Kick-off positions
// (for `move`) are all in our half; the non-kicking team's are outside the
// centre circle. Positions are in our frame. Pure functions of the inputs.
#ifndef SS2D_SERVICE_BEHAVIOR_FORMATION_H_
#define SS2D_SERVICE_BEHAVIOR_FORMATION_H_

#include <array>

#include "service/geom/vector2d.h"
#include "service/params/server_param.h"

namespace ss2d {

struct FormationOptions {
  // Share of the ball's x / y added to the base position (0 = static).
  double ball_x_share = 0.6;  // field players
  double ball_y_share = 0.3;
  // The goalie's home is fixed on the goal line plus this (x) offset.
  double goalie_x_offset = 2.5;  // metres in front of the goal line
  // Keep home positions this far inside the touch / goal lines.
  double pitch_inset = 2.0;
  // Field players stay this far behind the offside line.
  double offside_margin = 1.0;
  // Deepest x for the defenders (keeps them out of the goal mouth).
  double min_field_x = -46.0;
  // Kick-off: the kicker's spot right behind the ball (x), and how far
  // outside the centre circle the others stand.
  double kicker_x = -0.4;
  double circle_margin = 1.0;
};

class Formation {
 public:
  explicit Formation(FormationOptions options = {}) : options_(options) {}

  // Home position of `unum` (1..11; others use 10's) with the ball at
  // `ball` and the opponents' offside line at `offside_line_x`.
  Vector2D Home(int unum, const Vector2D& ball, double offside_line_x, const ServerParam& sp) const;

  // The `move` target before kick-off. `our_kickoff` puts the kicker (10)
  // next to the ball; everyone else is outside the centre circle.
  Vector2D KickOff(int unum, bool our_kickoff, const ServerParam& sp) const;

  // The base (ball at the centre spot) position of `unum`.
  static Vector2D Base(int unum);

  // The unum that takes our kick-off.
  static constexpr int kKickOffTaker = 10;

  const FormationOptions& options() const { return options_; }

 private:
  FormationOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_FORMATION_H_
