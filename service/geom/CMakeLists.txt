add_library(ss2d_geom INTERFACE)
target_include_directories(ss2d_geom INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ss2d_geom INTERFACE Eigen3::Eigen)
