// WorldState: one player's picture of the match at one decision point.
//
// Every position, velocity and angle is in OUR frame: our goal at -x, so a
// right-side player's view is the server's global frame rotated by 180
// degrees. Built by a world model (from fullstate, or from perception) and
// read by strategies; a value type, cheap enough to copy once per decision.
#ifndef SS2D_SERVICE_WORLD_WORLD_STATE_H_
#define SS2D_SERVICE_WORLD_WORLD_STATE_H_

#include <array>
#include <optional>
#include <vector>

#include "service/geom/vector2d.h"
#include "service/world/play_mode.h"

namespace ss2d {

enum class Side { kUnknown, kLeft, kRight };

struct BallState {
  Vector2D pos;
  Vector2D vel;
  // Cycles since the ball's position / velocity was last observed (0 = this
  // cycle); large when never seen.
  int pos_count = 1000;
  int vel_count = 1000;
};

struct PlayerState {
  bool ours = false;
  // 0 when the uniform number is not known.
  int unum = 0;
  bool goalie = false;
  int type_id = 0;
  Vector2D pos;
  Vector2D vel;
  // Degrees in our frame; body_count says how stale it is.
  double body = 0.0;
  // Neck angle relative to the body.
  double neck = 0.0;
  int pos_count = 1000;
  int vel_count = 1000;
  int body_count = 1000;
  bool tackling = false;
  bool kicking = false;
  bool charged = false;  // frozen by a foul
};

struct SelfState {
  int unum = 0;
  bool goalie = false;
  int type_id = 0;
  Vector2D pos;
  Vector2D vel;
  double body = 0.0;  // degrees, our frame
  double neck = 0.0;  // relative to the body
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double stamina_capacity = 130600.0;
  int pos_count = 1000;
  int tackle_expires = 0;
  int foul_charged = 0;
  bool localized = false;
  // v18 focus point (sense_body focus_point): distance (m) and direction
  // (degrees, relative to the face) of the point that distance
  // observations are quantized against (rcssserver.md section 4).
  double focus_dist = 0.0;
  double focus_dir = 0.0;
};

struct WorldState {
  int cycle = 0;
  // Cycles the clock has stood still at `cycle` (stoppages, before kick-off).
  int stopped_cycles = 0;
  Side our_side = Side::kUnknown;
  PlayMode play_mode;
  int our_score = 0;
  int their_score = 0;

  SelfState self;
  BallState ball;
  // Teammates (without self) and opponents as the model knows them.
  std::vector<PlayerState> teammates;
  std::vector<PlayerState> opponents;

  // Opponents' offside line (our frame, x) and our defense line.
  double offside_line_x = 0.0;
  double our_defense_line_x = 0.0;

  // True when the state came from the server's fullstate (ground truth).
  bool from_fullstate = false;

  // The latest pass a teammate announced (say codec kPass): its receiver
  // (0: none heard yet), target (our frame) and the cycle it was heard.
  struct HeardPass {
    int receiver = 0;
    Vector2D target;
    int cycle = -1;
  };
  HeardPass heard_pass;
};

// Our-frame <-> server global frame (the right side is rotated by 180 deg).
inline Vector2D ToGlobal(const Vector2D& ours, Side side) {
  return side == Side::kRight ? -ours : ours;
}
inline Vector2D FromGlobal(const Vector2D& global, Side side) {
  return side == Side::kRight ? -global : global;
}
inline double AngleToGlobal(double ours_deg, Side side) {
  return side == Side::kRight ? NormalizeAngle(ours_deg + 180.0) : ours_deg;
}
inline double AngleFromGlobal(double global_deg, Side side) {
  return side == Side::kRight ? NormalizeAngle(global_deg + 180.0) : global_deg;
}

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_WORLD_STATE_H_
