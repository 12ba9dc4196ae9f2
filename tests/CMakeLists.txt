# Tests, one directory per area. Data copied from shared fixtures lives in
# tests/data.
add_subdirectory(protocol)
add_subdirectory(physics)
add_subdirectory(world)
add_subdirectory(behavior)
add_subdirectory(serving)
add_subdirectory(strategy)
add_subdirectory(e2e)
add_subdirectory(world_perception)
add_subdirectory(chain)
add_subdirectory(tools)
add_subdirectory(replay)
