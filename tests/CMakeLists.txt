find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(shipman_tests
  unit/test_units.cpp
  unit/test_model.cpp
  unit/test_mmg_model.cpp
  unit/test_hull_registry.cpp
  unit/test_rudder.cpp
  unit/test_integrators.cpp
  unit/test_analysis.cpp
  unit/test_imo.cpp
  unit/test_output_files.cpp
  unit/test_output_directory.cpp
  unit/test_output_set.cpp
  unit/test_history_csv.cpp
  unit/test_validate.cpp
  unit/test_enum_names.cpp
  unit/test_xfit_speeds.cpp
  unit/test_ship_overrides.cpp
  unit/test_provenance.cpp
  unit/test_force_terms.cpp
  unit/test_thrust_polynomial.cpp
  unit/test_slipstream.cpp
  unit/test_published_ranges.cpp
  unit/test_monomial_grammar.cpp
  unit/test_forms_loader.cpp
  unit/test_mmg_report.cpp
  unit/test_mmg_loader.cpp
  unit/test_crash_stop.cpp
  unit/test_stopping_loader.cpp
  unit/test_stopping_validate.cpp
  unit/test_crash_stop_outputs.cpp
  golden/test_xfit.cpp
  golden/test_stability.cpp
  golden/test_turning.cpp
  golden/test_esso_osaka_reference.cpp
  golden/test_esso_osaka.cpp
  golden/test_gms_inland_reference.cpp
  golden/test_gms_inland.cpp
  golden/test_kvlcc2.cpp
  golden/test_crash_stop_tanker.cpp
  golden/test_crash_stop_properties.cpp
  property/test_properties.cpp
  property/test_modern_maneuvers.cpp
  property/test_mmg_symmetry.cpp
)
# The engine alone: these tests never plot, so they also prove it links without PLplot.
target_link_libraries(shipman_tests PRIVATE shipman::engine Eigen3::Eigen GTest::gtest_main shipman_warnings tomlplusplus::tomlplusplus)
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
shipman_cli_test(check_kvlcc2_mmg 0 "OK: .*MMG model, self-propulsion n_P = 11\\.85 rev/s \\(solved for X = 0 at u0\\)"
                 ${SHIPMAN_EXE} check ${PROJECT_SOURCE_DIR}/data/ships/kvlcc2-model.toml)
shipman_cli_test(predict_mariner_stdout 0 "TURNING CIRCLE PARAMETERS" ${SHIPMAN_EXE} predict ${MARINER})
shipman_cli_test(predict_classic_page4 0 "35.0      1818     -1214      1833      2817      111      239     -2832      1412     -8.8     9.42"
                 ${SHIPMAN_EXE} predict ${MARINER} --classic)
shipman_cli_test(predict_json_stdout 0 "\"turning_parameters\"" ${SHIPMAN_EXE} predict ${MARINER} --json)
shipman_cli_test(missing_file 2 "does not exist|File does not exist" ${SHIPMAN_EXE} predict /nonexistent.toml)
shipman_cli_test(imo_help 0 "MSC.137" ${SHIPMAN_EXE} imo --help)
shipman_cli_test(imo_mariner 0 "TURNING ABILITY, PORT: TACTICAL DIAMETER +5.2.2 +5.32 L +5.00 L +-0.32 L +FAIL"
                 ${SHIPMAN_EXE} imo ${MARINER})
# 5.5 on the MARINER's [stopping]: the value and verdict, the measures and what they rest on.
shipman_cli_test(imo_stopping_assessed 0 "STOPPING ABILITY: TRACK REACH +5\\.5 +[0-9]+\\.[0-9]+ L +15\\.00 L +[0-9]+\\.[0-9]+ L +PASS"
                 ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_stopping_engine 0 "^    ENGINE: +STEAM TURBINE" ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_stopping_propeller 0 "^    PROPELLER: +WAGENINGEN B4-70 AT P/D 0\\.96" ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_stopping_reversal 0 "^  SHAFT REVERSAL TIME \\(N = 0\\) \\.+ +[0-9]+\\.[0-9] SEC" ${SHIPMAN_EXE} imo ${MARINER})
# Without a [stopping] table the table says why.
shipman_cli_test(imo_stopping_not_assessed 0 "STOPPING ABILITY IS NOT ASSESSED: THE SHIP FILE HAS NO \\[STOPPING\\] TABLE"
                 ${SHIPMAN_EXE} imo ${PROJECT_SOURCE_DIR}/data/ships/mariner-hy5.toml)
shipman_cli_test(predict_crash_stop_page 0 "CRASH STOP: FULL ASTERN ORDERED AT TIME 0 FROM 15\\.00 KNOTS"
                 ${SHIPMAN_EXE} predict ${MARINER} --maneuvers stopping)
shipman_cli_test(maneuvers_stopping_and_no_stopping 2 "names stopping and --no-stopping removes it"
                 ${SHIPMAN_EXE} predict ${MARINER} --maneuvers stopping --no-stopping)
shipman_cli_test(imo_json 0 "\"verdict\": \"fail\"" ${SHIPMAN_EXE} imo ${MARINER} --json)
shipman_cli_test(imo_hy5 0 "L/V = 20.9 SEC" ${SHIPMAN_EXE} imo ${PROJECT_SOURCE_DIR}/data/ships/mariner-hy5.toml)
shipman_cli_test(predict_report_imo_page 0 "IMO MANOEUVRABILITY CRITERIA .* PAGE" ${SHIPMAN_EXE} predict ${MARINER})
shipman_cli_test(predict_pull_out_verdict 0 "DIRECTIONALLY STABLE" ${SHIPMAN_EXE} predict ${MARINER} --no-imo --no-spiral)
shipman_cli_test(bad_pull_out_option 1 "--pull-out: a pull-out needs a non-zero rudder angle" ${SHIPMAN_EXE} predict ${MARINER} --pull-out 0)
shipman_cli_test(bad_reverse_spiral_option 1 "--reverse-spiral: expected FROM,TO,STEP" ${SHIPMAN_EXE} predict ${MARINER} --reverse-spiral -0.5,0.5,0)
# Plausible-but-suspicious data: a warning naming file, line and key; the run goes on.
shipman_cli_test(warn_coefficient_sign 0 "warn_sign.toml:70: coefficients.YV: YV > 0 is unusual" ${SHIPMAN_EXE} check ${BAD}/warn_sign.toml)
shipman_cli_test(warn_coefficient_magnitude 4 "warn_magnitude.toml:89: coefficients.NV: -26350 \\(x 1e-5\\) is 25.1 times the largest magnitude of NV in the bundled published sets, 1050 \\(x 1e-5\\) from .ESSO OSAKA"
                 ${SHIPMAN_EXE} check ${BAD}/warn_magnitude.toml)
shipman_cli_test(warn_slow_gear 0 "warn_slow_gear.toml:47: steering.rate: the rudder takes 32.5 s from 35 deg on one side to 30 deg on the other .*SOLAS II-1/29.3.2"
                 ${SHIPMAN_EXE} check ${BAD}/warn_slow_gear.toml)
# A diverging ship names its cause: check refuses implausible forces (exit 1) and says a
# ship whose trial maneuvers diverge will diverge (exit 4); predict warns once per cause.
shipman_cli_test(check_divergent_huge 1 "divergent_huge.toml:90: coefficients.NVVV: the term NVVV v'\\^3 of the yaw moment N is .*the prediction will diverge"
                 ${SHIPMAN_EXE} check ${BAD}/divergent_huge.toml)
shipman_cli_test(check_divergent 4 "3 maneuvers failed: the turning radius fell below half the ship length.*coefficients.NR \\(.*divergent.toml:93\\)" ${SHIPMAN_EXE} check ${BAD}/divergent.toml)
shipman_cli_test(predict_divergent_huge_once 4 "warning: 30 maneuvers failed: the state became non-finite .*coefficients.NVVV \\(.*divergent_huge.toml:90\\) times v'\\^3 = -1.25e\\+302.*IMO zig-zag \\(4 runs\\)"
                 ${SHIPMAN_EXE} predict ${BAD}/divergent_huge.toml)
shipman_cli_test(imo_verdict_needs_every_criterion 0 "VERDICT: MEETS ALL 12 CRITERIA WITHIN THE MODEL'S SCOPE|VERDICT: FAILS" ${SHIPMAN_EXE} imo ${MARINER})
shipman_cli_test(imo_no_forces_no_verdict 0 "VERDICT: NO VERDICT: 12 OF 12 CRITERIA WITHIN THE MODEL'S SCOPE NOT ASSESSED \\(NONE WAS ASSESSED"
                 ${SHIPMAN_EXE} imo ${BAD}/warn_no_forces.toml)
shipman_cli_test(imo_no_forces_json_null 0 "\"passes\": null" ${SHIPMAN_EXE} imo ${BAD}/warn_no_forces.toml --json)
shipman_cli_test(report_undefined_slope 0 "SLOPE OF R-D CURVE = UNDEFINED" ${SHIPMAN_EXE} predict ${BAD}/warn_no_forces.toml --no-imo --no-spiral)
add_test(NAME cli.report_no_inf_nan
         COMMAND bash -c "! \"$1\" predict \"$2\" 2>/dev/null | grep -Ei '(^|[^a-z])(inf|nan)([^a-z]|$)'" _ ${SHIPMAN_EXE} ${BAD}/warn_no_forces.toml)
shipman_cli_test(warn_unstable 0 "stability criterion C = .* is not positive" ${SHIPMAN_EXE} check ${BAD}/warn_sign.toml)
# An option the run would ignore is a usage error (docs/cli.md, "Options that would be ignored").
shipman_cli_test(bad_ignored_no_plots 2 "--no-plots: only with -o DIR" ${SHIPMAN_EXE} predict ${MARINER} --no-plots)
shipman_cli_test(bad_ignored_json_with_output 2 "--json: prints results.json to standard output, so only without -o" ${SHIPMAN_EXE} predict ${MARINER} --json -o ${CMAKE_CURRENT_BINARY_DIR}/never-written)
shipman_cli_test(bad_ignored_rtol_classic 2 "--rtol: has no effect with the classic integrator" ${SHIPMAN_EXE} predict ${MARINER} --classic --rtol 1e-6)
shipman_cli_test(bad_ignored_step_adaptive 2 "--step: has no effect with the adaptive integrator" ${SHIPMAN_EXE} predict ${MARINER} --step 0.5)
shipman_cli_test(bad_ignored_imo_rtol_classic 2 "--rtol: has no effect with --classic" ${SHIPMAN_EXE} imo ${MARINER} --classic --rtol 1e-6)
shipman_cli_test(bad_spiral_step_time_negative 2 "--spiral-max-step-time: expected a number above 0, found -1" ${SHIPMAN_EXE} predict ${MARINER} --spiral-max-step-time -1)
shipman_cli_test(bad_rtol_option 2 "--rtol: expected a tolerance from 1e-14 to 1e-2, found 0" ${SHIPMAN_EXE} predict ${MARINER} --rtol 0)
# Histories at an interval and the plot convention (docs/results.md section 5, docs/plots.md section 1).
shipman_cli_test(bad_history_interval_form 2 "--history-interval: expected a number of seconds or \"step\", found \"often\""
                 ${SHIPMAN_EXE} predict ${MARINER} --history-interval often)
shipman_cli_test(bad_history_interval_range 2 "--history-interval: expected an interval in seconds, 1e-3 to 1e5 .*found -1"
                 ${SHIPMAN_EXE} predict ${MARINER} --history-interval -1)
shipman_cli_test(bad_history_interval_classic 1 "--history-interval: with the classic integrator, a whole number of its 1 s steps, found 2.5"
                 ${SHIPMAN_EXE} predict ${MARINER} --classic --history-interval 2.5)
shipman_cli_test(bad_plot_convention 2 "--plot-convention: .*starboard-positive"
                 ${SHIPMAN_EXE} predict ${MARINER} --plot-convention starboard)
shipman_cli_test(bad_zigzag_side 1 "--zigzag: expected RUDDER/HEADING" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/sideways)
shipman_cli_test(bad_spiral_dsm_count 1 "--spiral-dsm: expected 4 angles DSM1..DSM4, found 3" ${SHIPMAN_EXE} predict ${MARINER} --spiral-dsm 25,0,-25)
shipman_cli_test(bad_turning_rudder 1 "--turning-rudders: rudder angle 50 deg exceeds steering.max_angle \\(40 deg\\)" ${SHIPMAN_EXE} predict ${MARINER} --turning-rudders 50)
shipman_cli_test(bad_unknown_option 2 "The following argument was not expected: --frobnicate" ${SHIPMAN_EXE} predict ${MARINER} --frobnicate)
shipman_cli_test(bad_zigzag_option 1 "--zigzag: expected RUDDER/HEADING" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20x20)
# --set KEY=VALUE (docs/cli.md): problems name the option and the key.
shipman_cli_test(bad_set_value 1 "--set: steering.rate: must be positive, found \"-2 deg/s\"" ${SHIPMAN_EXE} predict ${MARINER} "--set=steering.rate=-2 deg/s")
shipman_cli_test(bad_set_unknown_key 1 "--set: coefficients.NRDTO: unknown key \\(did you mean \"NRDOT\"\\?\\)" ${SHIPMAN_EXE} predict ${MARINER} --set coefficients.NRDTO=70)
shipman_cli_test(bad_set_form 2 "--set: expected KEY=VALUE .* found \"coefficients.NRDOT\" \\(no =\\)" ${SHIPMAN_EXE} predict ${MARINER} --set coefficients.NRDOT)
shipman_cli_test(bad_set_index 1 "--set: maneuvers.zigzag\\[5\\].rudder_deg: index 5 is past the end of zigzag \\(2 elements\\)" ${SHIPMAN_EXE} predict ${MARINER} "--set=maneuvers.zigzag[5].rudder_deg=10")
shipman_cli_test(bad_set_option 1 "--set: options.rtol: expected a tolerance from 1e-14 to 1e-2, found 0" ${SHIPMAN_EXE} predict ${MARINER} --set options.rtol=0)
shipman_cli_test(bad_set_imo 1 "--set: steering.max_angle: must be at most 90 deg" ${SHIPMAN_EXE} imo ${MARINER} "--set=steering.max_angle=120 deg")
# --set over the [stopping] tables (issue 14): the value reaches the crash stop; a bad one names the option and key.
shipman_cli_test(set_stopping_allowance 0 "STOPPING ABILITY: TRACK REACH +5.5 +[0-9.]+ L +20.00 L" ${SHIPMAN_EXE} imo ${MARINER} --set stopping.large_ship_allowance=true)
shipman_cli_test(bad_set_stopping_value 1 "--set: stopping.engine.astern_power: expected astern power / rated power in \\(0, 2\\], found -0.3" ${SHIPMAN_EXE} imo ${MARINER} --set stopping.engine.astern_power=-0.3)
shipman_cli_test(bad_set_stopping_series 1 "mariner.toml:[0-9]+: propeller.pitch_ratio: expected P/D within the B4-55 series. tabulated pitch ratios \\(1\\), found 0.96" ${SHIPMAN_EXE} predict ${MARINER} --set stopping.propeller.series=B4-55)
shipman_cli_test(set_warning_at_option 0 "warning: --set: coefficients.YV: YV > 0 is unusual" ${SHIPMAN_EXE} predict ${MARINER} --set coefficients.YV=400 --maneuvers turning --turning-rudders 35 --json)
shipman_cli_test(set_warning_keeps_file_line 0 "warning: [^ ]*warn_sign.toml:70: coefficients.YV: YV > 0 is unusual" ${SHIPMAN_EXE} predict ${BAD}/warn_sign.toml --set coefficients.NRDOT=80 --maneuvers turning --turning-rudders 35 --json)
add_test(NAME cli.set_and_maneuvers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/set_and_maneuvers.sh ${SHIPMAN_EXE} ${MARINER})
# --maneuvers: one table of names; contradictions are usage errors.
shipman_cli_test(bad_maneuvers_name 2 "--maneuvers: unknown maneuver \"zigzg\" \\(did you mean \"zigzag\"\\?\\). expected a comma-separated list of turning, zigzag, spiral, reverse-spiral, pull-out, imo" ${SHIPMAN_EXE} predict ${MARINER} --maneuvers turning,zigzg)
shipman_cli_test(bad_maneuvers_removed 2 "--maneuvers: names spiral and --no-spiral removes it" ${SHIPMAN_EXE} predict ${MARINER} --maneuvers spiral --no-spiral)
shipman_cli_test(bad_maneuvers_ignored_option 2 "--maneuvers: does not name zigzag, so --zigzag would be ignored" ${SHIPMAN_EXE} predict ${MARINER} --maneuvers turning --zigzag 10/10)
# "Did you mean" for mistyped subcommands and options.
shipman_cli_test(did_you_mean_subcommand 2 "unknown subcommand \"predct\" \\(did you mean \"predict\"\\?\\)" ${SHIPMAN_EXE} predct ${MARINER})
shipman_cli_test(did_you_mean_option 2 "unknown option \"--rtl\" for predict \\(did you mean \"--rtol\"\\?\\)" ${SHIPMAN_EXE} predict ${MARINER} --rtl 1e-6)
shipman_cli_test(did_you_mean_study_option 2 "unknown option \"--job\" for study \\(did you mean \"--jobs\"\\?\\)" ${SHIPMAN_EXE} study ${PROJECT_SOURCE_DIR}/examples/power_plant/study.toml --job 2 --list)
shipman_cli_test(did_you_mean_far_name 2 "unknown subcommand \"foo\". the subcommands are predict, imo, check, study, merge" ${SHIPMAN_EXE} foo)
# The docs: every subcommand's --help and docs/cli.md list the same options.
add_test(NAME cli.help_parity COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_parity.py ${SHIPMAN_EXE} ${PROJECT_SOURCE_DIR}/docs/cli.md)
shipman_cli_test(predict_help_footer 0 "each maneuver option above replaces" ${SHIPMAN_EXE} predict --help)
shipman_cli_test(report_principal 0 "PRINCIPAL SHIP DATA \\(IN CONDITION TESTED\\)" ${SHIPMAN_EXE} predict ${MARINER} --maneuvers turning --turning-rudders 35)
shipman_cli_test(report_si_kilonewtons 0 "KNOTS +kW +kN +kN +kN\\*m +RPM +kN" ${SHIPMAN_EXE} predict ${MARINER} --set ship.report_units=si --maneuvers turning --turning-rudders 35)
# Every number is checked where it is read (issue 11 item 3): never exit 70, never a run.
shipman_cli_test(bad_nan_option 2 "--pull-out: expected a finite number, found nan" ${SHIPMAN_EXE} predict ${MARINER} --pull-out nan --no-pull-out)
shipman_cli_test(bad_huge_option 2 "--turning-circle: expected a finite number, found 1e400" ${SHIPMAN_EXE} predict ${MARINER} --turning-circle 1e400)
shipman_cli_test(bad_spiral_step_time_nan 2 "--spiral-max-step-time: expected a finite number, found nan" ${SHIPMAN_EXE} predict ${MARINER} --spiral-max-step-time nan)
shipman_cli_test(bad_zigzag_heading_inf 1 "--zigzag: HEADING: expected a heading change above 0 and below 180 deg, found inf" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/inf)
shipman_cli_test(bad_zigzag_empty_field 1 "--zigzag: expected RUDDER/HEADING.*\\(empty field\\)" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/port/)
shipman_cli_test(bad_memory_limit_env 1 "SHIPMAN_MEMORY_LIMIT_GB: expected a number of gigabytes" ${CMAKE_COMMAND} -E env SHIPMAN_MEMORY_LIMIT_GB=nan ${SHIPMAN_EXE} predict ${MARINER})
# Work and memory bounds (issue 11 item 4): refused before anything runs, saying how much.
shipman_cli_test(bad_work_tiny_step 1 "--step: the histories could take up to 51.7 GB of memory" ${SHIPMAN_EXE} predict ${MARINER} --classic --step 0.001)
shipman_cli_test(bad_work_long_zigzag 1 "--zigzag: the histories could take up to .* GB of memory .*a zig-zag of up to 1e\\+07 s" ${SHIPMAN_EXE} predict ${MARINER} --zigzag 20/20/port/1e7)

# Bad input: one clear message naming file, line and key; nothing is written.
foreach(case_regex
    "missing_coefficients|missing_coefficients.toml: coefficients: missing section \\[coefficients\\]"
    "unknown_key|unknown_key.toml:11: particulars.lenght_between_perpendiculars: unknown key \\(did you mean \"length_between_perpendiculars\"\\?\\)"
    "non_numeric|non_numeric.toml:70: coefficients.YV: expected a number, found the string"
    "non_finite|non_finite.toml:89: coefficients.NV: expected a finite number"
    "ehp_not_increasing|ehp_not_increasing.toml:38: resistance.speed\\[2\\]: values must be strictly increasing"
    "few_ehp_points|few_ehp_points.toml:38: resistance.speed: the cubic fit .* needs at least 4 speeds"
    "propeller_range|propeller_range.toml:42: open_water.J: the X fit needs at least 4 speeds of the EHP table with a propeller operating point, found 3: at 7.00, 8.00, .* kn the power-plant law .* no operating point inside the open-water table"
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
    "slow_rudder|slow_rudder.toml:47: steering.rate: must be at least 0.1 deg/s, found \"1e-300 deg/s\"; .*SOLAS II-1/29.4.2"
    "empty|empty.toml: ship: missing section \\[ship\\]"
    "binary|binary.toml:1: not valid TOML"
    "duplicate_monomial|duplicate_monomial.toml:77: coefficients.YRVV: YVVR \\(line 72\\) and YRVV \\(line 77\\) are the same term, Y times v'\\^2 r'; give it once"
    "degree_too_high|degree_too_high.toml:91: coefficients.NVVVRRU: unknown key: degree 6 is beyond the model's expansion: degree 4 at most, 5 with a factor U"
    "slipstream_without_thrust_polynomial|slipstream_without_thrust_polynomial.toml:46: rudder.inflow: \"slipstream\" needs the propeller revolutions: give \\[propulsion\\] form = \"thrust_polynomial\""
    "resistance_with_thrust_polynomial|resistance_with_thrust_polynomial.toml:64: resistance: given with \\[propulsion\\] form = \"thrust_polynomial\""
    "torque_exponent_without_torque|torque_exponent_without_torque.toml:55: propulsion.torque: missing; revolutions_law = \"torque_exponent\" needs the torque form"
    "separate_rigid_body_without_mass|separate_rigid_body_without_mass.toml:36: model.mass_prime: missing; with model.rigid_body = \"separate\""
    "slipstream_key_with_ship_inflow|slipstream_key_with_ship_inflow.toml:47: rudder.area: only allowed with inflow = \"slipstream\""
    "mmg_missing_key|mmg_missing_key.toml:33: mmg.hull.N_r: missing; expected a number"
    "mmg_unknown_key|mmg_unknown_key.toml:46: mmg.hull.Nr: unknown key \\(did you mean \"N_r\"\\?\\)"
    "mmg_abkowitz_table|mmg_abkowitz_table.toml:77: coefficients: \\[coefficients\\] belongs to the Abkowitz model; with \\[model\\] type = \"mmg\""
    "mmg_without_type|mmg_without_type.toml:23: mmg: the \\[mmg\\] tables need \\[model\\] type = \"mmg\""
    "mmg_wake_fraction|mmg_wake_fraction.toml:56: mmg.propeller.w_P0: the wake fraction w_P0 must lie in \\[0, 1\\), found 1"
    "mmg_propeller_wider_than_rudder|mmg_propeller_wider_than_rudder.toml:65: mmg.rudder.H_R: eta = D_P/H_R is the share of the rudder span in the propeller race and must be at most 1"
    "mmg_lift_gradient_twice|mmg_lift_gradient_twice.toml:71: mmg.rudder.aspect_ratio: give f_alpha or aspect_ratio"
    "mmg_kt_two_numbers|mmg_kt_two_numbers.toml:54: mmg.propeller.K_T: expected the three coefficients \\[k0, k1, k2\\] of K_T = k0 \\+ k1 J \\+ k2 J\\^2, found 2 numbers"
    "stopping_unknown_series|stopping_unknown_series.toml:136: stopping.propeller.series: unknown series; expected one of the bundled ones, B3-65, B4-40, B4-55, B4-70, B4-85, B4-100, B5-75, B6-80, B7-85; found \"B4-75\""
    "stopping_pitch_ratio_outside|stopping_pitch_ratio_outside.toml:137: stopping.propeller.pitch_ratio: expected P/D within the B4-70 series' tabulated pitch ratios \\(0.5, 0.6, 0.8, 1, 1.2, 1.4\\), found 1.45: it is not extrapolated"
    "stopping_series_and_coefficients|stopping_series_and_coefficients.toml:138: stopping.propeller.ct_a: expected a bundled series or the coefficients ct_a, ct_b, cq_a, cq_b, found both \\(series at line 136\\)"
    "stopping_missing_engine_key|stopping_missing_engine_key.toml:146: stopping.engine.torque_limit: missing; expected astern torque limit / ahead torque, a number"
    "stopping_engine_type_missing|stopping_engine_type_missing.toml:139: stopping.engine.type: missing; expected one of \"turbine\" \"diesel\" \"revolutions\"")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  add_test(NAME cli.bad.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh ${SHIPMAN_EXE} ${BAD}/${case}.toml "${regex}")
endforeach()

add_test(NAME cli.sigint_keeps_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigint.sh ${SHIPMAN_EXE} ${MARINER})
add_test(NAME cli.sigint_during_long_write COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigint_long_write.sh ${SHIPMAN_EXE} ${MARINER})
# Output sets survive a kill at any instant (docs/faults.md): fewer trials under the
# sanitizers, whose runs are many times slower.
if(SHIPMAN_SANITIZE)
  set(SHIPMAN_KILL_TRIALS 4)
else()
  set(SHIPMAN_KILL_TRIALS 12)
endif()
add_test(NAME cli.random_kill
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/random_kill.py ${SHIPMAN_EXE} ${MARINER}
                 ${CMAKE_CURRENT_SOURCE_DIR}/study/small_monte_carlo.toml ${SHIPMAN_KILL_TRIALS})
foreach(mode stdout concurrent full_disk read_only)
  add_test(NAME cli.faults.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults.sh ${mode} ${SHIPMAN_EXE} ${MARINER}
                   ${CMAKE_CURRENT_SOURCE_DIR}/study/small_monte_carlo.toml)
  set_tests_properties(cli.faults.${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME cli.histories COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/histories.sh ${SHIPMAN_EXE} ${MARINER})
set_tests_properties(cli.histories PROPERTIES TIMEOUT 180)
add_test(NAME cli.outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs.sh ${SHIPMAN_EXE} ${MARINER} ${BAD}/divergent.toml)
# The MMG hull model through the program: predict and imo on the bundled KVLCC2 model.
add_test(NAME cli.kvlcc2_predict_imo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kvlcc2.sh ${SHIPMAN_EXE} ${PROJECT_SOURCE_DIR}/data/ships/kvlcc2-model.toml)

# Studies (issue 4)
add_executable(shipman_study_tests study/test_study.cpp study/test_findings.cpp study/test_mmg_study.cpp
               study/test_stopping_study.cpp)
target_link_libraries(shipman_study_tests PRIVATE shipman::engine GTest::gtest_main shipman_warnings)
target_compile_definitions(shipman_study_tests PRIVATE
  SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHIPMAN_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden/data")
gtest_discover_tests(shipman_study_tests DISCOVERY_TIMEOUT 60)
# merge reads shards as untrusted input (issue 24 item 4: D11, N11)
add_executable(shipman_merge_tests study/test_merge.cpp)
target_link_libraries(shipman_merge_tests PRIVATE shipman::engine GTest::gtest_main shipman_warnings)
gtest_discover_tests(shipman_merge_tests DISCOVERY_TIMEOUT 60)
add_executable(shipman_study_plot_tests study/test_study_plots.cpp)
target_link_libraries(shipman_study_plot_tests PRIVATE shipman::plots GTest::gtest_main shipman_warnings)
target_compile_definitions(shipman_study_plot_tests PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shipman_study_plot_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX study.)
shipman_cli_test(study_help 0 "--shard" ${SHIPMAN_EXE} study --help)
shipman_cli_test(merge_help 0 "same study" ${SHIPMAN_EXE} merge --help)
shipman_cli_test(study_list 0 "OK: .*3 cases \\(cases\\)" ${SHIPMAN_EXE} study ${PROJECT_SOURCE_DIR}/examples/power_plant/study.toml -o unused --list)
shipman_cli_test(study_memory_bound 1 "--jobs: the cases running at once could take up to .* above the limit of 1 MB"
                 ${CMAKE_COMMAND} -E env SHIPMAN_MEMORY_LIMIT_GB=0.001 ${SHIPMAN_EXE} study
                 ${PROJECT_SOURCE_DIR}/examples/power_plant/study.toml -o ${CMAKE_CURRENT_BINARY_DIR}/study_memory_bound)
# Refused from the first case, before the other 999999 are built (minutes): the timeout shows it.
shipman_cli_test(study_refused_early 1 "--jobs: the cases running at once could take up to .* above the limit of 2.0 GB"
                 ${CMAKE_COMMAND} -E env SHIPMAN_MEMORY_LIMIT_GB=2 ${SHIPMAN_EXE} study
                 ${CMAKE_CURRENT_SOURCE_DIR}/study/huge_monte_carlo.toml --jobs 2 -o ${CMAKE_CURRENT_BINARY_DIR}/study_refused_early)
set_tests_properties(cli.study_refused_early PROPERTIES TIMEOUT 30)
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
    "mmg_unknown_key|mmg_unknown_key.toml:8: mmg.rudder.gamma_R_minsu: unknown key \\(did you mean \"gamma_R_minus\"\\?\\)"
    "denormal_grid|resistance.speed: the EHP table \\(7 to 15 kn\\) must include the approach speed 1e-320 kn")
  string(REPLACE "|" ";" parts "${case_regex}")
  list(GET parts 0 case)
  list(GET parts 1 regex)
  add_test(NAME cli.study.bad.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/bad/${case}.toml "${regex}" study)
endforeach()
add_test(NAME cli.provenance COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/provenance.sh ${SHIPMAN_EXE} ${MARINER})
add_test(NAME cli.study.jobs_shards_merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/cli_study.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/small_monte_carlo.toml)
# The same over the parameters of an MMG ship (issue 13): the KVLCC2 7 m model.
add_test(NAME cli.study.mmg_jobs_shards_merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/cli_study.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/small_mmg_monte_carlo.toml
                 mmg.hull.N_r)
# Forged shards (issue 24 item 4: D11, N11): refused, naming the shard file and the case.
add_test(NAME cli.study.merge_forged_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/merge_forged.sh ${SHIPMAN_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/study/small_monte_carlo.toml)

# Plots and HTML report (issue 3)
add_subdirectory(report)
add_test(NAME repo.self_contained COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repo/self_contained.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(repo.self_contained PROPERTIES SKIP_RETURN_CODE 77)
# The magnitude warning's table (src/model/published_ranges.inc) is made from data/ships/*.toml.
add_test(NAME repo.published_ranges COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/published_ranges.py ${PROJECT_SOURCE_DIR})
add_test(NAME repo.results_excerpt COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/results_excerpt.py ${SHIPMAN_EXE} ${PROJECT_SOURCE_DIR}/docs/results.md)
# The layers include one way (docs/conventions.md, "Layers"): the component include graph has no cycle.
add_test(NAME repo.include_graph COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/include_graph.py ${PROJECT_SOURCE_DIR})
# No source file under src/, include/, apps/ or python/ over 600 lines (issue 22); it prints
# the offenders.
add_test(NAME repo.file_lengths COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/file_lengths.py ${PROJECT_SOURCE_DIR})
# Every "docs/FILE.md section N" in src/, include/, apps/ and python/ names a heading of FILE.md (issue 22).
add_test(NAME repo.doc_citations COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/repo/doc_citations.py ${PROJECT_SOURCE_DIR})

# The Python module (issue 15, docs/python.md): pytest, against the module built in the tree
# and the CLI, whose results it must equal.
if(SHIPMAN_PYTHON_MODULE)
  foreach(name results overrides errors study plots_version crash_stop)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;SHIPMAN_EXE=$<TARGET_FILE:shipman_cli>;SHIPMAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # A study on a dask LocalCluster (issue 23 item 7): its shards merged equal a single run.
  # Skipped (pytest's exit 5, its reason printed) only where dask.distributed is not importable;
  # setup.sh installs it.
  add_test(NAME python.dask
           COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_dask.py)
  set_tests_properties(python.dask PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 5 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;SHIPMAN_EXE=$<TARGET_FILE:shipman_cli>;SHIPMAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The README's `pip install .` route in a temporary venv (tests/package/pip_install.sh).
  add_test(NAME package.pip_install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/pip_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  # Label `slow`: it builds the whole engine again as the module (6 to 20 minutes on two cores);
# .ci/run runs it in its first pass only.
set_tests_properties(package.pip_install PROPERTIES TIMEOUT 1500 LABELS slow)
endif()
# The example notebook (examples/mariner.ipynb), run headless with nbclient as a user's Jupyter
# would: no cell may raise, the turning circle and the Monte-Carlo histogram must show
# (tests/notebook/execute_notebook.py). The executed copy is left in the build directory.
if(SHIPMAN_PYTHON_MODULE)
  add_test(NAME examples.notebook
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/notebook/execute_notebook.py
                   ${PROJECT_SOURCE_DIR}/examples/mariner.ipynb ${CMAKE_CURRENT_BINARY_DIR}/mariner.executed.ipynb)
  set_tests_properties(examples.notebook PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
else()
  add_test(NAME examples.notebook
           COMMAND sh -c "echo 'examples.notebook: skipped: the Python module is not built in this build (SHIPMAN_PYTHON=${SHIPMAN_PYTHON}; see the configure message and docs/python.md section 1)'; exit 77")
  set_tests_properties(examples.notebook PROPERTIES SKIP_RETURN_CODE 77)
endif()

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
# The KVLCC2 MMG reference (tests/golden/data/kvlcc2_mmg_reference.csv) is what the
# independent Python implementation computes (issue 13): recomputed and compared here.
# The bundled four-quadrant B-series table (issue 14) against a second copy, Tabaczek &
# Bugalski's locked-screw values, the first-quadrant polynomials and an outlier search.
add_test(NAME golden.b_series_4q_table
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/reference/b_series_4q_check.py
                 ${PROJECT_SOURCE_DIR}/data/propellers/wageningen-b-4q.toml)
# The crash-stop references (issue 14): the van Berlekom & Goddard tanker's surge equation
# integrated independently, and the closed-form straight stop with its ramp series,
# recomputed and compared with the stored tables.
add_test(NAME golden.tanker_crash_stop_csv
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/reference/tanker_crash_stop.py
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/data/tanker_crash_stop.csv)
add_test(NAME golden.closed_form_stop_csv
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/reference/closed_form_stop.py
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/data/closed_form_stop.csv)
add_test(NAME golden.revolutions_ramp_stop_csv
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/reference/revolutions_ramp_stop.py
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/data/revolutions_ramp_stop.csv)
add_test(NAME golden.kvlcc2_mmg_reference_csv
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/reference/mmg_reference.py
                 --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/data/kvlcc2_mmg_reference.csv)
