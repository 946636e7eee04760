# libFuzzer targets (configure with -DSHIPMAN_FUZZ=ON -DSHIPMAN_SANITIZE=ON
# -DCMAKE_CXX_COMPILER=clang++; fuzz/run.sh does it all).
foreach(target fuzz_ship_file fuzz_study_file fuzz_study_overrides fuzz_merge)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE shipman::engine tomlplusplus::tomlplusplus shipman_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The command line through the program's own main(), renamed.
list(TRANSFORM SHIPMAN_CLI_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE cli_sources)  # the top CMakeLists' list
add_executable(fuzz_cli_options fuzz_cli_options.cpp ${cli_sources})
set_source_files_properties(${PROJECT_SOURCE_DIR}/apps/shipman/main.cpp PROPERTIES COMPILE_DEFINITIONS main=shipman_main)
target_link_libraries(fuzz_cli_options PRIVATE shipman::plots shipman_heap_tuning CLI11::CLI11 fmt::fmt shipman_warnings)
target_link_options(fuzz_cli_options PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_cli_options PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
