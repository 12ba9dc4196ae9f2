// InterceptEval: checks InterceptEstimator's "who gets the ball first"
// against what happened in a real match (.rcg ground truth).
//
// An event is a free ball right after a kick: at show t a player's kick or
// tackle counter went up since show t-1, the ball velocity is not the
// decayed previous one (the kick took effect), the play mode is play_on and
// nobody has the ball within the kickable area (or, for a goalie in its own
// penalty area, the catchable distance). From the true state of show t the
// estimator predicts each on-field player's cycles to control the ball; the
// predicted first is the minimum (ties broken by the current distance to
// the ball, or by the estimate's margin with tie_by_margin). The actual first is the first player
// in the following shows with the ball within its kickable area (goalie: catchable distance in its
// own penalty area) or who kicks/tackles it. Events where the play mode
// leaves play_on (out of play, goal, foul) before anyone gets the ball, or
// nobody gets it within `horizon` cycles, are excluded.
//
// Who kicked / tackled: a player whose kick, tackle or catch counter rose
// and who could touch the ball of the show before (kick: within its
// kickable area; tackle: the ball ahead within tackle_dist / tackle_width;
// catch: within the catchable distance), the nearest such if several. A
// counter also rises on a tackle that misses, so with `legacy_attribution`
// (the first tool version) the first player with any risen counter is
// taken instead, wherever he is.
//
// Misses are classified: `model_slow` (the actual first player was faster
// than his estimate: the model is wrong for him), `tie` (the actual one was
// predicted as fast as the predicted one), else `not_taken` (the predicted
// player was predicted faster than the one who got there: he did not go,
// or not the model's way).
#ifndef SS2D_TOOLS_INTERCEPT_EVAL_H_
#define SS2D_TOOLS_INTERCEPT_EVAL_H_

#include <string>
#include <vector>

#include "service/params/match_params.h"
#include "service/physics/intercept_table.h"
#include "tools/rcg_reader.h"

namespace ss2d {
namespace intercept_eval {

// Server defaults with the log's (player_type ...) lines as types.
MatchParams ParamsFromLog(const rcg::Log& log);

struct EvalOptions {
  int horizon = 100;
  bool legacy_attribution = false;
  // Break ties in the predicted cycles by InterceptResult::margin (more
  // margin first) instead of the current distance to the ball.
  bool tie_by_margin = false;
  InterceptEstimator::Options estimator;
  // The tackle policy of one team ('l' / 'r'; 0: off), when known (ours:
  // TackleOptions, whose defaults these are): when the other team would be
  // first, its players also reach the ball by a tackle with success at least
  // team_tackle_probability (InterceptPlayer::tackle_probability), or
  // team_tackle_probability_danger when the ball is nearer that team's goal
  // than team_danger_x (its frame, own goal at -x).
  char tackle_team_side = 0;
  double team_tackle_probability = 0.7;
  double team_tackle_probability_danger = 0.35;
  double team_danger_x = -30.0;
  // ... only within this many cycles (the policy tackles the ball where it
  // is; it does not run to tackle).
  int team_tackle_max_cycles = 0;
};

// How the actual first player got the ball.
enum class Touch { kKickable, kKick, kTackle, kCatch };
const char* TouchName(Touch t);

struct Event {
  int cycle = 0;
  char kicker_side = 'l';
  int kicker_unum = 0;
  char predicted_side = 'l';
  int predicted_unum = 0;
  int predicted_cycles = 0;
  // Players tied at the predicted minimum.
  int tied = 1;
  char actual_side = 'l';
  int actual_unum = 0;
  int actual_cycles = 0;
  // The estimator's cycles for the actual first player.
  int actual_predicted_cycles = 0;
  Touch touch = Touch::kKickable;
  // Distance of the actual player to the ball at the touch.
  double touch_dist = 0.0;
  // The predicted player's estimate was by a tackle.
  bool predicted_by_tackle = false;
  bool correct() const { return predicted_side == actual_side && predicted_unum == actual_unum; }
  bool team_correct() const { return predicted_side == actual_side; }
};

struct Result {
  int kicks = 0;              // kicks/tackles that moved the ball in play_on
  int not_free = 0;           // ball still kickable by someone right after
  int out_of_play = 0;        // play mode changed before anyone got the ball
  int unresolved = 0;         // nobody got it within the horizon
  std::vector<Event> events;  // scored events
  int correct = 0;
  int team_correct = 0;
  int exact_cycles = 0;  // actual player's predicted cycles == actual cycles
  // actual player's predicted cycles <= actual cycles (the estimate is the
  // minimum, so a larger one means the model is too slow)
  int not_too_slow = 0;
  // actual player's predicted cycles <= the predicted minimum + 1 (right,
  // or within one cycle of the predicted first)
  int near_fastest = 0;
  // Misses by class (see above) and, for model_slow, by touch kind.
  int miss_model_slow = 0;
  int miss_tie = 0;
  int miss_not_taken = 0;
  int miss_not_taken_ours = 0;  // ... of those, the predicted player was ours (left)
  int miss_slow_by_touch[4] = {0, 0, 0, 0};
};

Result Evaluate(const rcg::Log& log, const MatchParams& params, const EvalOptions& options);
inline Result Evaluate(const rcg::Log& log, const MatchParams& params, int horizon = 100) {
  EvalOptions o;
  o.horizon = horizon;
  return Evaluate(log, params, o);
}

// With `list_misses` one line per miss (and per slow estimate); with
// `list_all` one line per scored event ("hit" for the right ones).
std::string ResultText(const Result& r, bool list_misses, bool list_all = false);

}  // namespace intercept_eval
}  // namespace ss2d

#endif  // SS2D_TOOLS_INTERCEPT_EVAL_H_
