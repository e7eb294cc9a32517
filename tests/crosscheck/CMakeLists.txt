# The cross-check harness: the host QP model (built independently of the generated C), the instance
# families, and one NAME_crosscheck executable per generated solver (magmpc_add_solver(... CROSSCHECK)).
add_library(magmpc_crosscheck_core STATIC host_qp_model.cpp instances.cpp)
target_include_directories(magmpc_crosscheck_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magmpc_crosscheck_core PUBLIC magmpc_reference magmpc_generator PRIVATE magmpc_sanitizers)
magmpc_strict_cxx(magmpc_crosscheck_core)

set(MAGMPC_CROSSCHECK_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_main.cpp CACHE INTERNAL "")

# magmpc_add_crosscheck(NAME): the harness for the generated solver NAME (called by magmpc_add_solver).
function(magmpc_add_crosscheck name)
  get_target_property(spec ${name} MAGMPC_SPEC)
  string(TOUPPER ${name} upper)
  add_executable(${name}_crosscheck ${MAGMPC_CROSSCHECK_MAIN})
  target_compile_definitions(${name}_crosscheck PRIVATE MAGMPC_CC_PREFIX=${name} MAGMPC_CC_UPPER=${upper}
    MAGMPC_CC_HEADER="${name}.h" MAGMPC_CC_SPEC="${spec}")
  target_link_libraries(${name}_crosscheck PRIVATE ${name} magmpc_crosscheck_core CLI11::CLI11 fmt::fmt
    nlohmann_json::nlohmann_json magmpc_sanitizers)
  magmpc_strict_cxx(${name}_crosscheck)
endfunction()

# The benchmark problem at every horizon, both R variants, both precisions.
set(MAGMPC_BENCH_SPECS "" CACHE INTERNAL "")
foreach(N 4 10 20 50)
  foreach(rv r0 r1)
    foreach(prec f32 f64)
      set(NAME bench_n${N}_${rv}_${prec})
      if(rv STREQUAL "r0")
        set(R 0)
      else()
        set(R 1e-3)
      endif()
      if(prec STREQUAL "f32")
        set(PRECISION float32)
        set(EPS 1e-4)
      else()
        set(PRECISION float64)
        set(EPS 1e-4)
      endif()
      set(MAX_ITER 4000)
      configure_file(specs/bench.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml @ONLY)
      magmpc_add_solver(${NAME} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml CROSSCHECK)
    endforeach()
  endforeach()
endforeach()
