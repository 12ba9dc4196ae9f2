# benchmarks (Google Benchmark); each area adds its own file

# physics: intercept table for 22 players, kick planner
add_executable(ss2d_bench_physics physics_bench.cc)
target_compile_options(ss2d_bench_physics PRIVATE ${SS2D_WARNINGS})
target_link_libraries(ss2d_bench_physics PRIVATE benchmark::benchmark ss2d_physics)

# chain: action-chain search nodes/ms and decision time at 500 / 2000 nodes
add_executable(ss2d_bench_chain chain_bench.cc)
target_compile_options(ss2d_bench_chain PRIVATE ${SS2D_WARNINGS})
target_link_libraries(ss2d_bench_chain PRIVATE benchmark::benchmark ss2d_chain)

# world: perception / fullstate world-model update per cycle on recorded
# transcripts, intercept table for 22 players on their states
add_executable(ss2d_bench_world world_bench.cc)
target_include_directories(ss2d_bench_world PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(ss2d_bench_world PRIVATE ${SS2D_WARNINGS})
target_compile_definitions(ss2d_bench_world PRIVATE
    SS2D_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(ss2d_bench_world PRIVATE benchmark::benchmark
    ss2d_perception ss2d_physics ss2d_protocol)

# load: N simulated players replaying the shipped recording over gRPC at
# 10 Hz against one ss2d-brain process; prints percentiles (not Google
# Benchmark). docs/PERFORMANCE.md has the runs.
add_executable(ss2d_load_bench ss2d_load_bench.cc)
target_include_directories(ss2d_load_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(ss2d_load_bench PRIVATE ${SS2D_WARNINGS})
target_compile_definitions(ss2d_load_bench PRIVATE SS2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ss2d_load_bench PRIVATE ss2d_serving absl::flags absl::flags_parse
    absl::str_format gRPC::grpc++ Threads::Threads)
add_dependencies(ss2d_load_bench ss2d-brain)

# team state: one team's marking per cycle alone vs shared (TeamState)
add_executable(ss2d_bench_team_state team_state_bench.cc)
target_include_directories(ss2d_bench_team_state PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(ss2d_bench_team_state PRIVATE ${SS2D_WARNINGS})
target_link_libraries(ss2d_bench_team_state PRIVATE benchmark::benchmark ss2d_serving)

# proxy: what one decision costs the player proxy's process (BrainClient
# Submit + Await against a fake brain child, plus parsing the cycle's
# datagrams): round trip percentiles, CPU us and context switches per
# decision. docs/PERFORMANCE.md has the runs.
add_executable(ss2d_proxy_bench proxy_bench.cc)
target_include_directories(ss2d_proxy_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(ss2d_proxy_bench PRIVATE ${SS2D_WARNINGS})
target_compile_definitions(ss2d_proxy_bench PRIVATE SS2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ss2d_proxy_bench PRIVATE ss2d_agent_runtime absl::flags absl::flags_parse
    absl::strings absl::synchronization gRPC::grpc++ Threads::Threads)
