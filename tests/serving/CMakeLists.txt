# tests/serving: request checks, conversion, registry, and the gRPC server
# in-process (127.0.0.1, port 0) with real clients.
ss2d_test(serving_test
  SRCS
    proto_convert_test.cc
    request_validator_test.cc
    session_registry_test.cc
    server_test.cc
    transcript_replay_test.cc
  DEPS ss2d_serving ss2d_protocol
  LABELS serving)
# BrainBinaryTest runs the real binary.
add_dependencies(serving_test ss2d-brain)

# Operations: admin service, metrics, Prometheus endpoint, health,
# reflection, decision trace.
ss2d_test(serving_ops_test
  SRCS
    metrics_test.cc
    ops_test.cc
  DEPS ss2d_serving
  LABELS serving)
target_compile_definitions(serving_ops_test PRIVATE
    SS2D_OPS_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata")

# Strategy hot swap: store, sessions, admin calls over gRPC.
ss2d_test(serving_strategy_test
  SRCS
    strategy_swap_test.cc
  DEPS ss2d_serving ss2d_strategy
  LABELS serving)

# ss2d-admin against a real ss2d-brain on 127.0.0.1 (Python, stdlib only).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME admin_cli_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/admin_cli_test.py
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
  set_tests_properties(admin_cli_test PROPERTIES LABELS "serving;tools" TIMEOUT 300)
endif()

# Python checks (stdlib only): the report tool, and the deployment files.
# Exit code 77 = skipped (a tool they need is absent).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/deploy_check.py
   AND EXISTS ${PROJECT_SOURCE_DIR}/tools/report/ss2d-report)
  add_test(NAME report_tool_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_tool_test.py
                   ${PROJECT_SOURCE_DIR}/tools/report/ss2d-report)
  set_tests_properties(report_tool_test PROPERTIES LABELS "serving;tools")
  add_test(NAME deploy_compose_config
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/deploy_check.py compose
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME deploy_k8s_manifests
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/deploy_check.py k8s
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME deploy_k8s_structure
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/deploy_check.py structure
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(deploy_compose_config deploy_k8s_manifests deploy_k8s_structure
                       PROPERTIES LABELS "deploy" SKIP_RETURN_CODE 77)
endif()

# Team state: per (match, team) shared state, its counters, shared marking
# through SessionRegistry and Session::Decide (multi-threaded).
ss2d_test(serving_team_test
  SRCS
    team_state_test.cc
  DEPS ss2d_serving
  LABELS serving)
