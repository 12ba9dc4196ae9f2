// ViewControl: where to turn the neck and which view width to use, so the
// next `see` shows what the plan needs.
//
// Targets (the ball, the plan's receiver, nearby opponents and teammates)
// carry a weight; a target's worth is weight * (1 + its staleness in
// cycles, capped). Over neck angles in [min_neck, max_neck] (relative to
// the body after this cycle's turn) the one whose view cone (half of the
// view width, minus a margin) holds the most worth wins; the ball is
// always kept in view when it is close. The view is narrow when the ball
// is close (one see per cycle in synch mode, 60 deg) and normal otherwise
// (every second cycle, 120 deg); with contest_narrow_dist set, also narrow
// while the ball is contested within that distance (a player of either team
// within contest_player_dist of it), so a kick there is seen the next
// cycle. With feel_ball_dist set, a ball that will be within that distance
// next cycle (inside the server's visible_distance, so it is in every see
// whatever the neck) need not be in the cone; with ball_glance_cycles set,
// neither need a ball seen that recently which nobody else can kick before
// the next see. The neck is then free for the stalest players (session 9:
// 64 of 81 dribbles lost as free balls had gone to an opponent the
// dribbler's world had nobody within 4 m of). With scan_weight set, every
// 10-degree direction around the player is also a target of that weight
// whose staleness is the cycles since the cone last covered it. Stateful
// (the last change_view sent and the scan memory); one per player; not
// thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_VIEW_CONTROL_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_VIEW_CONTROL_H_

#include <array>
#include <optional>
#include <vector>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct LookTarget {
  Vector2D pos;
  double weight = 1.0;
  int staleness = 0;  // cycles since last seen
};

struct ViewOptions {
  // Narrow view when the ball is closer than this (metres; HB uses narrow
  // in close play and normal otherwise).
  double narrow_ball_dist = 12.0;
  // Weights: ball, extra (plan) targets are given by the caller, nearby
  // opponents / teammates, within these radii.
  double ball_weight = 4.0;
  double opponent_weight = 1.5;
  double opponent_radius = 20.0;
  double teammate_weight = 0.6;
  double teammate_radius = 30.0;
  // The ball must stay in the cone when closer than this (metres).
  double keep_ball_dist = 30.0;
  // Staleness cap (cycles) and cone margin (degrees; objects at the cone's
  // edge may be cut off by the noisy direction).
  int max_staleness = 10;
  double cone_margin = 5.0;
  double neck_step = 10.0;
  // Re-send the view width this often even when unchanged (cycles).
  int resend_view_cycles = 50;
  // Also narrow when the ball's reach point (where the first player of
  // either team gets it) is closer than this (metres) and some player is
  // within contest_player_dist of the ball (0: off; helios-base: 20 / 5).
  double contest_narrow_dist = 0.0;
  double contest_player_dist = 5.0;
  // The ball need not be in the view cone when its next position is within
  // this of the eye's next position (metres; keep it below the server's
  // visible_distance, 3 m, by the movement noise). 0 = always keep it.
  // (Session 9, with the glance below: docs/TEAM.md "Session 9".)
  double feel_ball_dist = 2.5;
  // Weight of each unscanned 10-degree direction (a target scan_dist
  // metres out). 0 = off.
  double scan_weight = 0.0;
  double scan_dist = 10.0;
  // The ball need not be in the cone for one see when it was seen within
  // the last ball_glance_cycles cycles (its pos_count below this) and no
  // other player is within glance_free_dist of its next position (nobody
  // can kick it meanwhile). 1: a ball seen this cycle (helios-base's
  // Neck_TurnToBallOrScan(0)); 0 = off.
  int ball_glance_cycles = 1;
  double glance_free_dist = 2.0;
  // ... that check only while the ball is within this of the eye (metres):
  // farther, glance even when somebody may kick it (helios-base's
  // off-ball neck does).
  double glance_check_dist = 15.0;
  // The staleness of a nearby opponent or teammate counts up to this
  // (cycles; max_staleness caps it too). 0: players weigh as if seen this
  // cycle, the ball and the plan's targets keep their staleness.
  int player_max_staleness = 10;
};

class ViewControl {
 public:
  explicit ViewControl(const ViewOptions& options = {}) : options_(options) {}

  // Fills out->turn_neck and (when it changes) out->change_view, given the
  // body command already chosen and extra targets of the plan. When the
  // body kicks, `kicked_ball_vel` (if given) is the ball's velocity after
  // the kick: a kick that keeps the ball at the feet (HoldBall) leaves the
  // neck as free as no kick does; without it every kick keeps the ball in
  // view.
  void Apply(const DecisionContext& ctx, const std::vector<LookTarget>& extra, PlayerCommands* out,
             const std::optional<Vector2D>& kicked_ball_vel = std::nullopt);

  // The view width for this situation.
  ViewWidthCmd ChooseWidth(const DecisionContext& ctx) const;

  // Cycles since the view cone last covered global direction `deg`
  // (kScanBins bins; a large value when never).
  int ScanStaleness(double deg, int cycle) const;

  static constexpr int kScanBins = 36;

 private:
  int ScanBin(double deg) const;

  std::array<int, kScanBins> scanned_{};  // cycle + 1 of the last look; 0 = never
  ViewOptions options_;
  bool sent_ = false;
  ViewWidthCmd last_ = ViewWidthCmd::kNormal;
  int last_sent_cycle_ = 0;
};

// Half the view cone of `w` in degrees (narrow 30, normal 60, wide 90).
double ViewHalfAngle(ViewWidthCmd w);

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_VIEW_CONTROL_H_
