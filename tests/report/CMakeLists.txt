# Plots and the HTML report (issue 3): unit tests of the figures and the page, and the
# files `shipman predict -o` writes, checked as a reader gets them (SVG parsed, PNG
# decoded, report.html rendered in headless Chromium; docs/plots.md).
add_executable(shipman_report_tests test_plots.cpp test_html_report.cpp test_report_document.cpp)
target_link_libraries(shipman_report_tests PRIVATE shipman::plots GTest::gtest_main fmt::fmt shipman_warnings)
# The document model's test reads the report layer's private headers.
target_include_directories(shipman_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(shipman_report_tests PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shipman_report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 60)

set(SHIPMAN_REPORT_CLI ${CMAKE_CURRENT_SOURCE_DIR}/cli_plots.sh)
foreach(mode outputs html print driver_missing blocked convention)
  add_test(NAME report.cli.${mode}
           COMMAND ${SHIPMAN_REPORT_CLI} ${mode} $<TARGET_FILE:shipman_cli> ${PROJECT_SOURCE_DIR}/data/ships/mariner.toml)
  set_tests_properties(report.cli.${mode} PROPERTIES TIMEOUT 180)
endforeach()
