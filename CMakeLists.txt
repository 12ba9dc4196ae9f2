# ss2d-brain: a decision service for RoboCup Soccer Simulation 2D.
#
# Builds against Debian 12's packages only (see scripts/setup.sh):
#   build/bin/ss2d-brain   the decision server (service/)
#   build/bin/ss2d-agent   the per-player proxy (client-agent/)
cmake_minimum_required(VERSION 3.22)
project(ss2d_brain VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SS2D_BUILD_TESTS "Build the tests" ON)
option(SS2D_BUILD_BENCH "Build the benchmarks" ON)
option(SS2D_WERROR "Treat warnings as errors" OFF)

find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Warnings for our own code only (generated protobuf code is compiled
# without them, see proto/CMakeLists.txt).
set(SS2D_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
    -Wno-sign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(SS2D_WERROR)
  list(APPEND SS2D_WARNINGS -Werror)
endif()

# ss2d_library(NAME SRCS... [DEPS ...]): a static library of our own code,
# with warnings on and the repository root on the include path.
function(ss2d_library name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SRCS})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${SS2D_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

# ss2d_executable(NAME SRCS... [DEPS ...])
function(ss2d_executable name)
  cmake_parse_arguments(ARG "" "" "SRCS;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${SS2D_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
endfunction()

add_subdirectory(proto)
add_subdirectory(service)
add_subdirectory(tools)
add_subdirectory(client-agent)

if(SS2D_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # ss2d_test(NAME SRCS... [DEPS ...]): one GoogleTest binary registered
  # with ctest. Tests find their data through SS2D_TEST_DATA_DIR and the
  # built executables through SS2D_BIN_DIR.
  function(ss2d_test name)
    cmake_parse_arguments(ARG "" "" "SRCS;DEPS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SRCS})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${SS2D_WARNINGS})
    target_compile_definitions(${name} PRIVATE
        SS2D_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
        SS2D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  endfunction()
  add_subdirectory(tests)
endif()

if(SS2D_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
