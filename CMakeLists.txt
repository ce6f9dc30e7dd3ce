cmake_minimum_required(VERSION 3.25)
project(riskpath VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Risk-avoidance path planning for unmanned ground vehicles (Xie et al., Drones 2025)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Inside a parent project (add_subdirectory, FetchContent) only the library is built by default.
option(RISKPATH_BUILD_CLI "Build the riskpath command line (needs CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(RISKPATH_BUILD_TESTS "Build the tests (needs the command line)" ${PROJECT_IS_TOP_LEVEL})
# Reliability builds (docs/reliability.md): ASan+UBSan, libFuzzer targets (clang), and a switch to
# leave out the pagmo-based optimiser comparison, which compiles slowly.
option(RISKPATH_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RISKPATH_FUZZ "Build the libFuzzer targets under fuzz/ (needs clang)" OFF)
option(RISKPATH_WITH_COMPARE "Build the optimiser comparison (pagmo; riskpath compare)" ${PROJECT_IS_TOP_LEVEL})
set(RISKPATH_SWEEP_COUNT 10000 CACHE STRING "Random scenarios of the property sweep run by CTest")
set(RISKPATH_CHAIN_SWEEP_COUNT 60 CACHE STRING "Random scenarios of the chain's property sweep (--chain) run by CTest")
include(cmake/reliability.cmake)
option(RISKPATH_BUILD_BENCH "Build the micro-benchmarks (Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
if(RISKPATH_BUILD_TESTS AND NOT RISKPATH_BUILD_CLI)
  message(FATAL_ERROR "RISKPATH_BUILD_TESTS=ON needs RISKPATH_BUILD_CLI=ON (the tests run the command line)")
endif()

# Dependencies, all from Debian packages (scripts/setup.sh installs them). riskpathConfig.cmake
# finds the same ones (cmake/riskpathConfig.cmake.in).
include(cmake/riskpathDependencies.cmake)
riskpath_find_dependencies()
find_package(Boost REQUIRED)  # Boost.Math, header-only and private: not a dependency of the package
if(RISKPATH_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()
if(RISKPATH_WITH_COMPARE)
  find_package(Pagmo REQUIRED)
endif()

# The core library: geometry, optimize, model, plan, sim, io (include/riskpath/ but compare/).
add_library(riskpath_lib
  src/error.cpp
  src/geometry/bernstein.cpp
  src/geometry/bezier.cpp
  src/geometry/avoidance_path.cpp
  src/geometry/knot_chain.cpp
  src/geometry/road.cpp
  src/geometry/geo.cpp
  src/geometry/gauss_legendre.cpp
  src/optimize/optimizer.cpp
  src/optimize/iga.cpp
  src/optimize/cobyla.cpp
  src/optimize/local_refine.cpp
  src/optimize/multistart.cpp
  src/optimize/cpu_limit.cpp
  src/model/vehicle.cpp
  src/model/risk_field.cpp
  src/model/problem.cpp
  src/model/fitness.cpp
  src/model/chain_fitness.cpp
  src/model/path_scorer.cpp
  src/model/infeasibility.cpp
  src/plan/settings.cpp
  src/plan/budget.cpp
  # the ref. [32] baseline and the comparison's settings: no pagmo (fuzz_compare checks them)
  src/plan/cubic_baseline.cpp
  src/plan/compare_settings.cpp
  src/plan/planner.cpp
  src/plan/chain_planner.cpp
  src/plan/exact_refine.cpp
  src/sim/bicycle.cpp
  src/sim/tracker.cpp
  src/sim/simulation.cpp
  src/io/scenario.cpp
  src/io/files.cpp
  src/io/result_io.cpp
  src/io/simulation_io.cpp
  src/riskpath.cpp
)
add_library(riskpath::riskpath ALIAS riskpath_lib)
set_target_properties(riskpath_lib PROPERTIES OUTPUT_NAME riskpath EXPORT_NAME riskpath POSITION_INDEPENDENT_CODE ON)
file(GLOB_RECURSE RISKPATH_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/include/riskpath/*.hpp)
list(FILTER RISKPATH_PUBLIC_HEADERS EXCLUDE REGEX "^include/riskpath/compare/")
target_sources(riskpath_lib PUBLIC FILE_SET HEADERS BASE_DIRS include FILES ${RISKPATH_PUBLIC_HEADERS})
target_include_directories(riskpath_lib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Boost.Math's Brent minimiser (header-only, private: not part of the installed interface).
target_include_directories(riskpath_lib SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
target_link_libraries(riskpath_lib
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE GeographicLib::GeographicLib yaml-cpp fmt::fmt NLopt::nlopt_cxx TBB::tbb)
target_compile_options(riskpath_lib PRIVATE -Wall -Wextra -Wpedantic)
# The fast scorer's per-node loops vectorise only when sqrt need not set errno and a comparison
# may be evaluated on both branches; neither flag changes a computed value.
set_source_files_properties(src/model/path_scorer.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
set_source_files_properties(src/riskpath.cpp PROPERTIES COMPILE_DEFINITIONS RISKPATH_VERSION="${PROJECT_VERSION}")

# The optimiser comparison and benchmarks against pagmo live in a library and an executable of
# their own, so that the planner's process never loads pagmo and Boost (one plan stays far
# under 16 MB resident; loading pagmo alone takes ~35 MB). `riskpath compare` and `riskpath bench`
# run `riskpath-compare` from the same directory.
if(RISKPATH_WITH_COMPARE)
  add_library(riskpath_compare src/compare/pagmo_problem.cpp src/compare/baselines.cpp src/compare/best_known.cpp
    src/compare/compare.cpp)
  add_library(riskpath::compare ALIAS riskpath_compare)
  set_target_properties(riskpath_compare PROPERTIES EXPORT_NAME compare POSITION_INDEPENDENT_CODE ON)
  file(GLOB RISKPATH_COMPARE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/riskpath/compare/*.hpp)
  target_sources(riskpath_compare PUBLIC FILE_SET HEADERS BASE_DIRS include FILES ${RISKPATH_COMPARE_HEADERS})
  target_include_directories(riskpath_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(riskpath_compare PUBLIC riskpath::riskpath PRIVATE Pagmo::pagmo fmt::fmt TBB::tbb)
  target_compile_options(riskpath_compare PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(RISKPATH_BUILD_CLI)
  # The plot scripts sit in share/riskpath/ beside bin/ when installed, and in the build tree's
  # share/riskpath/ (copied there): tools/plot.cpp finds them relative to the program.
  file(RELATIVE_PATH RISKPATH_BIN_TO_DATA ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR})
  set(RISKPATH_PLOT_SCRIPTS tools/plot_result.py tools/plot_simulation.py)
  foreach(script ${RISKPATH_PLOT_SCRIPTS})
    get_filename_component(name ${script} NAME)
    configure_file(${script} ${CMAKE_CURRENT_BINARY_DIR}/share/riskpath/${name} COPYONLY)
  endforeach()
  set(RISKPATH_CLI_DEFINITIONS RISKPATH_BIN_TO_DATA="${RISKPATH_BIN_TO_DATA}")
  add_executable(riskpath tools/riskpath.cpp tools/cli.cpp tools/process.cpp tools/outputs.cpp tools/cmd_plan.cpp
    tools/cmd_plot.cpp tools/plot.cpp tools/cmd_simulate.cpp)
  # TBB: the thread pool of batch plans (src/detail/parallel.hpp), private to riskpath_lib.
  target_link_libraries(riskpath PRIVATE riskpath::riskpath CLI11::CLI11 fmt::fmt TBB::tbb)
  target_include_directories(riskpath PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(riskpath PRIVATE ${RISKPATH_CLI_DEFINITIONS})
  target_compile_options(riskpath PRIVATE -Wall -Wextra -Wpedantic)
  install(TARGETS riskpath RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${RISKPATH_PLOT_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/riskpath)
  if(RISKPATH_WITH_COMPARE)
    add_executable(riskpath-compare tools/riskpath_compare.cpp tools/cli.cpp tools/process.cpp tools/outputs.cpp
      tools/cmd_compare.cpp tools/cmd_bench.cpp tools/bench_suite.cpp tools/bench_chain_suite.cpp tools/plot.cpp)
    target_link_libraries(riskpath-compare PRIVATE riskpath_compare CLI11::CLI11 fmt::fmt TBB::tbb)
    target_include_directories(riskpath-compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_definitions(riskpath-compare PRIVATE ${RISKPATH_CLI_DEFINITIONS})
    target_compile_options(riskpath-compare PRIVATE -Wall -Wextra -Wpedantic)
    add_dependencies(riskpath riskpath-compare)
    install(TARGETS riskpath-compare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()

# The package: the libraries, their headers, riskpathConfig.cmake (+ version) and riskpath.pc.
set(RISKPATH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/riskpath)
install(TARGETS riskpath_lib EXPORT riskpathTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT riskpathTargets NAMESPACE riskpath:: DESTINATION ${RISKPATH_CMAKE_DIR})
if(RISKPATH_WITH_COMPARE)
  install(TARGETS riskpath_compare EXPORT riskpathCompareTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT riskpathCompareTargets NAMESPACE riskpath:: DESTINATION ${RISKPATH_CMAKE_DIR})
endif()
configure_package_config_file(cmake/riskpathConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/riskpathConfig.cmake
  INSTALL_DESTINATION ${RISKPATH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/riskpathConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/riskpathConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/riskpathConfigVersion.cmake
  cmake/riskpathDependencies.cmake DESTINATION ${RISKPATH_CMAKE_DIR})
# A static libriskpath needs its dependencies on every link line; a shared one only its own.
if(BUILD_SHARED_LIBS)
  set(RISKPATH_PC_REQUIRES_PRIVATE "yaml-cpp fmt nlopt_cxx geographiclib tbb")
else()
  set(RISKPATH_PC_REQUIRES "yaml-cpp fmt nlopt_cxx geographiclib tbb")
endif()
# The prefix relative to the .pc file, so that the package may be installed anywhere (--prefix).
file(RELATIVE_PATH RISKPATH_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" RISKPATH_PC_TO_PREFIX "${RISKPATH_PC_TO_PREFIX}")
configure_file(cmake/riskpath.pc.in ${CMAKE_CURRENT_BINARY_DIR}/riskpath.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/riskpath.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(RISKPATH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB RISKPATH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.cpp)
  if(NOT RISKPATH_WITH_COMPARE)
    list(FILTER RISKPATH_TEST_SOURCES EXCLUDE REGEX "/test_(compare|bench_suite)\\.cpp$")
  endif()
  add_executable(riskpath_tests ${RISKPATH_TEST_SOURCES})
  target_link_libraries(riskpath_tests PRIVATE riskpath::riskpath GTest::gtest_main fmt::fmt TBB::tbb
    $<$<BOOL:${RISKPATH_WITH_COMPARE}>:riskpath_compare>)
  # src: detail headers; tools: the CLI's header-only pieces (bench_stats.hpp)
  target_include_directories(riskpath_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_compile_definitions(riskpath_tests PRIVATE
    RISKPATH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RISKPATH_CLI="$<TARGET_FILE:riskpath>")
  add_dependencies(riskpath_tests riskpath)
  gtest_discover_tests(riskpath_tests DISCOVERY_TIMEOUT 60)
  riskpath_add_sweep()
endif()

if(RISKPATH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(riskpath_bench bench/bench_riskpath.cpp)
  target_link_libraries(riskpath_bench PRIVATE riskpath::riskpath benchmark::benchmark)
  target_include_directories(riskpath_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # Replanning from the avoidance curve over a suite (docs/performance.md, "Replanning").
  add_executable(riskpath_replan_sweep bench/replan_sweep.cpp)
  target_link_libraries(riskpath_replan_sweep PRIVATE riskpath::riskpath fmt::fmt)
  target_include_directories(riskpath_replan_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)  # bench_stats.hpp
endif()

# The Python module (python/, pybind11 from Debian's pybind11-dev), built for Debian's
# /usr/bin/python3 (a python3 earlier on PATH may not see Debian's numpy and pytest).
option(RISKPATH_BUILD_PYTHON "Build the Python module where pybind11-dev and python3-dev are present" ${PROJECT_IS_TOP_LEVEL})
if(RISKPATH_BUILD_PYTHON)
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(STATUS "riskpath: no pybind11 (apt-get install pybind11-dev python3-dev): the Python module is not built")
  endif()
endif()
if(RISKPATH_BUILD_PYTHON AND pybind11_FOUND)
  pybind11_add_module(riskpath_python python/riskpath_module.cpp)
  target_link_libraries(riskpath_python PRIVATE riskpath::riskpath fmt::fmt)
  set_target_properties(riskpath_python PROPERTIES OUTPUT_NAME riskpath
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
  if(RISKPATH_BUILD_TESTS)
    add_test(NAME PythonModule COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/python/tests)
    set_tests_properties(PythonModule PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/python;RISKPATH_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR};RISKPATH_CLI=$<TARGET_FILE:riskpath>")
  endif()
endif()

riskpath_add_fuzzers()
