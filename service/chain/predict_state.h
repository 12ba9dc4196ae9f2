// PredictState: the situation a chain of actions leads to, and the
// OpponentPredictor that moves the opponents while an action runs.
//
// Unlike agent2d's PredictState (which never moves opponents), the
// opponents' positions are predicted too, through a replaceable
// OpponentPredictor, so a learned movement model (MAD) can plug in later.
// All positions are in our frame (own goal at -x). The players live in
// fixed-size arrays so a state is a flat value that the search copies
// without heap allocation. Value type; not synchronized.
#ifndef SS2D_SERVICE_CHAIN_PREDICT_STATE_H_
#define SS2D_SERVICE_CHAIN_PREDICT_STATE_H_

#include <array>

#include "service/chain/chain_models.h"
#include "service/chain/cooperative_action.h"
#include "service/geom/vector2d.h"
#include "service/world/world_state.h"

namespace ss2d::chain {

// Capacity of the player arrays; extra players of a world (perception may
// list stale duplicates) are dropped farthest-from-the-ball first.
inline constexpr int kMaxTeammates = 12;  // self included
inline constexpr int kMaxOpponents = 16;

struct PlayerSnap {
  int unum = 0;  // 0 when unknown
  int type_id = 0;
  bool goalie = false;
  bool tackling = false;
  Vector2D pos;
  Vector2D vel;
  double body = 0.0;  // degrees
  // Cycles an opponent may be nearer than `pos` shows: its reach is this
  // much shorter (FromWorld: staleness_factor x its pos_count, at most 10
  // cycles of it; 0 for our players and on fullstate).
  int stale_cycles = 0;
};

struct PredictState {
  Vector2D ball_pos;
  Vector2D ball_vel;
  // The unum of the teammate (or self) controlling the ball; 0 = nobody.
  int holder_unum = 0;
  int self_unum = 0;
  // Cycles from the decision until this state.
  int spent_cycles = 0;
  // The ball went into their goal (a shot's state).
  bool goal_scored = false;
  // True for the root built from a world: the ball, bodies and velocities
  // are as observed, so kicks can be solved exactly. False after any
  // predicted action (positions known only roughly).
  bool exact = false;
  // Their offside line (our frame x): max(0, ball x, second-last
  // opponent's x), recomputed after every action.
  double offside_line_x = 0.0;

  int num_teammates = 0;
  int num_opponents = 0;
  std::array<PlayerSnap, kMaxTeammates> teammates{};
  std::array<PlayerSnap, kMaxOpponents> opponents{};

  // The root state of a decision. The holder is self when the ball is in
  // its kickable area, else the nearest teammate that can kick it, else
  // nobody (0).
  static PredictState FromWorld(const WorldState& world, const ChainModels& models,
                                double staleness_factor = 0.0);

  // The teammate (self included) with `unum`, or nullptr.
  const PlayerSnap* FindTeammate(int unum) const;
  PlayerSnap* FindTeammate(int unum);
  const PlayerSnap* holder() const { return FindTeammate(holder_unum); }
  void UpdateOffsideLine();
};

// Moves the opponents of `child` while `action` runs from `parent`.
// Implementations must be deterministic and thread-safe (const).
class OpponentPredictor {
 public:
  virtual ~OpponentPredictor() = default;
  // `child` already has the ball, holder, teammates and spent cycles after
  // the action, and the opponents as they were in `parent`; the predictor
  // overwrites child->opponents (positions, velocities, bodies).
  virtual void Predict(const PredictState& parent, const CooperativeAction& action,
                       PredictState* child) const = 0;
};

// The default predictor: opponents either stay, or run toward the ball's
// new position -- the nearest `max_chasers` at their full speed, the rest
// at `follow_factor` of it -- stopping `stop_distance` short of it. After
// moving they stand still, facing the ball.
class SimpleOpponentPredictor : public OpponentPredictor {
 public:
  enum class Mode { kStay, kTowardBall };
  struct Options {
    // kStay reproduces agent2d (opponents never move).
    Mode mode = Mode::kTowardBall;
    // Opponents nearest the ball's new position that chase it at
    // real_speed_max (a pressing defence commits one or two players).
    int max_chasers = 2;
    // Fraction of real_speed_max the others shift toward the ball with
    // (the block moving with the ball; our estimate, not measured).
    double follow_factor = 0.3;
    // Nobody comes closer than this to the ball's new position (metres;
    // about the kickable area).
    double stop_distance = 1.0;
    // Not a movement: how FromWorld reads the perceived opponents. One seen
    // n cycles ago reaches a ball staleness_factor x min(n, 10) cycles
    // sooner in every reach check of the chain (the rules' own
    // opponent_staleness_factor is 0.5). 0 = positions taken as seen
    // (session 12: 0.5 is part of strategies/chain_stay.textproto).
    double staleness_factor = 0.0;
    // With the ball at x >= staleness_front_x (our frame, metres), the
    // factor is staleness_front_factor instead (< 0 = staleness_factor).
    // At 0.5 the defenders of their packed box, unseen for 5-15 cycles,
    // reach every action near it and the chain holds there (session 13:
    // 289 of chain_central's 1140 holds came from a search with the hold
    // as its only candidate); at 0.2 everywhere, its passes in our half
    // were lost more often and it conceded 7.14 a match instead of 4.40.
    double staleness_front_x = 1e9;
    double staleness_front_factor = -1.0;

    // The factor ChainPlanner::Plan passes to FromWorld with the ball at
    // `ball_x`.
    double StalenessAt(double ball_x) const {
      return ball_x >= staleness_front_x && staleness_front_factor >= 0.0 ? staleness_front_factor
                                                                          : staleness_factor;
    }
  };

  explicit SimpleOpponentPredictor(const ChainModels& models);
  SimpleOpponentPredictor(const ChainModels& models, const Options& options);

  void Predict(const PredictState& parent, const CooperativeAction& action,
               PredictState* child) const override;

 private:
  const ChainModels& models_;
  Options options_;
};

// Writes into *child the state after `action` from `parent`: spends the
// action's duration, moves the ball and our players (passes teleport the
// receiver to the receive point, dribbles move the kicker, shots score,
// clears lose possession), then lets `predictor` move the opponents.
void PredictAfter(const PredictState& parent, const CooperativeAction& action,
                  const OpponentPredictor& predictor, PredictState* child);

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_PREDICT_STATE_H_
