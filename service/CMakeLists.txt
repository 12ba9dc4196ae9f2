# The decision server. Each directory is one library with one responsibility:
#   geom      small geometry value types (Eigen)
#   params    ServerParam, PlayerType, MatchParams
#   physics   exact, noise-free rcssserver physics and intercept estimation
#   world     world models (fullstate; perception in world/perception)
#   behavior  strategies and the skills that execute them
#   strategy  named strategy definitions, files, assignments (hot swap)
#   serving   the gRPC session service, session registry, request checks
add_subdirectory(geom)
add_subdirectory(params)
add_subdirectory(physics)
add_subdirectory(world)
add_subdirectory(chain)
add_subdirectory(behavior)
add_subdirectory(strategy)
add_subdirectory(serving)

ss2d_executable(ss2d-brain SRCS main.cc DEPS ss2d_serving ss2d_tracker_flags absl::flags_parse)
