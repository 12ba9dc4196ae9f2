# service/world/perception: the world model from perception (see, hear,
# sense_body), the default for a real match.
#   landmarks               flags, goals and lines with global coordinates
#   self_localizer          position and face from one see
#   self_model              own state: sense_body, dead reckoning
#   ball_tracker            ball from (b), say messages and prediction
#   ridge_fit               the online ridge regression behind the two learned models
#   role_model              a team's positions as a function of the ball, learned
#   motion_model            an unseen player's run since his last sighting, learned
#   player_tracker          teammates/opponents tracks and matching
#   say_codec               our compact say messages (<= 10 chars)
#   truth_substitution      research ablation: decide on parts of the ground truth
#   perception_world_model  the WorldModel combining them
#   world_trace             JSON-lines trace of the estimate (and truth)
#   tracker_flags           the perception flags (tracker, --decide_on_truth), shared by
#                           ss2d-brain and ss2d-replay
#                           (own library: only binaries link absl::flags)
ss2d_library(ss2d_perception
  SRCS
    landmarks.cc
    self_localizer.cc
    self_model.cc
    ball_tracker.cc
    log_quantizer.cc
    role_model.cc
    motion_model.cc
    player_tracker.cc
    say_codec.cc
    truth_substitution.cc
    perception_world_model.cc
    world_trace.cc
  DEPS ss2d_world ss2d_physics ss2d_params ss2d_geom ss2d_proto absl::status absl::statusor absl::strings)

ss2d_library(ss2d_tracker_flags
  SRCS tracker_flags.cc
  DEPS ss2d_perception absl::flags absl::status)
