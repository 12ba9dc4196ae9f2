# service/behavior: strategies and the skills they are built from.
ss2d_library(ss2d_behavior
  SRCS
    formation.cc
    basic_skills.cc
    baseline_strategy.cc
  DEPS ss2d_world)
