cmake_minimum_required(VERSION 3.25)
project(shipman VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Prediction of standard maneuvers of surface ships (successor of DTMB XPMC, 1965)")
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" SHIPMAN_IS_TOP_LEVEL)
# Debian's ccache, when installed (setup.sh installs it), so that a second build of the same
# sources (CI's clone with nothing beside it, the sanitizer build's unchanged files) is a
# cache hit. SHIPMAN_CCACHE=OFF builds without it.
option(SHIPMAN_CCACHE "Compile through ccache when it is installed" ON)
if(SHIPMAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SHIPMAN_CCACHE_PROGRAM ccache)
  if(SHIPMAN_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${SHIPMAN_CCACHE_PROGRAM}")
  endif()
endif()
option(SHIPMAN_BUILD_TESTS "Build the shipman test suite" ${SHIPMAN_IS_TOP_LEVEL})
option(SHIPMAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(SHIPMAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHIPMAN_FUZZ "Build the libFuzzer targets under fuzz/ (needs Clang)" OFF)
# The Python module shipman (python/, docs/python.md): AUTO builds it when pybind11, the
# Python headers and NumPy are found (setup.sh installs them), ON requires them, OFF skips it.
set(SHIPMAN_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set_property(CACHE SHIPMAN_PYTHON PROPERTY STRINGS AUTO ON OFF)

# Dependencies. The engine's public headers need only nlohmann_json; fmt and toml++ are
# linked privately (and so are needed at link time by users of the static engine, which the
# installed shipmanConfig.cmake and shipman-engine.pc provide); Eigen and Boost.Odeint are
# header-only and used inside the .cpp files only. PLplot is the plots library's alone.
find_package(PkgConfig REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(SHIPMAN_PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)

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

# The libraries (docs/library.md). Two static libraries, so that a program that does not
# plot does not link PLplot:
#   shipman::engine  model, maneuvers, analysis, ship and study files, results JSON/CSV,
#                    the text report, the prediction, IMO, studies (no plots);
#   shipman::plots   PLplot figures, the HTML report with its inlined plots, study plots;
#   shipman::shipman both, for existing users.
# Static, not shared: no ABI to keep stable across 0.x versions, no rpath to manage; a
# consumer pays only fmt and toml++ at link time, which find_package(shipman) and
# pkg-config name for it. One source file per line.
set(SHIPMAN_ENGINE_SOURCES
  src/core/errors.cpp
  src/core/units.cpp
  src/core/nearest_name.cpp
  src/core/state.cpp
  src/core/atomic_file.cpp
  src/core/output_directory.cpp
  src/core/provenance.cpp
  src/model/coefficients.cpp
  src/model/abkowitz.cpp
  src/model/straight_course.cpp
  src/model/hull_model.cpp
  src/model/mmg.cpp
  src/model/term_kernel.cpp
  src/model/force_terms.cpp
  src/model/validate.cpp
  src/model/validate_abkowitz.cpp
  src/model/validate_mmg.cpp
  src/model/validate_stopping.cpp
  src/model/published_ranges.cpp
  src/model/slipstream.cpp
  src/propulsion/open_water.cpp
  src/propulsion/xfit.cpp
  src/propulsion/thrust_polynomial.cpp
  src/propulsion/four_quadrant.cpp
  src/stopping/engine.cpp
  src/stopping/stopping_model.cpp
  src/stopping/crash_stop.cpp
  src/io/propeller_library.cpp
  src/io/stopping_tables.cpp
  src/integrate/dopri5.cpp
  src/maneuver/rudder.cpp
  src/maneuver/simulator.cpp
  src/maneuver/hull_dynamics.cpp
  src/maneuver/maneuvers.cpp
  src/analysis/stability.cpp
  src/analysis/trajectory_analysis.cpp
  src/io/ship_file.cpp
  src/io/ship_hull_abkowitz.cpp
  src/io/ship_hull_mmg.cpp
  src/io/ship_coefficients.cpp
  src/io/ship_propulsion.cpp
  src/io/ship_maneuvers.cpp
  src/io/mmg_parameter_list.cpp
  src/io/mmg_tables.cpp
  src/io/ship_overrides.cpp
  src/io/option_values.cpp
  src/io/results_json.cpp
  src/io/mmg_json.cpp
  src/io/toml_text.cpp
  src/io/toml_reader.cpp
  src/io/history_csv.cpp
  src/io/crash_stop_history.cpp
  src/report/report_document.cpp
  src/report/report_sections.cpp
  src/report/mmg_pages.cpp
  src/report/text_report.cpp
  src/report/text_report_ship.cpp
  src/report/text_report_maneuvers.cpp
  src/report/text_report_stopping.cpp
  src/prediction/spec.cpp
  src/prediction/options.cpp
  src/prediction/results.cpp
  src/prediction/validate.cpp
  src/prediction.cpp
  src/pipeline.cpp
  src/work_estimate.cpp
  src/report/output_set.cpp
  src/imo_runs.cpp
  src/analysis/imo.cpp
  src/study/study_file.cpp
  src/study/study_work.cpp
  src/study/study_random.cpp
  src/io/toml_path.cpp
  src/study/study_options.cpp
  src/study/study_cases.cpp
  src/study/monte_carlo.cpp
  src/study/case_overlays.cpp
  src/study/study_run.cpp
  src/study/metrics.cpp
  src/study/study_summary.cpp
  src/study/study_report.cpp
  src/study/study_json.cpp
  src/study/study_shards.cpp
  src/study/study_text.cpp
)
set(SHIPMAN_PLOTS_SOURCES
  src/report/figure.cpp
  src/report/figure_parts.cpp
  src/report/turning_figure.cpp
  src/report/zigzag_figure.cpp
  src/report/spiral_figure.cpp
  src/report/pull_out_figure.cpp
  src/report/speed_figure.cpp
  src/report/crash_stop_figure.cpp
  src/report/prediction_figures.cpp
  src/report/plplot_renderer.cpp
  src/report/figure_files.cpp
  src/report/html_page.cpp
  src/report/report_document_html.cpp
  src/report/html_sections_ship.cpp
  src/report/mmg_html.cpp
  src/report/html_sections_maneuvers.cpp
  src/report/html_sections_stopping.cpp
  src/report/html_report.cpp
  src/report/prediction_outputs.cpp
  src/study/study_figures.cpp
  src/study/response_figures.cpp
  src/study/study_overlays.cpp
  src/study/study_html.cpp
  src/study/study_plots.cpp
)

# The bundled four-quadrant propeller data are built into the library (no file to find at run time).
set(SHIPMAN_4Q_FILE ${PROJECT_SOURCE_DIR}/data/propellers/wageningen-b-4q.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SHIPMAN_4Q_FILE})
file(READ ${SHIPMAN_4Q_FILE} SHIPMAN_4Q_TEXT)
configure_file(cmake/wageningen_b_4q_data.hpp.in ${PROJECT_BINARY_DIR}/generated/wageningen_b_4q_data.hpp @ONLY)

add_library(shipman_engine STATIC ${SHIPMAN_ENGINE_SOURCES})
add_library(shipman::engine ALIAS shipman_engine)
set_target_properties(shipman_engine PROPERTIES EXPORT_NAME engine)
target_compile_features(shipman_engine PUBLIC cxx_std_20)
target_include_directories(shipman_engine
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
# The version outputs record (docs/results.md "provenance"): project(VERSION) is its one source.
set_property(SOURCE src/core/provenance.cpp APPEND PROPERTY COMPILE_DEFINITIONS SHIPMAN_VERSION="${PROJECT_VERSION}")
# SHA-256 of the input files (Debian nettle-dev): a plain library name, so that the
# exported static engine asks its users to link -lnettle.
find_library(SHIPMAN_NETTLE_LIBRARY nettle REQUIRED)
find_path(SHIPMAN_NETTLE_INCLUDE nettle/sha2.h REQUIRED)
target_link_libraries(shipman_engine
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE nettle tomlplusplus::tomlplusplus fmt::fmt
          $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:Boost::boost> $<BUILD_INTERFACE:shipman_warnings>)
# One engine, position-independent, for the CLI, the benchmarks, the tests and the Python
# module alike (and for a user's own shared library). -fno-semantic-interposition keeps
# what PIC alone costs away: without it GCC may not inline or bind locally a call to one
# of the engine's own exported functions (another library could interpose it), and the
# standard set took 4-8 % more CPU; with it the difference is within the noise
# (bench/README.md, "One engine, position-independent"). No shared object interposes the
# engine's symbols, so nothing relies on interposition.
set_target_properties(shipman_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(shipman_engine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)

include(cmake/python_module.cmake)

add_library(shipman_plots STATIC ${SHIPMAN_PLOTS_SOURCES})
add_library(shipman::plots ALIAS shipman_plots)
set_target_properties(shipman_plots PROPERTIES EXPORT_NAME plots)
target_include_directories(shipman_plots PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shipman_plots
  PUBLIC shipman_engine
  PRIVATE PkgConfig::SHIPMAN_PLPLOT fmt::fmt $<BUILD_INTERFACE:shipman_warnings>)

add_library(shipman INTERFACE)
add_library(shipman::shipman ALIAS shipman)
target_link_libraries(shipman INTERFACE shipman_engine shipman_plots)

# glibc's heap as the programs set it (apps/common/heap_tuning.hpp): the CLI, the benchmarks
# and the Python module's opt-in shipman.tune_heap() link it; the engine does not, and it is
# not installed (docs/library.md section 1). Position-independent, for the module.
add_library(shipman_heap_tuning STATIC apps/common/heap_tuning.cpp)
set_target_properties(shipman_heap_tuning PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(shipman_heap_tuning PUBLIC ${PROJECT_SOURCE_DIR}/apps/common)
target_link_libraries(shipman_heap_tuning PRIVATE shipman_warnings)

set(SHIPMAN_CLI_SOURCES
  apps/shipman/main.cpp
  apps/shipman/predict_command.cpp
  apps/shipman/predict_run.cpp
  apps/shipman/imo_command.cpp
  apps/shipman/check_command.cpp
  apps/shipman/study_command.cpp
  apps/shipman/option_checks.cpp
  apps/shipman/standard_output.cpp
  apps/shipman/maneuver_selection.cpp
  apps/shipman/did_you_mean.cpp
)
add_executable(shipman_cli ${SHIPMAN_CLI_SOURCES})
set_target_properties(shipman_cli PROPERTIES OUTPUT_NAME shipman)
target_link_libraries(shipman_cli PRIVATE shipman::plots CLI11::CLI11 fmt::fmt shipman_warnings)
target_link_libraries(shipman_cli PRIVATE shipman_heap_tuning)

# Installation: libraries, headers, the CLI, the bundled ships, the CMake package and the
# pkg-config files (cmake/install.cmake; docs/library.md).
include(cmake/install.cmake)

if(SHIPMAN_PYTHON_MODULE)
  add_subdirectory(python)
endif()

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
