# A program outside the shipman tree that uses the installed library (docs/library.md):
#   cmake --install <shipman build> --prefix <prefix>
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example && build-example/turning_circle <prefix>/share/shipman/ships/mariner.toml
cmake_minimum_required(VERSION 3.25)
project(turning_circle LANGUAGES CXX)

# The engine only: no plots, so PLplot is neither looked for nor linked.
find_package(shipman 0.1 CONFIG REQUIRED COMPONENTS engine)

add_executable(turning_circle main.cpp)
target_link_libraries(turning_circle PRIVATE shipman::engine)  # also sets C++20
