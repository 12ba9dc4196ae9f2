# client-agent/coach: our online coach (ss2d-coach): player types before
# the kick-off; (done) in synch mode.
ss2d_library(ss2d_coach SRCS coach_session.cc fatigue_tracker.cc
             DEPS ss2d_protocol ss2d_agent_runtime ss2d_behavior ss2d_world absl::strings)
ss2d_executable(ss2d-coach SRCS main.cc DEPS ss2d_coach absl::flags_parse)
