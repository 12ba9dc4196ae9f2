// DynamicFormation: where each of our players stands without the ball, by
// role, ball position, team phase and play mode (a Delaunay-free dynamic
// formation).
//
// A 4-3-3 by uniform number: 1 goalie; 2,3 centre backs; 4,5 full backs;
// 6 holding midfielder; 7,8 midfielders; 9,11 wingers; 10 centre forward.
// Home = base + ball * share (per role), shifted up in attack and back in
// defence; the back four hold one line that stays goal-side of the ball;
// everyone stays onside (behind the opponents' offside line from
// WorldState, minus a margin), inside the pitch, out of the 9.15 m circle
// of their set plays, and in our half before a kick-off. Positions are in
// our frame. Immutable; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_DYNAMIC_FORMATION_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_DYNAMIC_FORMATION_H_

#include "service/geom/vector2d.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

enum class Role { kGoalie, kCenterBack, kSideBack, kDefensiveMid, kMidfielder, kWing, kForward };

// Who has the ball, as the team sees it.
enum class TeamPhase {
  kAttack,     // we control it or reach it first
  kDefend,     // they do
  kContested,  // nobody clearly
};

struct DynamicFormationOptions {
  // Share of the ball's x / y added to the base position, per line
  // (defenders follow the ball less, forwards more; HB's 4-3-3 .conf
  // formations move about this much).
  double back_x_share = 0.5;
  double mid_x_share = 0.6;
  double front_x_share = 0.55;
  double y_share = 0.35;
  // Forward shift in attack and backward shift in defence (metres).
  double attack_shift = 6.0;
  double defend_shift = 4.0;
  // The back line stays at least this far behind the ball (metres) when
  // the ball is in our half or they attack; never deeper than
  // min_back_line_x, never above max_back_line_x.
  double line_behind_ball = 6.0;
  // ... and at most this far behind it (a compact block that steps up:
  // without it the line sat at min_back_line_x whenever the ball was in
  // our half and helios dribbled into the 20 m in front of it).
  double max_line_gap = 15.0;
  // The step-up never takes the line above this x (metres).
  double max_step_up_line_x = -15.0;
  double min_back_line_x = -44.0;
  double max_back_line_x = 5.0;
  // Onside: this far behind the offside line (metres).
  double offside_margin = 0.8;
  // Inside the pitch by this much (metres).
  double pitch_inset = 1.5;
  // Their set plays: outside this distance from the ball (9.15 + 0.5).
  double set_play_clear_dist = 9.65;
  // Their goal kick: stay out of their penalty area by this margin.
  double goal_kick_margin = 1.0;
  // Kick-off: everyone at least this far outside the centre circle, in
  // our half by kickoff_half_margin.
  double circle_margin = 1.0;
  double kickoff_half_margin = 0.5;
  // The holding midfielder (6) and the midfielders (7, 8) stand at least
  // this far in front of the back line (metres), wherever the ball is (the
  // edge of the box is where helios shoots its cut-backs from, match 8:
  // the whole team stood at x -42..-47 in the box): without it the holding
  // midfielder's home fell behind the back line while they attacked (ball
  // x -26.6: DM -45.0, line -41.6) and their receivers stood free between
  // the lines (match 8). 0 = off. Session 14: 5 and 9 with the narrowing
  // below and no man marking (StrategyConfig::mark_in_defence) took
  // helios-base's shots from 6.0 to 3.6 a match and the goals against from
  // 3.00 to 2.62 (8 matches each; the old defence: 8.2 and 3.88); those
  // are the defaults since.
  double holding_mid_gap = 5.0;
  double mid_gap = 9.0;
  // Attack support: while we attack with the ball at x >= this, the
  // forwards and wingers stand at least level with the ball plus
  // attack_front_ahead (never beyond attack_front_max_x), the midfielders
  // at ball + attack_mid_ahead (<= attack_mid_max_x), the holding
  // midfielder at ball + attack_dm_ahead (<= attack_dm_max_x); onside
  // still rules. helios-base's formation (one table for every phase) has
  // its forwards about level with the ball up to x 40 and at 45-48 in the
  // box when the ball is at the by-line, its offensive halves 5-13 m and
  // its defensive half 14-25 m behind it; ours stood 10-15 m deeper, and
  // our winger at the by-line had nobody within 20 m (session 11: 351
  // holds there in 10 matches). Beyond the pitch = off: at 0, 10 matches
  // conceded 4.80 beside main's 3.50 and shot 1.0 times a match (1.5);
  // with the forwards only (and crosses), 3.90 and 1.1. The default since
  // session 21 is session 17's rules_box_front: from x 36, the forwards
  // only (the midfield lines, at -100, stay where they are), with
  // RuleBasedPlannerOptions::attack_pass_min_x 36: over 80 matches
  // (sessions 17-21) it scored 12 goals and conceded 2.35 a match, the
  // default before it 2 goals and 2.35 over 80 (sessions 19-21;
  // strategies/rules_s20.textproto keeps that one).
  double attack_support_min_ball_x = 36.0;
  double attack_front_ahead = 0.0;
  double attack_front_max_x = 47.0;
  double attack_mid_ahead = -100.0;
  double attack_mid_max_x = 40.0;
  double attack_dm_ahead = -100.0;
  double attack_dm_max_x = 27.0;
  // Narrowing: the base y of the back four (and of the midfielders 6-8) is
  // scaled by a factor that is 1 with the ball at x >= narrow_start_x and
  // back_narrow_min (mid_narrow_min) with the ball at x <= narrow_full_x,
  // linear between (our frame). helios-base's back four stands 22 m wide
  // with the ball at x < -37.5 and 31 m at x -22..-8; ours stood 34-36 m
  // wide wherever the ball was (session 14, /tmp script over the .rcg),
  // and with our gk and back four behind helios-base's midfield and
  // forwards the team conceded 6.75 a match against 2.00 with helios-base's
  // back four. 1 = off. The narrowed back four without man marking
  // conceded 3.50 there (4 matches). Default since session 14.
  double back_narrow_min = 0.55;
  double mid_narrow_min = 0.7;
  double narrow_start_x = 0.0;
  double narrow_full_x = -36.0;
  // Base x of each line with the ball at the centre spot (metres, our
  // frame; the y of every role comes from Base()): the back line
  // (BackLineX; the side backs stand 1 m above it), the holding
  // midfielder, the midfielders, the wingers and the centre forward. The
  // defaults are Base()'s, the formation of the first sessions, with which
  // each line stood 6-11 m deeper than helios-base's wherever the ball was
  // outside our third (session 16, a least-squares fit of each player's x
  // on the ball's x in play_on over the .rcg: helios-base against itself,
  // 2 matches: centre backs -17.8 + 0.47 bx, holding midfielder -7.3 +
  // 0.60 bx, midfielders -1.4 + 0.60 bx, front three +9.5..+11.4 + 0.60
  // bx; ours against it, 10 matches: -21.0 + 0.36, -14.5 + 0.44, -8.4 +
  // 0.49, -0.1..+1.2 + 0.64).
  double back_line_base_x = -36.0;
  double holding_mid_base_x = -25.0;
  double mid_base_x = -15.0;
  double wing_base_x = -3.0;
  double forward_base_x = -1.0;
};

class DynamicFormation {
 public:
  explicit DynamicFormation(const DynamicFormationOptions& options = {}) : options_(options) {}

  static Role RoleOf(int unum);
  // The position with the ball at the centre spot.
  static Vector2D Base(int unum);

  // Home position of `unum` for the world's ball and play mode.
  Vector2D Home(int unum, const WorldState& w, TeamPhase phase, const ServerParam& sp) const {
    return Home(unum, w, w.ball.pos, phase, sp);
  }
  // The same with the shape taken from `ball` instead of the world's ball
  // (a strategy may place the team for where the ball will be controlled);
  // the set-play distance is still kept from the world's ball.
  Vector2D Home(int unum, const WorldState& w, const Vector2D& ball, TeamPhase phase,
                const ServerParam& sp) const;

  // The back four's line x (before the side backs' +1 m) for the world's
  // ball (or `ball`) and `phase`.
  double BackLineX(const WorldState& w, TeamPhase phase) const {
    return BackLineX(w.ball.pos, phase);
  }
  double BackLineX(const Vector2D& ball, TeamPhase phase) const;

  // The `move` target before a kick-off; `our_kickoff` puts the kick-off
  // taker (kKickOffTaker) at the ball and a receiver near it.
  Vector2D KickOffPosition(int unum, bool our_kickoff, const ServerParam& sp) const;

  // `p` moved out of the circle of radius `r` around `center` (radially).
  static Vector2D OutsideCircle(const Vector2D& p, const Vector2D& center, double r);

  static constexpr int kKickOffTaker = 10;

  const DynamicFormationOptions& options() const { return options_; }

 private:
  DynamicFormationOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_DYNAMIC_FORMATION_H_
