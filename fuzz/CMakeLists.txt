# libFuzzer targets (configure with -DSHIPMAN_FUZZ=ON -DSHIPMAN_SANITIZE=ON
# -DCMAKE_CXX_COMPILER=clang++; fuzz/run.sh does it all).
foreach(target fuzz_ship_file fuzz_study_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE shipman::engine tomlplusplus::tomlplusplus shipman_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SHIPMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
