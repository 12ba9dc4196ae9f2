# service/behavior: strategies and the skills and team parts they are
# built from. The chain-action on-ball planner is compiled in when the
# chain library (service/chain) is part of the build; otherwise "chain"
# plays with the rule-based planner.
set(SS2D_BEHAVIOR_SRCS
  formation.cc
  basic_skills.cc
  baseline_strategy.cc
  skills/skill_models.cc
  skills/decision_context.cc
  skills/stamina_policy.cc
  skills/go_to_point.cc
  skills/intercept_skill.cc
  skills/kick_executor.cc
  skills/dribble_executor.cc
  skills/hold_ball.cc
  skills/look_first.cc
  skills/tackle_decision.cc
  skills/view_control.cc
  skills/say_policy.cc
  skills/focus_policy.cc
  team/dynamic_formation.cc
  team/rule_based_planner.cc
  team/on_ball_executor.cc
  team/off_ball_movement.cc
  team/cutback_support.cc
  team/channel_guard.cc
  team/defensive_assigner.cc
  team/set_play.cc
  team/goalie.cc
  team/press_policy.cc
  team/player_type_assigner.cc
  team/team_decisions.cc
  chain_strategy.cc
  strategy_factory.cc)
set(SS2D_BEHAVIOR_DEPS ss2d_world ss2d_physics ss2d_perception)
if(TARGET ss2d_chain)
  list(APPEND SS2D_BEHAVIOR_SRCS team/chain_on_ball_planner.cc)
  list(APPEND SS2D_BEHAVIOR_DEPS ss2d_chain)
else()
  list(APPEND SS2D_BEHAVIOR_SRCS no_chain_on_ball_planner.cc)
endif()
ss2d_library(ss2d_behavior SRCS ${SS2D_BEHAVIOR_SRCS} DEPS ${SS2D_BEHAVIOR_DEPS})
