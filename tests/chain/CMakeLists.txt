# tests/chain: generators, evaluator and the chain search on constructed
# world states (default ServerParam and player types).
ss2d_test(chain_test
  SRCS
    predict_state_test.cc
    pass_generator_test.cc
    dribble_generator_test.cc
    shoot_generator_test.cc
    field_evaluator_test.cc
    hold_clear_cross_test.cc
    action_chain_search_test.cc
  DEPS ss2d_chain
  LABELS chain)
