# tests/replay: session recordings (recorder, reader) and ss2d-replay's
# replayer on a session recorded from a real transcript.
ss2d_test(replay_test
  SRCS replay_test.cc
  DEPS ss2d_replay ss2d_protocol
  LABELS replay)

# The README's run command without a server: start.sh replays the shipped
# recording (data/recordings) and prints the report.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME start_script_replays_without_server
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/start_replay_test.py
                   ${PROJECT_SOURCE_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(start_script_replays_without_server PROPERTIES LABELS "replay;e2e"
                       TIMEOUT 300)
endif()
