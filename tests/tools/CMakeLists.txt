# tests/tools: the .rcg reader on a real excerpt, the accuracy math
# (percentiles, buckets, identity matching, cycle alignment) on constructed
# data, and regression tests for the two perception bugs the tools found
# (self dead reckoning off the pitch, referee ball moves taken as velocity),
# and the intercept eval on a constructed tackled pass.
ss2d_test(tools_test
  SRCS
    rcg_reader_test.cc
    world_accuracy_test.cc
    self_model_bound_test.cc
    ball_jump_test.cc
    intercept_eval_test.cc
  DEPS ss2d_rcg ss2d_world_accuracy ss2d_intercept_eval ss2d_perception
  LABELS unit)

# scripts/kick_outcomes.py (what came of our kicks, by intent) on a
# constructed match, and scripts/decision_agreement.py.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME kick_outcomes_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/kick_outcomes_test.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(kick_outcomes_script PROPERTIES LABELS unit TIMEOUT 60)
  # scripts/decision_agreement.py (two world traces of one recording,
  # decision by decision) on constructed traces.
  add_test(NAME decision_agreement_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/decision_agreement_test.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(decision_agreement_script PROPERTIES LABELS unit TIMEOUT 60)
endif()
