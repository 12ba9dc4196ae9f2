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
// the ball). The actual first is the first player in the following shows
// with the ball within its kickable area (goalie: catchable distance in its
// own penalty area) or who kicks/tackles it. Events where the play mode
// leaves play_on (out of play, goal, foul) before anyone gets the ball, or
// nobody gets it within `horizon` cycles, are excluded.
#ifndef SS2D_TOOLS_INTERCEPT_EVAL_H_
#define SS2D_TOOLS_INTERCEPT_EVAL_H_

#include <string>
#include <vector>

#include "service/params/match_params.h"
#include "tools/rcg_reader.h"

namespace ss2d {
namespace intercept_eval {

// Server defaults with the log's (player_type ...) lines as types.
MatchParams ParamsFromLog(const rcg::Log& log);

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
};

Result Evaluate(const rcg::Log& log, const MatchParams& params, int horizon = 100);

std::string ResultText(const Result& r, bool list_misses);

}  // namespace intercept_eval
}  // namespace ss2d

#endif  // SS2D_TOOLS_INTERCEPT_EVAL_H_
