// CooperativeAction: one step of an action chain (pass, dribble, shoot,
// hold, clear, cross) as a plain value, plus the first command needed to
// start executing it.
//
// Coordinates are in our frame (WorldState convention). A generator fills
// the geometry (start, target, speed, cycles) and a safety estimate; the
// search fills `first_step` for the first action of the chosen chain.
// Value type; cheap to copy.
#ifndef SS2D_SERVICE_CHAIN_COOPERATIVE_ACTION_H_
#define SS2D_SERVICE_CHAIN_COOPERATIVE_ACTION_H_

#include <cmath>
#include <cstdint>

#include "service/geom/vector2d.h"
#include "service/physics/kick_model.h"

namespace ss2d::chain {

enum class ActionKind : std::uint8_t { kHold, kPass, kDribble, kShoot, kClear, kCross };
enum class PassKind : std::uint8_t { kNone, kDirect, kLead, kThrough };

const char* ToString(ActionKind kind);
const char* ToString(PassKind kind);

// The first command of an action (what to send this cycle).
struct FirstStep {
  enum class Type : std::uint8_t { kNone, kKick, kTurn, kDash };
  Type type = Type::kNone;
  KickCommand kick;          // kKick
  double turn_moment = 0.0;  // kTurn
  double dash_power = 0.0;   // kDash
  double dash_dir = 0.0;     // kDash, relative to the body
};

struct CooperativeAction {
  ActionKind kind = ActionKind::kHold;
  PassKind pass_kind = PassKind::kNone;
  // The teammate (or self) who kicks, and who controls the ball afterwards
  // (passes/crosses: the receiver; dribble/hold: the kicker; 0 when nobody
  // of ours does: shoot, clear).
  int kicker_unum = 0;
  int receiver_unum = 0;
  // Where the ball is when the action starts, and where it ends up (pass
  // receive point, dribble trap point, shot target on the goal line, clear
  // landing point).
  Vector2D ball_start;
  Vector2D target;
  // The ball's speed right after the (last) kick, m/cycle; 0 for hold.
  double first_ball_speed = 0.0;
  // Kicks needed to give the ball that speed (1..3; 0 for hold).
  int kick_count = 0;
  // Cycles the released ball travels until it is at `target`.
  int ball_cycles = 0;
  // Cycles from now until the action is over (the next holder controls the
  // ball); what the predicted state spends.
  int duration_cycles = 1;
  // Dribble: the global direction of the dashes and the turn / dash counts.
  double dash_dir = 0.0;
  int turn_count = 0;
  int dash_count = 0;
  // Cycles between our control of the ball and the first opponent's
  // (kNever-like large when nobody reaches); the generators reject actions
  // under their margin.
  int opponent_margin = 0;
  // Estimated probability that the action succeeds, in (0, 1].
  double safety = 1.0;
  // Final actions end a chain (shoot, clear, hold).
  bool final_action = false;
  FirstStep first_step;

  // The ball's direction of travel (degrees), 0 for hold.
  double BallDir() const { return (target - ball_start).Angle(); }
};

// The safety estimate for an opponent-minus-us margin in cycles: a
// logistic 1 / (1 + exp(-(margin + 1) / scale)), so a margin of 1 cycle
// gives ~0.79 at scale 1.5 and 6 cycles ~0.99. No public source has such a
// curve (agent2d is binary; Cyrus multiplies by 0.7 / 0.85 when an opponent
// reaches before / at the kick); the shape is our choice.
inline double SafetyFromMargin(int margin, double scale = 1.5) {
  return 1.0 / (1.0 + std::exp(-(static_cast<double>(margin) + 1.0) / scale));
}

}  // namespace ss2d::chain

#endif  // SS2D_SERVICE_CHAIN_COOPERATIVE_ACTION_H_
