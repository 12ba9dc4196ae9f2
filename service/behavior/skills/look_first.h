// LookFirst: before the ball holder decides, one cycle (or a few) to look
// at the stale opponents near the ball, when nobody can take it soon.
//
// The holder's decision weighs each opponent by where its picture says he
// is; an opponent unseen for a few cycles is charged as uncertain and may
// be metres off. Replaying a recorded match on the truth of such players
// (docs/TEAM.md "Session 32"), a quarter of the holder's passes became
// dribbles, and at those decisions the picture held about one opponent
// unseen 3+ cycles within 10 m of the ball (a quarter of one where the two
// pictures agreed); the first opponent could reach the ball in 5+ cycles
// at most of them. helios-base's holder, too, stops the ball and turns to
// look at a pass receiver it has not seen this cycle before it kicks
// (Bhv_PassKickFindReceiver). So: at the first on-ball cycles of a
// possession (the ball kickable after `reset_cycles` without it), when the
// fastest opponent needs at least `min_opponent_cycles` to the ball and an
// opponent within `radius` of it was last seen `min_pos_count` or more
// cycles ago, the holder keeps the ball (HoldBall) and the neck goes to
// those opponents (look targets of `weight`); when the neck cannot reach
// the stalest one, HoldBall faces him -- which turns the body only when the
// ball stays at the feet without a touch (the body turned at 187 of
// session 32's lfb1's 771 looks; the others kicked to keep the ball, and
// most of the targets missed stood behind). At most `max_looks` cycles a
// possession, and only before the possession's first kick decision, so a
// multi-kick plan or a dribble is never interrupted. In matches against
// helios-base (session 32, 30 each) one look a possession played -1.27 a
// match against the same day's default's -1.80, 1.2 standard errors: not
// shown, so max_looks is 0 (off) by default. Stateful (the
// possession); one per player; not thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_LOOK_FIRST_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_LOOK_FIRST_H_

#include <optional>
#include <vector>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"
#include "service/behavior/skills/view_control.h"

namespace ss2d {

struct LookFirstOptions {
  // Cycles a possession may spend looking before its first decision. 0 = off.
  int max_looks = 0;
  // The first opponent's intercept cycles to the ball must be at least this.
  int min_opponent_cycles = 4;
  // Opponents within this of the ball (metres) ...
  double radius = 12.0;
  // ... last seen this many cycles ago or more are worth a look.
  int min_pos_count = 3;
  // Look-target weight of each such opponent (ViewControl: the ball weighs
  // 4, a nearby opponent 1.5, each times 1 + its staleness).
  double weight = 10.0;
  // A possession starts when the ball is kickable after this many cycles
  // without it (a dribble's kicks and dashes stay one possession).
  int reset_cycles = 6;
  // Not with the ball beyond this x (metres, our attack direction): in
  // their penalty area the shot or the last pass comes first.
  double max_ball_x = 36.0;
  // The neck reaches a target within max_neck + half the view width minus
  // this (degrees): farther round, the body turns toward him.
  double neck_margin = 10.0;
};

struct LookFirstStep {
  // Where the holder should face while he keeps the ball (HoldBall's face).
  Vector2D face;
  std::vector<LookTarget> look;
};

class LookFirst {
 public:
  explicit LookFirst(const LookFirstOptions& options = {}) : options_(options) {}

  // Called at every on-ball decision in play (ctx.kickable()): where to
  // face while holding the ball and what to look at this cycle when the
  // holder should look first, else nullopt (and the possession's decision
  // is taken: no look until the next possession). `view_half` is half the
  // width of the next see's view cone (degrees).
  std::optional<LookFirstStep> Step(const DecisionContext& ctx, double view_half);

 private:
  LookFirstOptions options_;
  int last_cycle_ = -1000;  // the last on-ball decision's cycle
  int looks_ = 0;
  bool decided_ = false;  // the possession's first decision was taken
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_LOOK_FIRST_H_
