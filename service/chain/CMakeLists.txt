# service/chain: agent2d-style chain action -- predicted states, action
# generators (pass, dribble, shoot, hold, clear, cross), field evaluator
# and the anytime best-first search. Depends on physics only (uses the
# WorldState header for the root state).
ss2d_library(ss2d_chain
  SRCS
    chain_models.cc
    cooperative_action.cc
    predict_state.cc
    reach_check.cc
    pass_course.cc
    pass_generator.cc
    dribble_generator.cc
    shoot_generator.cc
    hold_generator.cc
    clear_generator.cc
    cross_generator.cc
    field_evaluator.cc
    first_step.cc
    action_chain_search.cc
    chain_planner.cc
  DEPS ss2d_physics ss2d_params ss2d_geom)
