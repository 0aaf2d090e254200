find_package(benchmark REQUIRED)
add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE murk::solver benchmark::benchmark murk::warnings)
target_compile_definitions(solver_bench PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The speed-accuracy study (docs/tradeoff.md): a plain program.
add_executable(tradeoff tradeoff.cpp)
target_link_libraries(tradeoff PRIVATE murk::reference murk::render murk::solver yaml-cpp murk::warnings)
target_compile_definitions(tradeoff PRIVATE MURK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
