# service/world: play modes, parameter conversion and the fullstate world
# model. The perception world model lives in perception/ (its own library).
ss2d_library(ss2d_world
  SRCS
    play_mode.cc
    param_convert.cc
    fullstate_world_model.cc
    opponent_type_analyzer.cc
    opponent_types_message.cc
  DEPS ss2d_params ss2d_geom ss2d_proto absl::status absl::statusor)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/perception/CMakeLists.txt)
  add_subdirectory(perception)
endif()
