cmake_minimum_required(VERSION 3.25)
project(riskpath VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Risk-avoidance path planning for unmanned ground vehicles (Xie et al., Drones 2025)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RISKPATH_BUILD_TESTS "Build the tests" ON)

# Dependencies, all from Debian packages (scripts/setup.sh installs them).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Pagmo REQUIRED)
find_package(NLopt CONFIG REQUIRED PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx NO_DEFAULT_PATH)

add_library(riskpath_lib
  src/error.cpp
  src/bernstein.cpp
  src/bezier.cpp
  src/avoidance_path.cpp
  src/vehicle.cpp
  src/risk_field.cpp
  src/fitness.cpp
  src/path_scorer.cpp
  src/gauss_legendre.cpp
  src/optimizer.cpp
  src/iga.cpp
  src/local_refine.cpp
  src/planner.cpp
  src/geo.cpp
  src/scenario.cpp
  src/result_io.cpp
  src/pagmo_problem.cpp
  src/baselines.cpp
  src/cubic_baseline.cpp
  src/best_known.cpp
  src/compare.cpp
  src/bicycle.cpp
  src/tracker.cpp
  src/simulation.cpp
  src/simulation_io.cpp
)
add_library(riskpath::riskpath ALIAS riskpath_lib)
set_target_properties(riskpath_lib PROPERTIES OUTPUT_NAME riskpath)
target_include_directories(riskpath_lib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(riskpath_lib
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE ${GeographicLib_LIBRARIES} yaml-cpp fmt::fmt Pagmo::pagmo NLopt::nlopt_cxx)
target_compile_options(riskpath_lib PRIVATE -Wall -Wextra -Wpedantic)

add_executable(riskpath tools/riskpath.cpp tools/cli.cpp tools/cmd_plan.cpp tools/cmd_plot.cpp tools/plot.cpp
  tools/cmd_simulate.cpp tools/cmd_compare.cpp)
target_link_libraries(riskpath PRIVATE riskpath::riskpath CLI11::CLI11 fmt::fmt)
target_compile_definitions(riskpath PRIVATE RISKPATH_VERSION="${PROJECT_VERSION}"
  RISKPATH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(riskpath PRIVATE -Wall -Wextra -Wpedantic)

if(RISKPATH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB RISKPATH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp)
  add_executable(riskpath_tests ${RISKPATH_TEST_SOURCES})
  target_link_libraries(riskpath_tests PRIVATE riskpath::riskpath GTest::gtest_main fmt::fmt)
  target_include_directories(riskpath_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(riskpath_tests PRIVATE
    RISKPATH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RISKPATH_CLI="$<TARGET_FILE:riskpath>")
  add_dependencies(riskpath_tests riskpath)
  gtest_discover_tests(riskpath_tests DISCOVERY_TIMEOUT 60)
endif()
