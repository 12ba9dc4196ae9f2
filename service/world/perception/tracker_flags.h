// The perception command-line flags (the player tracker's and --decide_on_truth),
// shared by ss2d-brain and ss2d-replay so that a change is scored offline on
// a recording with the same flags a match uses:
//   --player_sustain_vel_cycles  PlayerTracker::Options::sustain_vel_cycles
//   --player_role_pull           PlayerTracker::Options::role_pull
//   --player_role_pull_after     PlayerTracker::Options::role_pull_after
//   --player_role_name_gate      PlayerTracker::Options::role_name_gate
//   --player_role_fill           PlayerTracker::Options::role_fill_count
//   --player_heard_motion        PlayerTracker::Options::heard_motion
//   --decide_on_truth            PerceptionWorldModel::Options::decide_on_truth
//                                (the research ablation, ParseTruthParts)
// Each defaults to the Options default. Linking this library defines the
// flags; call ApplyTrackerFlags after absl::ParseCommandLine.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_TRACKER_FLAGS_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_TRACKER_FLAGS_H_

#include "absl/status/status.h"
#include "service/world/perception/perception_world_model.h"
#include "service/world/perception/player_tracker.h"

namespace ss2d {

// Sets `options` from the flags; InvalidArgument naming the flag when one is
// out of range (options then partly set: do not use them).
absl::Status ApplyTrackerFlags(PlayerTracker::Options& options);

// ApplyTrackerFlags on options.players, and --decide_on_truth parsed into
// options.decide_on_truth (InvalidArgument naming the flag and the part).
absl::Status ApplyPerceptionFlags(PerceptionWorldModel::Options& options);

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_TRACKER_FLAGS_H_
