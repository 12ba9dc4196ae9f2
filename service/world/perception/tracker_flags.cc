#include "service/world/perception/tracker_flags.h"

#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "service/world/perception/truth_substitution.h"

ABSL_FLAG(int, player_sustain_vel_cycles, ss2d::PlayerTracker::Options{}.sustain_vel_cycles,
          "perception: cycles an unseen player is taken to dash on at its last seen velocity "
          "(PlayerTracker::Options::sustain_vel_cycles; 0 = its velocity decays at once)");
ABSL_FLAG(double, player_role_pull, ss2d::PlayerTracker::Options{}.role_pull,
          "perception: share of the way a long-unseen numbered player moves each step "
          "toward where his learned role puts him (PlayerTracker::Options::role_pull; 0 = off)");
ABSL_FLAG(int, player_role_pull_after, ss2d::PlayerTracker::Options{}.role_pull_after,
          "perception: cycles unseen before --player_role_pull applies "
          "(PlayerTracker::Options::role_pull_after)");
ABSL_FLAG(
    double, player_role_name_gate, ss2d::PlayerTracker::Options{}.role_name_gate,
    "perception: an unnumbered player seen within this many metres of an untracked "
    "player's learned role takes his number (PlayerTracker::Options::role_name_gate; 0 = off)");

ABSL_FLAG(int, player_role_fill, ss2d::PlayerTracker::Options{}.role_fill_count,
          "perception: a numbered player with no track is put into the decision's picture at "
          "his learned role with this pos_count (PlayerTracker::Options::role_fill_count; "
          "0 = off)");

ABSL_FLAG(bool, player_heard_motion, ss2d::PlayerTracker::Options{}.heard_motion,
          "perception: a heard report of a player moves his track to where his seen velocity "
          "has taken him since and keeps that velocity (PlayerTracker::Options::heard_motion)");

ABSL_FLAG(bool, player_learned_motion, ss2d::PlayerTracker::Options{}.learned_motion,
          "perception: a named player unseen for --player_learned_motion_after.."
          "--player_learned_motion_max cycles is put where his run since his last sighting has "
          "taken him, by a fit learned online from this match's re-sightings "
          "(PlayerTracker::Options::learned_motion, MotionModel)");
ABSL_FLAG(int, player_learned_motion_after, ss2d::PlayerTracker::Options{}.learned_motion_after,
          "perception: cycles unseen before --player_learned_motion applies");
ABSL_FLAG(int, player_learned_motion_max, ss2d::PlayerTracker::Options{}.learned_motion_max,
          "perception: cycles unseen after which --player_learned_motion hands over to the "
          "velocity and the role pull");
ABSL_FLAG(bool, player_learned_motion_per_player, ss2d::PlayerTracker::Options{}.motion.per_player,
          "perception: --player_learned_motion fits each uniform number's runs besides the "
          "team's (MotionModel::Options::per_player)");

ABSL_FLAG(std::string, decide_on_truth, "",
          "research ablation: the parts (self, ball, teammates, opponents, opponent_types, "
          "tracked_teammates, tracked_opponents, missing_teammates, missing_opponents, "
          "fresh_teammates, fresh_opponents, numbered_teammates, numbered_opponents, "
          "motion_teammates, motion_opponents or all; scopes of tracked_* and motion_*: "
          "tracked_min_count=N, tracked_max_count=N, tracked_max_ball_dist=D, "
          "tracked_min_ball_dist=D, tracked_min_err=D, "
          "tracked_max_err=D) of the ground "
          "truth that perception-mode sessions decide on instead of their estimate: the "
          "server's fullstate (ss2d-brain: server::fullstate_l/_r on, proxies without "
          "--fullstate) or, in ss2d-replay, --truth_rcg's game log");

namespace ss2d {

absl::Status ApplyTrackerFlags(PlayerTracker::Options& options) {
  options.sustain_vel_cycles = absl::GetFlag(FLAGS_player_sustain_vel_cycles);
  if (options.sustain_vel_cycles < 0) {
    return absl::InvalidArgumentError("--player_sustain_vel_cycles must be >= 0");
  }
  options.role_pull = absl::GetFlag(FLAGS_player_role_pull);
  if (!(options.role_pull >= 0.0 && options.role_pull <= 1.0)) {
    return absl::InvalidArgumentError("--player_role_pull must be in [0, 1]");
  }
  options.role_pull_after = absl::GetFlag(FLAGS_player_role_pull_after);
  if (options.role_pull_after < 0) {
    return absl::InvalidArgumentError("--player_role_pull_after must be >= 0");
  }
  options.role_name_gate = absl::GetFlag(FLAGS_player_role_name_gate);
  if (!(options.role_name_gate >= 0.0)) {
    return absl::InvalidArgumentError("--player_role_name_gate must be >= 0");
  }
  options.role_fill_count = absl::GetFlag(FLAGS_player_role_fill);
  if (options.role_fill_count < 0) {
    return absl::InvalidArgumentError("--player_role_fill must be >= 0");
  }
  options.heard_motion = absl::GetFlag(FLAGS_player_heard_motion);
  options.learned_motion = absl::GetFlag(FLAGS_player_learned_motion);
  options.learned_motion_after = absl::GetFlag(FLAGS_player_learned_motion_after);
  options.learned_motion_max = absl::GetFlag(FLAGS_player_learned_motion_max);
  options.motion.per_player = absl::GetFlag(FLAGS_player_learned_motion_per_player);
  if (options.learned_motion_after < 1 ||
      options.learned_motion_max < options.learned_motion_after) {
    return absl::InvalidArgumentError(
        "--player_learned_motion_after must be >= 1 and --player_learned_motion_max >= it");
  }
  return absl::OkStatus();
}

absl::Status ApplyPerceptionFlags(PerceptionWorldModel::Options& options) {
  if (absl::Status status = ApplyTrackerFlags(options.players); !status.ok()) return status;
  absl::StatusOr<TruthParts> truth = ParseTruthParts(absl::GetFlag(FLAGS_decide_on_truth));
  if (!truth.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("--decide_on_truth: ", truth.status().message()));
  }
  options.decide_on_truth = *truth;
  return absl::OkStatus();
}

}  // namespace ss2d
