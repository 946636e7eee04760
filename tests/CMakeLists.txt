find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(shipman_tests
  unit/test_units.cpp
)
target_link_libraries(shipman_tests PRIVATE shipman::shipman GTest::gtest_main shipman_warnings)
target_compile_definitions(shipman_tests PRIVATE
  SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHIPMAN_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/spec/reference")
gtest_discover_tests(shipman_tests DISCOVERY_TIMEOUT 60)
