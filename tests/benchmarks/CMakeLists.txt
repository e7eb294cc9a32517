find_package(benchmark REQUIRED)

add_executable(bench_reference bench_reference.cpp)
target_link_libraries(bench_reference PRIVATE magmpc_reference benchmark::benchmark)
target_compile_definitions(bench_reference PRIVATE MAGMPC_SHARED_DIR="${MAGMPC_SHARED_DIR}")
magmpc_strict_cxx(bench_reference)
