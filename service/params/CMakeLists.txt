ss2d_library(ss2d_params SRCS player_type.cc DEPS ss2d_geom)
