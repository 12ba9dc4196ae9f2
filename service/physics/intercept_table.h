// InterceptEstimator / InterceptTable: the fewest cycles each player needs
// to get the moving ball under control (kickable, or catchable for a
// goalie inside its own penalty area), noise-free.
//
// The ball follows BallModel (no kicks, no collisions). A player at cycle
// n may spend k cycles turning (each turn rotates by at most
// max_moment / (1 + inertia * speed), speed decaying meanwhile) and then
// dash forward -- or, for short runs, backward (dash dir 180, rate
// back_dash_rate) -- for the remaining cycles; its own velocity carries on
// by inertia the whole time. It needs no turn when the ball will pass
// within the control radius of its current body line. n is the first
// cycle at which that works, so the result is the exact minimum under
// this turn-then-dash model (one dash direction, full power, effort_max or
// the self's effort, stamina ignored).
//
// InterceptEstimator is built once per match (it precomputes dash
// distance tables per player type) and is immutable and thread-safe.
// InterceptTable is the value it builds for one WorldState (all
// coordinates in our frame, as WorldState has them).
#ifndef SS2D_SERVICE_PHYSICS_INTERCEPT_TABLE_H_
#define SS2D_SERVICE_PHYSICS_INTERCEPT_TABLE_H_

#include <vector>

#include "service/geom/vector2d.h"
#include "service/params/match_params.h"
#include "service/physics/ball_model.h"
#include "service/physics/player_model.h"
#include "service/world/world_state.h"

namespace ss2d {

struct InterceptResult {
  static constexpr int kNever = 1000;
  // Cycles until the player controls the ball; kNever if not within
  // Options::max_cycles.
  int cycles = kNever;
  int turn_cycles = 0;
  int dash_cycles = 0;
  bool back_dash = false;
  // The ball position at `cycles`.
  Vector2D ball_pos;
  // Reached by a tackle (Options::tackle_probability), not by control.
  bool by_tackle = false;
  // Dash direction relative to the body for an angled dash without turn
  // (Options::allow_angled_dash); 0 otherwise.
  double dash_dir = 0.0;
  // How far (m) the player could still go beyond what reaching needs at
  // `cycles` (the dash distance to spare, or the reach radius minus the
  // distance when no dash is needed): of two players equally fast, the
  // one with more margin gets there earlier within the cycle.
  double margin = 0.0;

  bool reachable() const { return cycles < kNever; }
};

// One player as the estimator sees it.
struct InterceptPlayer {
  BodyKinematics body;
  int type_id = 0;
  bool goalie = false;
  // The goalie's own penalty area is at -x (ours) or +x (theirs).
  bool ours = true;
  // Effort used for the dashes; <= 0 means the type's effort_max.
  double effort = 0.0;
  // Cycles during which the player cannot turn or dash (tackle, foul).
  int frozen = 0;
  // >= 0: this player's least tackle success probability that counts as
  // reaching the ball, instead of Options::tackle_probability (a team
  // whose tackle policy is known -- ours -- tackles, the other may not).
  double tackle_probability = -1.0;
};

// Self of `world` as the estimator sees it (its effort, frozen while its
// tackle or a foul lasts).
InterceptPlayer SelfInterceptPlayer(const WorldState& world);

class InterceptTable {
 public:
  InterceptTable() = default;

  const InterceptResult& self() const { return self_; }
  // Parallel to WorldState::teammates / opponents.
  const std::vector<InterceptResult>& teammates() const { return teammates_; }
  const std::vector<InterceptResult>& opponents() const { return opponents_; }

  int self_cycles() const { return self_.cycles; }
  // The fewest cycles among teammates (without self) / opponents, kNever
  // when there are none.
  int teammate_cycles() const;
  int opponent_cycles() const;
  // Indices into WorldState::teammates / opponents, -1 when none reach.
  int fastest_teammate() const { return fastest_teammate_; }
  int fastest_opponent() const { return fastest_opponent_; }

 private:
  friend class InterceptEstimator;
  InterceptResult self_;
  std::vector<InterceptResult> teammates_;
  std::vector<InterceptResult> opponents_;
  int fastest_teammate_ = -1;
  int fastest_opponent_ = -1;
};

class InterceptEstimator {
 public:
  struct Options {
    // The longest look-ahead in cycles.
    int max_cycles = 150;
    // Consider dashing backwards (dash dir 180) for short runs.
    bool allow_back_dash = true;
    int max_back_dash_cycles = 8;
    // Subtracted from the kickable / catchable radius (a safety margin).
    double control_buffer = 0.0;
    // Use the reliable catch radius for goalies in their penalty area.
    bool use_catch_area = true;
    // Frozen cycles assumed for a player seen tackling (the rest of the
    // tackle is unknown; a tackle freezes for tackle_cycles = 10).
    int seen_tackling_frozen = 5;
    // > 0: the ball also counts as reached when a tackle would get it with
    // at least this probability (ball ahead of the body, within
    // tackle_dist * (1 - p)^(1/e)); the player faces the ball after its
    // turns. 0 (default): control only (kickable / catchable).
    double tackle_probability = 0.0;
    // Also try dashing at an angle to the body (dash_angle_step multiples
    // up to side_dash_max_angle, rate of the server's dash direction
    // model) without turning first.
    bool allow_angled_dash = false;
    double side_dash_max_angle = 90.0;
  };

  explicit InterceptEstimator(const MatchParams& params);
  InterceptEstimator(const MatchParams& params, const Options& options);

  // The estimate for one player against a ball.
  InterceptResult Estimate(const InterceptPlayer& player, const BallKinematics& ball) const;

  // Estimates for self, every teammate and every opponent of `world`.
  InterceptTable Build(const WorldState& world) const;

 private:
  struct TypeTables {
    PlayerType type;
    // forward[m] / back[m]: distance covered by m full-power dashes from
    // rest (forward, or dash dir 180) at effort_max.
    std::vector<double> forward;
    std::vector<double> back;
    // angled[i]: dashes at kAngledStep * (i + 1) degrees off the body.
    std::vector<std::vector<double>> angled;
    double kickable = 0.0;
    double catchable = 0.0;
  };
  static constexpr double kAngledStep = 10.0;
  std::vector<double> DashTable(const PlayerType& type, double effort, double dir_rate) const;
  const TypeTables& Tables(int type_id) const;
  bool InOwnPenaltyArea(const Vector2D& p, bool ours) const;

  ServerParam sp_;
  Options options_;
  BallModel ball_;
  std::vector<TypeTables> types_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_PHYSICS_INTERCEPT_TABLE_H_
