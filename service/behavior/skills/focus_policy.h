// FocusPolicy: where to put the v18 focus point for the next see.
//
// rcssserver quantizes a seen distance against the focus point F too:
//   reported = Quantize(d - ((f - Q(f)) + (d - Q(d))) / 2, 0.1),
// d = distance to the observer, f = distance to F, Q the log-space
// rounding (5 % steps for the ball). With F on the ball, f is small and so
// is f - Q(f): the ball's distance error is halved (about +-2.5 % instead
// of +-5 %), and the perception ball filter (BallTracker) narrows it
// further. So the focus goes to where the ball will be at the next see,
// seen from where we will be, within the focus limits (distance 0..40 m,
// direction within half the view width). The command carries the moments
// from the current focus (SelfState::focus_dist / focus_dir, from
// sense_body). Pure function; thread-safe.
#ifndef SS2D_SERVICE_BEHAVIOR_SKILLS_FOCUS_POLICY_H_
#define SS2D_SERVICE_BEHAVIOR_SKILLS_FOCUS_POLICY_H_

#include <optional>

#include "service/action/player_commands.h"
#include "service/behavior/skills/decision_context.h"

namespace ss2d {

struct FocusOptions {
  // Off: no change_focus is sent (the focus stays at the observer).
  bool enabled = true;
  // The server's focus distance limit (Player::change_focus).
  double max_focus_dist = 40.0;
  // No command when the ball is unknown for longer than this (cycles).
  int max_ball_count = 30;
  // No command when the focus is already this close (m, degrees).
  double min_dist_change = 0.05;
  double min_dir_change = 0.5;
};

// The change_focus for `commands` (body, neck and view already decided);
// nullopt when the ball is unknown, self is not localized or the focus is
// already right.
std::optional<ChangeFocusCmd> DecideFocus(const DecisionContext& ctx,
                                          const PlayerCommands& commands, ViewWidthCmd width,
                                          const FocusOptions& options = {});

}  // namespace ss2d

#endif  // SS2D_SERVICE_BEHAVIOR_SKILLS_FOCUS_POLICY_H_
