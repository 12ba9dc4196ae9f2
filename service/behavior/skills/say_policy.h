// SayPolicy: what to `say` this cycle so teammates hear the ball.
//
// When self kicks, it says the ball with its velocity right after the kick
// (a pass message with receiver and target for passes); otherwise, when it
// sees the ball well (seen this cycle, within max_ball_dist) and no
// teammate it knows is nearer the ball, it says the ball state and its own
// distance to the ball (how good the estimate is); on opponent-report
// cycles (SayOptions::opponent_interval) it says opponents it sees instead;
// while a teammate has the ball at his feet, a player near the ball says
// where it is (SayOptions::self_report_dist), so the holder knows whom he
// can pass to (and, with self_report_near_ball, the opponents around the
// ball, also while a teammate receives it). DecideAttention chooses whom
// to listen to (attentionto): the teammate at the ball, so his pass
// message gets through the others'. Listeners (PerceptionWorldModel)
// advance a heard state by one step and intersect it with their own see
// (BallTracker::OnHeard). Messages come from the perception say codec
// (EncodeSay). Pure function; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_

#include <optional>
#include <string>

#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct SayOptions {
  // Say the seen ball only within this distance (metres; the ball's
  // distance noise grows with distance, about 10 % at 20 m).
  double max_ball_dist = 20.0;
  // Every n-th cycle at most when not kicking (each listener hears one
  // teammate message per cycle, hear_max = 1).
  int interval = 1;
  // Opponent reports: on the cycles that are a multiple of this, a player
  // who is not kicking says (instead of the ball) up to three opponents it
  // saw this cycle with their numbers, within opponent_max_dist of self,
  // the nearest to our goal first -- unless the ball is within
  // opponent_quiet_ball_dist of a player of ours (a kick, and its pass
  // message, may come). 0 = off. Every listener hears one of the cycle's
  // messages, chosen at random by the server. (Session 10, 10 matches each
  // against helios-base: our defenders' opponents within 15 m with no
  // estimate within 5 m 23 % -> 9 %, 3.70 conceded a match against 5.40:
  // docs/TEAM.md "Session 10".)
  int opponent_interval = 2;
  double opponent_max_dist = 30.0;
  double opponent_quiet_ball_dist = 2.0;
  // Self reports: while a teammate (seen within 2 cycles) is within
  // opponent_quiet_ball_dist of the ball and self, not kicking, is farther
  // from it than that but within this distance, say the 's' message (own
  // position and up to two numbered opponents seen this cycle, the
  // nearest to self first) instead of keeping quiet. helios-base appends
  // its own position to its messages within 35 m of the ball (saySelf).
  // 0 = off. Every listener hears one teammate message a cycle, at random
  // unless it attends to the sender: use with attend_ball_holder, or the
  // holder's pass message is lost among the reports. (Session 17, with
  // attend_ball_holder, 20 matches against helios-base: the holder in
  // midfield knew 5.1 of the 7.5 teammates within 35 m instead of 3.0;
  // 0-29 (1.45 a match) against 2.30 without: docs/TEAM.md "Session 17".)
  double self_report_dist = 35.0;
  // Attend to (attentionto our N) the teammate nearest the ball, seen
  // within 3 cycles, while he is within opponent_quiet_ball_dist of it and
  // nearer than self; otherwise attention off (hear at random).
  bool attend_ball_holder = true;
  // Self reports for the holder: the two opponents named are those seen
  // nearest the ball (the holder's own surroundings) instead of nearest
  // self, and the report is also said while a teammate (not self) is our
  // first to a ball no opponent reaches before him, the opponents nearest
  // where he receives it -- unless self would say the ball (seen now,
  // within max_ball_dist, no teammate nearer it). (Session 33, session
  // 32's c3 traces: of the opponents within 10 m of the ball whom our
  // holder had not seen for 3+ cycles, a teammate within 35 m saw 97 % the
  // cycle before; one report heard at random would name 51 % of them
  // this way, 26 % as the nearest to the reporter. In matches against
  // helios-base: 0.22 such opponents at the holder's decisions instead of
  // 0.29, and -1.30 +- 0.32 a match over 27 against the same day's
  // default's -1.07 +- 0.27 over 30: docs/TEAM.md "Session 33".)
  bool self_report_near_ball = false;
};

// What self did with the ball this cycle, if anything.
struct KickReport {
  Vector2D ball_vel_after;
  // A pass: receiver unum (0 for none) and target.
  int receiver = 0;
  Vector2D target;
};

// The uniform number to attend to (0: attention off) by
// SayOptions::attend_ball_holder; nullopt when that is off.
std::optional<int> DecideAttention(const DecisionContext& ctx, const SayOptions& options = {});

std::optional<std::string> DecideSay(const DecisionContext& ctx,
                                     const std::optional<KickReport>& kick,
                                     const SayOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_SAY_POLICY_H_
