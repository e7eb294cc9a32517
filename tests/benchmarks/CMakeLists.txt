find_package(benchmark REQUIRED)

add_executable(bench_reference bench_reference.cpp)
target_link_libraries(bench_reference PRIVATE magmpc_reference benchmark::benchmark)
target_compile_definitions(bench_reference PRIVATE MAGMPC_SHARED_DIR="${MAGMPC_SHARED_DIR}")
magmpc_strict_cxx(bench_reference)

# One benchmark per generated float64 benchmark solver (host µs per QP on shared/BENCHMARK.md's sequence).
foreach(N 4 10 20 50 100)
  foreach(rv r0 r1)
    set(name bench_n${N}_${rv}_f64)
    get_target_property(spec ${name} MAGMPC_SPEC)
    string(TOUPPER ${name} upper)
    add_executable(bench_${name} bench_mpc.cpp)
    target_compile_definitions(bench_${name} PRIVATE MAGMPC_CC_PREFIX=${name} MAGMPC_CC_UPPER=${upper}
      MAGMPC_CC_HEADER="${name}.h" MAGMPC_CC_SPEC="${spec}")
    target_link_libraries(bench_${name} PRIVATE ${name} magmpc_crosscheck_core benchmark::benchmark)
    magmpc_strict_cxx(bench_${name})
  endforeach()
endforeach()
