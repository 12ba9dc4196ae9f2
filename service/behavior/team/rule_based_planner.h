// RuleBasedOnBallPlanner: the on-ball decision without a search.
//
// In order: shoot when a shot at some point of the goal mouth beats every
// opponent (goalie included, catch area) by `shot_margin` cycles; else
// the best safe pass (direct, leading, or -- through_pass_* -- into the space
// ahead of an onside receiver; receiver's intercept before every
// opponent's by `pass_margin` cycles, from the physics InterceptEstimator)
// or forward dribble (dashes at the power the StaminaPolicy leaves for
// them; pressed, optionally a dribble away -- escape_dribble_min_x),
// whichever gains more by a simple field value; else
// hold when nobody presses; else (optionally, pressed_pass_margin) a pass
// at a smaller margin; else (optionally, pressed_shot_dist) a shot at any
// margin near their goal; else clear: toward a teammate who reaches the
// ball first when there is one, else away from the opponents. Pressed (an
// opponent about to reach the ball), every kick is a single kick. All
// reach times come from the InterceptEstimator on the kicked ball.
// Stateless apart from options; thread-safe in practice (const use).
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_RULE_BASED_PLANNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_RULE_BASED_PLANNER_H_

#include <optional>

#include "service/behavior/skills/stamina_policy.h"
#include "service/behavior/team/on_ball_planner.h"

namespace ss2d {

struct RuleBasedPlannerOptions {
  // Shots: from within this of the goal centre, at these many points
  // across the mouth, this far inside the posts, at the fastest speed.
  double shoot_max_dist = 25.0;
  int shoot_points = 9;
  double shoot_post_inset = 0.8;
  int shot_margin = 1;  // cycles the ball must beat every opponent by
  // Passes: receivers within [min, max] metres; lead points this far
  // ahead/aside; ball arrives at this speed (HB: ~1.5 after the
  // receiver's trap; lower is easier to control).
  double pass_min_dist = 4.0;
  double pass_max_dist = 35.0;
  double lead_dist = 4.0;
  double pass_end_speed = 1.3;
  int pass_margin = 1;
  // The margin on the perception world model (opponents out of view are
  // missing, seen ones are noisy): under perception we lost the ball on
  // 55 % of our kicks to another player in the first matches, 48 % on
  // fullstate.
  int perception_pass_margin = 2;
  // Teammates seen longer ago than this are not passed to (cycles).
  int max_receiver_pos_count = 5;
  // Opponents' reach is shortened by this share of their pos_count (the
  // stale picture may hide how close they are).
  double opponent_staleness_factor = 0.5;
  // Dribbles: dash directions (relative to the goal direction, degrees),
  // dash counts, trap margin (share of kickable_margin ahead of the body).
  int dribble_min_dash = 3;
  int dribble_max_dash = 8;
  double dribble_trap_factor = 0.3;
  int dribble_margin = 1;
  // Escape dribbles: with the ball at x >= this, an opponent within
  // hold_safe_dist of it and no forward dribble safe, also try dribbling
  // away from the goal direction (+-110, +-145 and 180 degrees off it)
  // before passing up the dribble: pressed with nothing safe, the rules
  // clear the ball (session 15: 82 clear decisions a match, 33 of them with
  // an opponent within 1 m; 31 of our 55 possessions a match ended in a
  // clear). Beyond the pitch = off.
  double escape_dribble_min_x = 60.0;
  // Field value: x progress plus closeness to the goal; a pass must beat
  // a dribble by this (metres of value) -- dribbles keep the ball.
  double pass_over_dribble = 2.0;
  // Hold when no opponent is within this (metres) and nothing else works.
  double hold_safe_dist = 5.0;
  // Clear: kick at full speed in the direction (within +-clear_half_angle
  // of +x) farthest from the opponents (see clear_teammate_first_bonus).
  double clear_half_angle = 75.0;
  // Pressure: when the fastest opponent (staleness-adjusted) reaches the
  // ball we hold within this many cycles, every kick of the decision is a
  // single kick (the opponent gets to the ball between the kicks of a 2-3
  // kick plan); within the second, at most two kicks. 0 and 0 = always up
  // to three kicks. Alone it moved nothing measurable (session 8: 0-48 in
  // 6 matches): the clears stolen at our feet were mostly one kick already.
  int one_kick_pressure_cycles = 1;
  int two_kick_pressure_cycles = 2;
  // Clear: a direction in which a teammate (seen within
  // max_receiver_pos_count) reaches the ball before every opponent scores
  // this much more (a long ball to our own man instead of away from
  // theirs; session 8: 5.85 goals against a match over 20 matches, 7.25
  // before). 0 = off.
  double clear_teammate_first_bonus = 10.0;
  // Pressed with nothing safe, hold the ball (HoldBall keeps it away from
  // the nearest opponent while teammates get open) instead of clearing it
  // when the ball is at x >= this (our frame). Clears under pressure: 322
  // of 6 matches' on-ball decisions had an opponent within 2 m, and most of
  // those balls went straight to him. Beyond the pitch (the default) = off.
  double pressed_hold_min_x = 60.0;
  // Clear: also try each direction at this share of the fastest speed (a
  // shorter ball our man reaches first). 0 = the fastest speed only.
  double clear_slow_share = 0.0;
  // Passes: also try each point with the ball arriving at this speed (a
  // harder pass that leaves the opponents less time). 0 = off.
  double pass_fast_end_speed = 0.0;
  // Clear: directions this far apart (degrees, at least 1).
  double clear_angle_step = 15.0;
  // Clear: a ball out of play within 30 cycles (over a touch line or, when
  // this is on, their goal line) scores as if the fastest opponent reached
  // it in this many cycles -- the restart is theirs. 0 = off: only the
  // touch line counts as out, and an out ball, which no opponent reaches,
  // scores the full 30 less 5, above nearly every clear that stays in
  // (session 15, 24 matches: 4.2 kick-ins and 2.9 goal kicks a match for
  // helios-base came from our clears).
  int clear_out_cycles = 0;
  // Passes from a ball at x >= attack_pass_min_x need only
  // attack_pass_margin cycles (when that is less than the margin above):
  // at their by-line a lost ball is far from our goal, and holding there
  // loses it anyway (session 11: with the front in the box, 483 holds in
  // 3 matches at x >= 45, a teammate within 20 m in each, every pass
  // through the packed box short of the margin). Beyond the pitch = off:
  // at 36 and 0, 10 matches conceded 4.00 and shot 0.9 times a match
  // (main: 3.50 and 1.5); the passes stayed short of margin 0 too. 36,
  // with the forwards in their box (DynamicFormationOptions::
  // attack_support_min_ball_x), is the default since session 21.
  double attack_pass_min_x = 36.0;
  int attack_pass_margin = 0;
  // Field value: this much per degree of the angle their goal mouth spans
  // from the ball (about 65 at the penalty spot, 30 at 25 m out in the
  // middle, under 10 at the by-line). agent2d's value alone is all but
  // indifferent between the by-line and the edge of the box, and our
  // dribbles ran to the by-line (session 11: 583 holds 20-25 m from the
  // goal in 10 matches, none a shot). 0 = off: at 0.3, 10 matches
  // conceded 3.80 and shot 0.4 times a match (main beside it: 5.10, 0.9).
  double goal_angle_weight = 0.0;
  // Through passes: also aim at points this far ahead of each receiver
  // (every through_pass_move_step metres up to through_pass_max_move),
  // through_pass_angles directions within +-through_pass_half_angle of the
  // receiver's line to their goal. The point may lie beyond their offside
  // line (only the receiver's position at the kick counts) when the
  // receiver is at least through_pass_onside_margin metres onside. The
  // other pass points stay onside. 0 = off: at 15 (session 12,
  // rules_through), 4 matches conceded 8.25 a match (main beside it: 4.10)
  // and lost 17.0 passes a match as free balls (main: 11.6).
  double through_pass_max_move = 0.0;
  double through_pass_move_step = 5.0;
  double through_pass_half_angle = 30.0;
  int through_pass_angles = 3;
  double through_pass_onside_margin = 1.0;
  // Pressed with nothing safe (no shot, pass or dribble, an opponent
  // within hold_safe_dist), pass to the teammate with the best pass at
  // this margin (cycles; may be negative) before clearing. A clear is
  // mostly a ball for them: over 9 matches with each line at helios-base's
  // depth (session 16), 30 of our 51 possessions a match ended in a clear
  // (15.3 stolen at our feet, 14.7 picked up free). Above the margin of
  // the safe pass (the default, 100) = off.
  int pressed_pass_margin = 100;
  // Dribbles from a ball at x >= attack_dribble_min_x need only
  // attack_dribble_margin cycles over the dribble (instead of
  // dribble_margin): near their goal a lost dribble is far from ours, and
  // the holder at their by-line corner held instead (session 17, 10
  // matches: 90 holds of 16 cycles each within 25 m of their goal, none
  // with an opponent within 5 m, 3 shots in all). Beyond the pitch = off.
  double attack_dribble_min_x = 60.0;
  int attack_dribble_margin = 0;
  // Passes from a ball at x <= defence_pass_max_x need at least
  // defence_pass_margin cycles (when that is more than the margin above):
  // near our goal a lost pass is a shot. Session 18: of the 15 goals
  // against in 10 matches of the default, 9 came within 14 of their kicks
  // after our last touch at x < -28 (5 passes, 4 clears; one pass from
  // x -50.9, two of their kicks before the goal). At -30 and 4 (the
  // default since session 18) two runs of 10 matches conceded 1.80 and 1.50
  // (0-33, W/D/L 0/5/15) against 2.77 (1-83 over 30) for the default
  // before, run the same afternoon. Behind our goal line = off.
  double defence_pass_max_x = -30.0;
  int defence_pass_margin = 4;
  // Pressed with nothing safe within this distance of their goal centre,
  // shoot (at the point of the mouth with the largest margin, whatever it
  // is) instead of clearing: a blocked shot there is no worse than a clear
  // over their goal line. Session 18, with the dribbles at margin -1 from
  // x 36 (rules_attack_dribble): 44 clears from within 16 m of their goal
  // in 10 matches and one shot. 0 = off. 18 with attack_staleness_* below
  // is the default since session 22 (rules_attack_fresh_shot: 11 goals in
  // 30 matches, 2.27 conceded a match; the other 70 of that day 0.24
  // goals and 2.29 conceded a match; see docs/TEAM.md).
  double pressed_shot_dist = 18.0;
  // With the ball at x >= attack_staleness_min_x, opponents' reach is
  // shortened by attack_staleness_factor (instead of
  // opponent_staleness_factor) times their pos_count: near their goal
  // the holder looks at the ball and the goal, the opponents behind him
  // are 3-10 cycles old, and at 0.5 a cycle they reach every pass into
  // their box (session 22, ctl1: the ball in their box after our kick 30
  // cycles a match, theirs in ours 85, with as much of the ball within 30
  // m of the goal each). Beyond the pitch = off; 25 and 0 (with
  // pressed_shot_dist 18) are the default since session 22.
  double attack_staleness_min_x = 25.0;
  double attack_staleness_factor = 0.0;
  // A pass whose receive point is within shoot_max_dist of their goal and
  // from where the receiver would have a shot that beats every opponent by
  // shot_margin (opponents given pass_shot_lead_share of the pass's cycles,
  // plus one for the receiver's control, to move first) scores
  // pass_shot_bonus more: the one-step planner otherwise values a pass only
  // by where it lands, and near their box a dribble forward beats the square
  // pass to a free forward (session 22: 3.3 of our passes a match in their
  // third, helios-base's 18-20; 1.3 shots a match against 3.7). 0 = off.
  // Session 23, replayed open-loop over one match of the default at 15: it
  // changed none of 741 on-ball decisions (no pass the margins allow
  // reached a teammate with a shot).
  double pass_shot_bonus = 0.0;
  double pass_shot_lead_share = 0.5;
  // Passes must beat their goalie (an opponent seen as the goalie; his
  // catch area counts in his penalty area) by this many cycles more than
  // the margin above: at their by-line our holder passed to the near post
  // where their goalie stood, seen that cycle (session 24, 20 matches of
  // the default: 22 of our passes from x > 36 were his catch, the holder at
  // (51, +-20), the goalie at (51.2, +-6.5), at margin 0). 0 = off.
  int goalie_pass_margin = 0;
  // A pass received wide (|y| >= wing_min_abs_y, x in [wing_min_x,
  // wing_max_x]) with the touch-line lane ahead of it open -- no opponent
  // within wing_lane_half_width of the line from the receive point
  // wing_lane_length metres toward their by-line, nor 2 m behind it --
  // scores wing_pass_bonus more: every one of our goals in session 26's
  // first run (14 in 10 matches) came from a winger's dribble down the
  // touch line into their by-line corner (4.5 such possessions a match),
  // and the field value is indifferent between a ball out wide and one in
  // the centre at the same x. 0 = off.
  double wing_pass_bonus = 0.0;
  double wing_min_abs_y = 20.0;
  double wing_min_x = -20.0;
  double wing_max_x = 30.0;
  double wing_lane_length = 15.0;
  double wing_lane_half_width = 5.0;
  // A dribble whose end point is out wide with the lane ahead of it open
  // (the wing_* options above) scores this much more, and while the
  // holder's own lane is open his passes get no wing_pass_bonus: the
  // winger runs down the line instead of passing along it. Session 26
  // (wp1, wing_pass_bonus 20 alone): 34 receptions out wide a match
  // (24-35 in three runs of the default), the receiver passing on at once
  // (his carry p50 0.2 m; 1.2-2.3 in the default's runs), 2.7 of them a
  // match at x 36 in the same possession (2.4-3.1). 0 = off.
  double wing_dribble_bonus = 0.0;
  // wing_pass_bonus only for passes from a ball more central than this
  // (|y| below it, metres): a switch out to the wing, not a pass along
  // it. Session 26 (wr1, wing_pass_bonus and wing_dribble_bonus 20 from
  // x -20): 46 receptions out wide a match, the receiver passing on at
  // once (carry p50 0.1 m), 6-33 in 10 matches. Beyond the pitch = off.
  double wing_pass_max_holder_abs_y = 1000.0;
};

class RuleBasedOnBallPlanner : public OnBallPlanner {
 public:
  // `stamina` sets each dribble's dash power: a tired holder plans (and
  // runs) slower dribbles rather than dash below the stamina floor.
  explicit RuleBasedOnBallPlanner(const RuleBasedPlannerOptions& options = {},
                                  const StaminaPolicy& stamina = StaminaPolicy())
      : options_(options), stamina_(stamina) {}

  const char* name() const override { return "rules"; }
  OnBallAction Plan(const DecisionContext& ctx, const OnBallRequest& request) override;

  // The parts, for tests and for other planners' fallbacks.
  std::optional<OnBallAction> BestShot(const DecisionContext& ctx, int max_kicks) const;
  // The shot from within `max_dist` of their goal centre that beats every
  // opponent by `need_margin` cycles (the largest margin first).
  std::optional<OnBallAction> BestShotAtMargin(const DecisionContext& ctx, int max_kicks,
                                               int need_margin, double max_dist) const;
  std::optional<OnBallAction> BestPass(const DecisionContext& ctx, int max_kicks) const;
  // The best pass that beats every opponent by `need_margin` cycles.
  std::optional<OnBallAction> BestPassAtMargin(const DecisionContext& ctx, int max_kicks,
                                               int need_margin) const;
  std::optional<OnBallAction> BestDribble(const DecisionContext& ctx) const;
  OnBallAction Clear(const DecisionContext& ctx, int max_kicks) const;

  // The value of having the ball at `p` (our frame): agent2d's
  // x + max(0, 40 - distance to their goal), plus goal_angle_weight per
  // degree of their goal mouth seen from `p`.
  double FieldValue(const Vector2D& p, const ServerParam& sp) const;

 private:
  // The fastest first speed the kicker can give along `dir` with up to
  // `max_kicks` kicks.
  double MaxSpeed(const DecisionContext& ctx, double dir, int max_kicks) const;
  // The kicks a decision may take: 1 at set plays, fewer under pressure
  // (one_kick_pressure_cycles / two_kick_pressure_cycles), else 3.
  int KicksAllowed(const DecisionContext& ctx, const OnBallRequest& request) const;
  // Cycles the fastest opponent needs to control a ball kicked from the
  // ball's position with `vel` (staleness-adjusted), and the same for a
  // teammate (InterceptResult::kNever when not reachable).
  int OpponentReach(const DecisionContext& ctx, const Vector2D& vel) const;
  // The same for a ball kicked with `vel` from `from` (the staleness share
  // by from.x); their goalie counts `goalie_head_start` cycles sooner.
  int OpponentReachFrom(const DecisionContext& ctx, const Vector2D& from, const Vector2D& vel,
                        int goalie_head_start = 0) const;
  // The i-th of shoot_points points across their goal mouth, shoot_post_inset
  // inside the posts.
  Vector2D ShootPoint(const ServerParam& sp, int i) const;
  // Whether a receiver with the ball at `from` would have a shot that beats
  // every opponent by shot_margin after they had `head_start` cycles.
  bool OpenShotFrom(const DecisionContext& ctx, const Vector2D& from, int head_start) const;
  // Whether a ball received at `p` is out wide with the touch-line lane
  // toward their by-line open (the wing_* options).
  bool OpenWingLane(const DecisionContext& ctx, const Vector2D& p) const;
  // Cycles the fastest teammate other than the kicker (seen within
  // max_receiver_pos_count) needs for the same ball.
  int TeammateReach(const DecisionContext& ctx, const Vector2D& vel) const;

  RuleBasedPlannerOptions options_;
  StaminaPolicy stamina_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_RULE_BASED_PLANNER_H_
