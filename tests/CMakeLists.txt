find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(shipman_tests
  unit/test_units.cpp
  unit/test_model.cpp
  unit/test_rudder.cpp
  unit/test_integrators.cpp
  unit/test_analysis.cpp
  unit/test_imo.cpp
  unit/test_output_files.cpp
  unit/test_output_set.cpp
  unit/test_validate.cpp
  golden/test_xfit.cpp
  golden/test_stability.cpp
  golden/test_turning.cpp
  property/test_properties.cpp
  property/test_modern_maneuvers.cpp
)
# The engine alone: these tests never plot, so they also prove it links without PLplot.
target_link_libraries(shipman_tests PRIVATE shipman::engine Eigen3::Eigen GTest::gtest_main shipman_warnings)
target_compile_definitions(shipman_tests PRIVATE
  SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHIPMAN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden/data")
gtest_discover_tests(shipman_tests DISCOVERY_TIMEOUT 60)

# Command-line tests: the program as a user runs it (tests/cli/expect.sh EXIT REGEX CMD...).
set(SHIPMAN_EXE $<TARGET_FILE:shipman_cli>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
set(MARINER ${PROJECT_SOURCE_DIR}/data/ships/mariner.toml)
function(shipman_cli_test name exit_code regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${exit_code} ${regex} ${ARGN})
endfunction()

shipman_cli_test(help 0 "predict +Predict" ${SHIPMAN_EXE} --help)
shipman_cli_test(predict_help 0 "--classic.*" ${SHIPMAN_EXE} predict --help)
shipman_cli_test(check_help 0 "Validate" ${SHIPMAN_EXE} check --help)
shipman_cli_test(no_command 2 "subcommand" ${SHIPMAN_EXE})
shipman_cli_test(check_mariner 0 "OK" ${SHIPMAN_EXE} check ${MARINER})
shipman_cli_test(predict_mariner_stdout 0 "TURNING CIRCLE PARAMETERS" ${SHIPMAN_EXE} predict ${MARINER})
shipman_cli_test(predict_classic_page4 0 "35.0      1818     -1214      1833      2817      111      239     -2832      1412     -8.8     9.42"
                 ${SHIPMAN_EXE} predict ${MARINER} --classic)
shipman_cli_test(predict_json_stdout 0 "\"turning_parameters\"" ${SHIPMAN_EXE} predict ${MARINER} --json)
shipman_cli_test(missing_file 2 "does not exist|File does not exist" ${SHIPMAN_EXE} predict /nonexistent.toml)
shipman_cli_test(imo_help 0 "MSC.137" ${SHIPMAN_EXE} imo --help)
shipman_cli_test(imo_mariner 0 "TURNING ABILITY, PORT: TACTICAL DIAMETER +5.2.2 +5.32 L +5.00 L +-0.32 L +FAIL"
                 ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_stopping_not_assessed 0 "STOPPING ABILITY: TRACK REACH .*NOT ASSESSED" ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_json 0 "\"verdict\": \"not assessed\"" ${SHIPMAN_EXE} imo ${MARINER} --json)
shipman_cli_test(imo_hy5 0 "L/V = 20.9 SEC" ${SHIPMAN_EXE} imo ${PROJECT_SOURCE_DIR}/data/ships/mariner-hy5.toml)
shipman_cli_test(predict_report_imo_page 0 "IMO MANOEUVRABILITY CRITERIA .* PAGE" ${SHIPMAN_EXE} predict ${MARINER})
shipman_cli_test(predict_pull_out_verdict 0 "DIRECTIONALLY STABLE" ${SHIPMAN_EXE} predict ${MARINER} --no-imo --no-spiral)
shipman_cli_test(bad_pull_out_option 1 "--pull-out: a pull-out needs a non-zero rudder angle" ${SHIPMAN_EXE} predict ${MARINER} --pull-out 0)
shipman_cli_test(bad_reverse_spiral_option 1 "--reverse-spiral: expected FROM,TO,STEP" ${SHIPMAN_EXE} predict ${MARINER} --reverse-spiral -0.5,0.5,0)
# Plausible-but-suspicious data: a warning naming file, line and key; the run goes on.
shipman_cli_test(warn_coefficient_sign 0 "warn_sign.toml:70: coefficients.YV: YV > 0 is unusual" ${SHIPMAN_EXE} check ${BAD}/warn_sign.toml)
shipman_cli_test(warn_coefficient_magnitude 0 "warn_magnitude.toml:89: coefficients.NV: -26350e-5 is more than 10 times"
                 ${SHIPMAN_EXE} check ${BAD}/warn_magnitude.toml)
shipman_cli_test(warn_unstable 0 "stability criterion C = .* is not positive" ${SHIPMAN_EXE} check ${BAD}/warn_sign.toml)
shipman_cli_test(bad_rtol_option 2 "--rtol: expected a tolerance from 1e-14 to 1e-2, found 0" ${SHIPMAN_EXE} predict ${MARINER} --rtol 0)
shipman_cli_test(bad_zigzag_side 1 "--zigzag: expected RUDDER/HEADING" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/sideways)
shipman_cli_test(bad_spiral_dsm_count 1 "--spiral-dsm: expected 4 angles DSM1..DSM4, found 3" ${SHIPMAN_EXE} predict ${MARINER} --spiral-dsm 25,0,-25)
shipman_cli_test(bad_turning_rudder 1 "--turning-rudders: rudder angle 50 deg exceeds steering.max_angle \\(40 deg\\)" ${SHIPMAN_EXE} predict ${MARINER} --turning-rudders 50)
shipman_cli_test(bad_unknown_option 2 "The following argument was not expected: --frobnicate" ${SHIPMAN_EXE} predict ${MARINER} --frobnicate)
shipman_cli_test(bad_zigzag_option 1 "--zigzag: expected RUDDER/HEADING" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20x20)
# Every number is checked where it is read (issue 11 item 3): never exit 70, never a run.
shipman_cli_test(bad_nan_option 2 "--pull-out: expected a finite number, found nan" ${SHIPMAN_EXE} predict ${MARINER} --pull-out nan --no-pull-out)
shipman_cli_test(bad_huge_option 2 "--turning-circle: expected a finite number, found 1e400" ${SHIPMAN_EXE} predict ${MARINER} --turning-circle 1e400)
shipman_cli_test(bad_spiral_step_time_nan 2 "--spiral-max-step-time: expected a finite number, found nan" ${SHIPMAN_EXE} predict ${MARINER} --spiral-max-step-time nan)
shipman_cli_test(bad_zigzag_heading_inf 1 "--zigzag: HEADING: expected a heading change above 0 and below 180 deg, found inf" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/inf)
shipman_cli_test(bad_zigzag_empty_field 1 "--zigzag: expected RUDDER/HEADING.*\\(empty field\\)" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/port/)
shipman_cli_test(bad_memory_limit_env 1 "SHIPMAN_MEMORY_LIMIT_GB: expected a number of gigabytes" ${CMAKE_COMMAND} -E env SHIPMAN_MEMORY_LIMIT_GB=nan ${SHIPMAN_EXE} predict ${MARINER})
# Work and memory bounds (issue 11 item 4): refused before anything runs, saying how much.
shipman_cli_test(bad_work_tiny_step 1 "--step: the histories could take up to 113.2 GB of memory" ${SHIPMAN_EXE} predict ${MARINER} --classic --step 0.001)
shipman_cli_test(bad_work_long_zigzag 1 "--zigzag: the histories could take up to .* GB of memory .*a zig-zag of up to 1e\\+07 s" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/port/1e7)

# Bad input: one clear message naming file, line and key; nothing is written.
foreach(case_regex
    "missing_coefficients|missing_coefficients.toml: coefficients: missing section \\[coefficients\\]"
    "unknown_key|unknown_key.toml:11: particulars.lenght_between_perpendiculars: unknown key \\(did you mean \"length_between_perpendiculars\"\\?\\)"
    "non_numeric|non_numeric.toml:70: coefficients.YV: expected a number, found the string"
    "non_finite|non_finite.toml:89: coefficients.NV: expected a finite number"
    "ehp_not_increasing|ehp_not_increasing.toml:38: resistance.speed\\[2\\]: values must be strictly increasing"
    "few_ehp_points|few_ehp_points.toml:38: resistance.speed: the cubic fit .* needs at least 4 speeds"
    "propeller_range|propeller_range.toml:42: open_water.J: at 7.00 kn .* no operating point inside the open-water table"
    "negative_length|negative_length.toml:11: particulars.length_between_perpendiculars: must be positive, found \"-528.0 ft\""
    "missing_unit|missing_unit.toml:11: particulars.length_between_perpendiculars: .*the unit is missing"
    "unknown_unit|unknown_unit.toml:23: propeller.diameter: unknown length unit \"yd\""
    "thrust_deduction|thrust_deduction.toml:27: propeller.thrust_deduction: must be in \\[0, 1\\), found 1"
    "mass_matrix|mass_matrix.toml:88: coefficients.NRDOT: NRDOT = Iz. - Nrdot. must be positive, found -82.9"
    "bad_toml|bad_toml.toml:46: not valid TOML"
    "rudder_beyond_max|rudder_beyond_max.toml:112: maneuvers.zigzag\\[0\\].rudder_deg: rudder angle 45 deg exceeds"
    "missing_required_key|missing_required_key.toml:46: steering.rate: missing; expected an angular rate"
    "open_water_not_increasing|open_water_not_increasing.toml:42: open_water.J\\[2\\]: values must be strictly increasing, found 0.5 after 0.5"
    "wake_fraction|wake_fraction.toml:26: propeller.wake_fraction: must be in \\[0, 1\\), found 1.2"
    "max_angle_90|max_angle_90.toml:49: steering.max_angle: must be at most 90 deg, found 120.0 deg"
    "zigzag_single_brackets|zigzag_single_brackets.toml:124: not valid TOML: .*cannot redefine existing table 'maneuvers.zigzag'"
    "reverse_spiral_step|reverse_spiral_step.toml:133: maneuvers.reverse_spiral.step_deg_s: must be positive, found 0"
    "wrong_type_array|wrong_type_array.toml:108: maneuvers.turning_parameter_rudder_deg: expected an array of numbers, found the string"
    "negative_rate|negative_rate.toml:47: steering.rate: must be positive, found \"-3.0 deg/s\""
    "empty|empty.toml: ship: missing section \\[ship\\]"
    "binary|binary.toml:1: not valid TOML")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  add_test(NAME cli.bad.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh ${SHIPMAN_EXE} ${BAD}/${case}.toml "${regex}")
endforeach()

add_test(NAME cli.sigint_keeps_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigint.sh ${SHIPMAN_EXE} ${MARINER})
add_test(NAME cli.outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs.sh ${SHIPMAN_EXE} ${MARINER} ${BAD}/divergent.toml)

# Studies (issue 4)
add_executable(shipman_study_tests study/test_study.cpp study/test_findings.cpp)
target_link_libraries(shipman_study_tests PRIVATE shipman::engine GTest::gtest_main shipman_warnings)
target_compile_definitions(shipman_study_tests PRIVATE
  SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHIPMAN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden/data")
gtest_discover_tests(shipman_study_tests DISCOVERY_TIMEOUT 60)
shipman_cli_test(study_help 0 "--shard" ${SHIPMAN_EXE} study --help)
shipman_cli_test(merge_help 0 "same study" ${SHIPMAN_EXE} merge --help)
shipman_cli_test(study_list 0 "OK: .*3 cases \\(cases\\)" ${SHIPMAN_EXE} study ${PROJECT_SOURCE_DIR}/examples/power_plant/study.toml -o unused --list)
shipman_cli_test(study_memory_bound 1 "--jobs: the cases running at once could take up to .* above the limit of 1 MB"
                 ${CMAKE_COMMAND} -E env SHIPMAN_MEMORY_LIMIT_GB=0.001 ${SHIPMAN_EXE} study
                 ${PROJECT_SOURCE_DIR}/examples/power_plant/study.toml -o ${CMAKE_CURRENT_BINARY_DIR}/study_memory_bound)
foreach(case_regex
    "unknown_key|unknown_key.toml:8: coefficients.NRDTO: unknown key \\(did you mean \"NRDOT\"\\?\\) \\(in case \"heavier\"\\)"
    "empty_grid|empty_grid.toml:8: grid\\[0\\].values: empty grid"
    "negative_count|negative_count.toml:7: monte_carlo.count: expected a positive whole number of samples .* found the integer -5"
    "unknown_distribution|unknown_distribution.toml:12: monte_carlo.parameter\\[0\\].distribution: unknown distribution \"lognormal\""
    "unknown_section|unknown_section.toml:9: monte_carlo.parameters: unknown key \\(did you mean \"parameter\"\\?\\)"
    "bad_value|bad_value.toml:8: steering.rate: must be positive, found \"-2 deg/s\" \\(in case \"slow gear\"\\)"
    "index_past_end|index_past_end.toml:8: maneuvers.zigzag\\[5\\].rudder_deg: index 5 is past the end of zigzag \\(2 elements\\)"
    "pattern_matches_nothing|pattern_matches_nothing.toml:10: monte_carlo.parameter\\[0\\].keys: the pattern \"coefficients.QQ\\*\" matches no numeric key"
    "huge_integer|huge_integer.toml:8: propeller.count: expected a whole number from 1 to 16, found 9.22"
    "huge_index|huge_index.toml:8: .*the index \\[99999999999999999999\\] is too large"
    "denormal_grid|resistance.speed: the EHP table \\(7 to 15 kn\\) must include the approach speed 1e-320 kn")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  add_test(NAME cli.study.bad.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/bad/${case}.toml "${regex}" study)
endforeach()
add_test(NAME cli.study.jobs_shards_merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/cli_study.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/small_monte_carlo.toml)

# Plots and HTML report (issue 3)
add_subdirectory(report)
add_test(NAME repo.self_contained COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repo/self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.self_contained PROPERTIES SKIP_RETURN_CODE 77)

# The installed package (issue 10): cmake --install into a temporary prefix, then
# examples/library built against it with find_package and with pkg-config (docs/library.md).
set(SHIPMAN_CONSUMER_FLAGS "")
if(SHIPMAN_SANITIZE)
  string(APPEND SHIPMAN_CONSUMER_FLAGS " -fsanitize=address,undefined")
endif()
if(SHIPMAN_FUZZ)
  string(APPEND SHIPMAN_CONSUMER_FLAGS " -fsanitize=fuzzer-no-link")
endif()
add_test(NAME package.installed_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/installed_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_INSTALL_LIBDIR} ${CMAKE_CXX_COMPILER} "${CMAKE_GENERATOR}" "${SHIPMAN_CONSUMER_FLAGS}")
set_tests_properties(package.installed_example PROPERTIES TIMEOUT 300)
