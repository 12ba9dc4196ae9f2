// DefensiveAssigner: which opponent each of our field players marks while
// they have the ball, and where the marker stands.
//
// The interface assigns from the world and our formation homes; the
// default ProximityAssigner takes the opponents in danger order (closest to
// our goal first) and gives each the nearest still-free field player
// (home-to-opponent distance, gated by max_assign_dist), never the ball
// chaser or the goalie -- the "Proximity" baseline of the OMAM notes
// (algorithms.md §4); OMAM plugs in behind the same interface. The mark
// spot is `mark_dist` from the opponent toward the bisector of its
// directions to our goal and to the ball (goal-side and on the pass lane).
// When the ball is wide near our by-line, zones are covered first: the
// cut-back zone in front of the penalty spot and the far post, each by the
// nearest free field player (the goals against helios-base came from
// cut-backs into 6-20 m). Immutable; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_
#define SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_

#include <array>
#include <optional>
#include <vector>

#include "service/geom/vector2d.h"
#include "service/params/server_param.h"
#include "service/world/world_state.h"

namespace ss2d {

// homes[unum] for unum 1..11 (index 0 unused).
using TeamHomes = std::array<Vector2D, 12>;

struct MarkAssignment {
  // Index into WorldState::opponents per unum (1..11), -1 = none.
  std::array<int, 12> opponent{};
  // Covers a zone (no opponent) per unum.
  std::array<bool, 12> zone{};
  // Where the marker stands.
  std::array<Vector2D, 12> spot{};
};

class DefensiveAssigner {
 public:
  virtual ~DefensiveAssigner() = default;
  // `chaser_unum`: our player going for the ball (excluded; 0 = none).
  virtual MarkAssignment Assign(const WorldState& w, const TeamHomes& homes, int chaser_unum,
                                const ServerParam& sp) const = 0;
};

struct ProximityAssignerOptions {
  // Opponents farther up than this from our goal line are not marked
  // (metres of x from our goal line: 60 = up to 7.5 m past halfway).
  double max_mark_x_from_goal = 55.0;
  // A player is not sent farther than this from its home (metres).
  double max_assign_dist = 15.0;
  // Goal-side distance from the opponent (metres).
  double mark_dist = 1.8;
  // Unums that never mark (forwards stay up; 0 entries ignored).
  std::array<int, 3> free_unums = {9, 10, 11};
  // Mark-spot direction: unit(goal - opp) + ball_side_weight * unit(ball -
  // opp), so the marker is goal-side and on the lane of a pass to it (0 =
  // straight toward the goal centre, as in m1-v6: the receivers of the
  // cut-backs shot with a marker 1-3 m goal-side of them).
  double ball_side_weight = 1.0;
  // Zones while the ball is wide near our by-line: ball x below
  // zone_ball_x and |y| above zone_ball_abs_y (our frame, metres).
  bool cover_zones = true;
  double zone_ball_x = -34.0;
  double zone_ball_abs_y = 9.0;
  // Cut-back zone: x, and y = ball.y * cutback_y_share (toward the ball),
  // |y| at most cutback_max_abs_y. (The cut-backs of v6a/v6b went from
  // the by-line at |y| 24-26 to receivers at (-43.5, +-12.5).)
  double cutback_x = -43.5;
  double cutback_y_share = 0.5;
  double cutback_max_abs_y = 12.5;
  // Far post zone: x, and |y| on the side away from the ball.
  double far_post_x = -49.0;
  double far_post_abs_y = 4.0;
  // A zone with an opponent within this of it is covered by marking
  // that opponent instead (metres).
  double zone_taken_dist = 3.0;
  // A player is not sent farther than this to a zone (metres).
  double max_zone_dist = 25.0;
  // Channel guard (ChannelGuard): while they have the ball in our half
  // (ball x <= channel_max_ball_x), each side back (4 on the y < 0 side,
  // 5 on y > 0) stands channel_goal_side_dist nearer our by-line and
  // channel_inside_dist nearer the middle than the deepest opponent in his
  // channel: |y| >= channel_min_abs_y on his side, within
  // channel_ahead_of_line of our back line (x <= line + that), not on the
  // ball (2 m), and no more than channel_max_dist from the side back's
  // home. Session 21 (three controls of 10 matches, /tmp scripts over the
  // .rcg): helios-base reached our by-line corner 9-10 times a match,
  // 4-5 of them by a pass from x -17..-19 in the wide lane to a winger
  // who was already at x -31, |y| 26 when the ball was kicked, 2-4 m
  // nearer our goal than our nearest defender (mostly the side back 4 or
  // 5, 6 m away); those possessions scored 9-13 of a run's 19-25 goals.
  // Beyond the pitch = off.
  double channel_min_abs_y = 1000.0;
  double channel_ahead_of_line = 6.0;
  double channel_max_ball_x = 0.0;
  double channel_goal_side_dist = 2.0;
  double channel_inside_dist = 1.0;
  double channel_max_dist = 15.0;
  // While the side back of a side is our ball chaser, the centre back of
  // that side (2 for y < 0, 3 for y > 0) guards the channel in his place.
  // Session 21 (rules_channel, 10 matches): at 23 of helios-base's 51
  // passes into our corner the side back was chasing the passer.
  bool channel_centre_back_covers = false;
  // The channels are guarded at their kick-ins too (spots kept 9.15 m
  // from the ball): in session 21's first runs 15-30 of 48-77 passes into
  // our corner (10 matches each) were kick-ins.
  bool channel_at_kick_ins = false;
};

class ProximityAssigner : public DefensiveAssigner {
 public:
  explicit ProximityAssigner(const ProximityAssignerOptions& options = {}) : options_(options) {}
  MarkAssignment Assign(const WorldState& w, const TeamHomes& homes, int chaser_unum,
                        const ServerParam& sp) const override;

  // The zones to cover for the ball at `ball` (empty unless it is wide
  // near our by-line), most important first.
  std::vector<Vector2D> Zones(const Vector2D& ball) const;

 private:
  ProximityAssignerOptions options_;
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_TEAM_DEFENSIVE_ASSIGNER_H_
