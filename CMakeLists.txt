cmake_minimum_required(VERSION 3.25)
project(shipman VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Prediction of standard maneuvers of surface ships (successor of DTMB XPMC, 1965)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SHIPMAN_IS_TOP_LEVEL)
option(SHIPMAN_BUILD_TESTS "Build the shipman test suite" ${SHIPMAN_IS_TOP_LEVEL})
option(SHIPMAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(SHIPMAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHIPMAN_FUZZ "Build the libFuzzer targets under fuzz/ (needs Clang)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)

add_library(shipman_warnings INTERFACE)
target_compile_options(shipman_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SHIPMAN_SANITIZE)
  target_compile_options(shipman_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(shipman_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(SHIPMAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHIPMAN_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for everything; fuzz/ links the libFuzzer driver.
  target_compile_options(shipman_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_library(shipman
  src/core/errors.cpp
  src/core/units.cpp
  src/core/state.cpp
  src/core/atomic_file.cpp
  src/core/heap_tuning.cpp
  src/model/coefficients.cpp
  src/model/abkowitz.cpp
  src/propulsion/open_water.cpp
  src/propulsion/xfit.cpp
  src/integrate/dopri5.cpp
  src/maneuver/rudder.cpp
  src/maneuver/simulator.cpp
  src/maneuver/maneuvers.cpp
  src/analysis/stability.cpp
  src/analysis/trajectory_analysis.cpp
  src/io/ship_file.cpp
  src/io/results_json.cpp
  src/io/toml_text.cpp
  src/io/history_csv.cpp
  src/report/text_report.cpp
  src/report/plots.cpp
  src/report/html_report.cpp
  src/prediction.cpp
  src/imo_runs.cpp
  src/analysis/imo.cpp
  src/study/study_file.cpp
  src/study/study_run.cpp
  src/study/metrics.cpp
  src/study/study_summary.cpp
  src/study/study_plots.cpp
  src/study/study_text.cpp
)
add_library(shipman::shipman ALIAS shipman)
target_include_directories(shipman PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shipman
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP fmt::fmt Boost::boost shipman_warnings)
target_link_libraries(shipman PRIVATE PkgConfig::PLPLOT)

add_executable(shipman_cli apps/shipman/main.cpp apps/shipman/study_command.cpp)
set_target_properties(shipman_cli PROPERTIES OUTPUT_NAME shipman)
target_link_libraries(shipman_cli PRIVATE shipman::shipman CLI11::CLI11 fmt::fmt shipman_warnings)

if(SHIPMAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHIPMAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SHIPMAN_FUZZ)
  add_subdirectory(fuzz)
endif()
