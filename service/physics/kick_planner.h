// KickPlanner: finds up to `max_kicks` kicks that give the ball a target
// velocity without losing it (the smart-kick problem).
//
// Between kicks the player only kicks, so its body direction is fixed and
// it drifts by inertia (PlayerModel). Every intermediate ball position must
// lie inside the kickable area of the player's position in that cycle,
// clear of its body (no collision), and away from the listed opponents.
// The search tries 1 kick, then 2, then 3, each intermediate position drawn
// from a polar grid (rings x angles) around the player's next position;
// the final kick is solved in closed form (the reachable velocities form a
// disc of radius max_power * kick_rate around the current ball velocity).
// Among plans with the fewest kicks that reach the target within
// `tolerance`, the one with the smallest final error, then the smallest
// total power, wins. A planner is immutable; Plan is const and thread-safe.
#ifndef SS2D_SERVICE_PHYSICS_KICK_PLANNER_H_
#define SS2D_SERVICE_PHYSICS_KICK_PLANNER_H_

#include <vector>

#include "service/geom/vector2d.h"
#include "service/params/player_type.h"
#include "service/params/server_param.h"
#include "service/physics/ball_model.h"
#include "service/physics/kick_model.h"
#include "service/physics/player_model.h"

namespace ss2d {

struct KickPlanRequest {
  BodyKinematics self;
  BallKinematics ball;
  // The ball velocity wanted right after the last kick (before its move).
  Vector2D target_vel;
  // Opponent positions the ball must keep away from between kicks.
  std::vector<Vector2D> opponents;
};

struct KickPlan {
  // True when the last kick gives target_vel within Options::tolerance.
  bool reachable = false;
  // The kicks in order; empty when the ball is not kickable.
  std::vector<KickCommand> kicks;
  // The (noise-free) ball positions after each kick but the last.
  std::vector<Vector2D> ball_path;
  // The ball velocity right after the last kick, and |final - target|.
  Vector2D final_vel;
  double error = 0.0;
};

class KickPlanner {
 public:
  struct Options {
    // The most kicks a plan may use (1..3).
    int max_kicks = 3;
    // Accepted |final velocity - target| in m/cycle.
    double tolerance = 0.01;
    // Grid of intermediate ball positions around the player: rings between
    // the body (+ body_margin) and the kickable edge (- edge_margin).
    int rings = 3;
    int angles = 24;
    double body_margin = 0.1;
    double edge_margin = 0.1;
    // An intermediate ball position must be farther than this from every
    // listed opponent (about an opponent's kickable area plus a margin).
    double opponent_clearance = 1.3;
  };

  KickPlanner(const ServerParam& sp, const PlayerType& type);
  KickPlanner(const ServerParam& sp, const PlayerType& type, const Options& options);

  KickPlan Plan(const KickPlanRequest& req) const;

  const KickModel& kick_model() const { return kick_; }

 private:
  struct Last {
    double error;
    KickCommand cmd;
    Vector2D vel;
    bool ok;
  };
  // The best final kick from `g` toward `target`; ok=false if not kickable
  // or if the kicked ball would hit the player at `self_next`.
  Last FinalKick(const KickGeometry& g, const Vector2D& target, const Vector2D& self_next) const;
  // Whether `ball` is a safe intermediate position for a player at `self`.
  bool SafeHold(const Vector2D& self, const Vector2D& ball,
                const std::vector<Vector2D>& opponents) const;

  ServerParam sp_;
  PlayerType type_;
  Options options_;
  KickModel kick_;
  PlayerModel body_;
  // Grid offsets relative to the player (global frame, body-independent).
  std::vector<Vector2D> grid_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_KICK_PLANNER_H_
