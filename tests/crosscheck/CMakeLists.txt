# The cross-check harness: the host QP model (built independently of the generated C), the instance
# families, and one NAME_crosscheck executable per generated solver (magmpc_add_solver(... CROSSCHECK)).
add_library(magmpc_crosscheck_core STATIC host_qp_model.cpp instances.cpp linear_qp_model.cpp ellipsoid_reference.cpp
  qemu_run.cpp)
target_include_directories(magmpc_crosscheck_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magmpc_crosscheck_core PUBLIC magmpc_reference magmpc_generator PRIVATE fmt::fmt magmpc_sanitizers)
magmpc_strict_cxx(magmpc_crosscheck_core)

set(MAGMPC_CROSSCHECK_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_main.cpp CACHE INTERNAL "")
set(MAGMPC_LINEAR_CROSSCHECK_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/linear_crosscheck_main.cpp CACHE INTERNAL "")

# magmpc_add_crosscheck(NAME): the harness for the generated solver NAME (called by magmpc_add_solver):
# the unicycle one, or the linear-model one for a spec whose model type is ltv or lti.
function(magmpc_add_crosscheck name)
  get_target_property(spec ${name} MAGMPC_SPEC)
  string(TOUPPER ${name} upper)
  file(STRINGS ${spec} linear_model REGEX "^[ \t]+type:[ \t]*(ltv|lti)[ \t]*(#.*)?$")
  if(linear_model)
    add_executable(${name}_crosscheck ${MAGMPC_LINEAR_CROSSCHECK_MAIN})
    if(linear_model MATCHES "ltv")
      target_compile_definitions(${name}_crosscheck PRIVATE MAGMPC_CC_LTV=1)
      set_target_properties(${name} PROPERTIES MAGMPC_MODEL ltv)
    else()
      set_target_properties(${name} PROPERTIES MAGMPC_MODEL lti)
    endif()
  else()
    add_executable(${name}_crosscheck ${MAGMPC_CROSSCHECK_MAIN})
  endif()
  target_compile_definitions(${name}_crosscheck PRIVATE MAGMPC_CC_PREFIX=${name} MAGMPC_CC_UPPER=${upper}
    MAGMPC_CC_HEADER="${name}.h" MAGMPC_CC_SPEC="${spec}")
  target_link_libraries(${name}_crosscheck PRIVATE ${name} magmpc_crosscheck_core CLI11::CLI11 fmt::fmt
    nlohmann_json::nlohmann_json magmpc_sanitizers)
  magmpc_strict_cxx(${name}_crosscheck)
endfunction()

# The benchmark problem at every horizon, both R variants, both precisions. Every solver is generated and
# compiled (and the float32 ones built for the M4F); the host harnesses of those the test suite does not
# run are built only with MAGMPC_ALL_CROSSCHECKS (on by default; scripts/test.sh turns it off for the
# sanitizer build, where each harness costs a minute of compile time).
option(MAGMPC_ALL_CROSSCHECKS "Build a cross-check harness for every benchmark solver" ON)
set(MAGMPC_TESTED_CROSSCHECKS bench_n4_r0_f64 bench_n4_r0_f32 bench_n50_r0_f64)
set(MAGMPC_BENCH_SPECS "" CACHE INTERNAL "")
foreach(N 4 10 20 50 100)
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
      if(MAGMPC_ALL_CROSSCHECKS OR NAME IN_LIST MAGMPC_TESTED_CROSSCHECKS)
        magmpc_add_solver(${NAME} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml CROSSCHECK)
      else()
        magmpc_add_solver(${NAME} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml)
      endif()
    endforeach()
  endforeach()
endforeach()

# The benchmark problem at N = 10 with an ellipsoidal terminal set, in both precisions.
foreach(prec f32 f64)
  set(NAME ell_n10_${prec})
  if(prec STREQUAL "f32")
    set(PRECISION float32)
  else()
    set(PRECISION float64)
  endif()
  configure_file(specs/ellipsoid.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml @ONLY)
  magmpc_add_solver(${NAME} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml CROSSCHECK)
endforeach()

# The RodBot example spec (float32, N = 4, two obstacle slots) with its own harness.
magmpc_add_solver(rodbot_mpc SPEC ${PROJECT_SOURCE_DIR}/examples/rodbot/rodbot_mpc.yaml CROSSCHECK)

# The linear models: the examples (lti with a Riccati P and an ellipsoidal terminal set, float32; ltv with
# hard state bounds and a terminal box, float64) and the ltv one with soft bounds.
magmpc_add_solver(dint SPEC ${PROJECT_SOURCE_DIR}/examples/linear/double_integrator.yaml CROSSCHECK)
magmpc_add_solver(lateral SPEC ${PROJECT_SOURCE_DIR}/examples/linear/lateral_ltv.yaml CROSSCHECK)
magmpc_add_solver(lateral_soft SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/lateral_soft.yaml CROSSCHECK)

if(MAGMPC_BUILD_TESTS)
  # ≥ 2000 host instances every run: the benchmark problem at N = 4 (R = 0, the paper's) in both precisions. Fixed seeds, so a failure replays; --dump-failures writes it for tests/crosscheck/regressions.
  # float32 allows its measured tail of 2 of 1140: random-12 (|U − U*| 1.02e-3 against 1e-3, 640 iterations,
  # never polished) and obstacle-on-reference-12 (2.0e-3, polished after 50 iterations with the dual residual at
  # float32's floor, 1e-3); both passed narrowly before the polishing's active-set correction (9.3e-4 after 2845
  # iterations, 3.3e-4 after 625).
  set(max_failures_bench_n4_r0_f64 0)
  set(max_failures_bench_n4_r0_f32 2)
  foreach(cfg bench_n4_r0_f64 bench_n4_r0_f32)
    add_test(NAME crosscheck_${cfg}
      COMMAND ${cfg}_crosscheck --cases 1000 --seed 1 --max-failures ${max_failures_${cfg}}
              --json ${CMAKE_CURRENT_BINARY_DIR}/${cfg}.json --dump-failures ${CMAKE_CURRENT_BINARY_DIR}/failures)
    set_tests_properties(crosscheck_${cfg} PROPERTIES LABELS crosscheck)
  endforeach()
  # The benchmark sequence and the paper's references at N = 50 (float64, 140 QPs): the family on which a
  # sign-only dual test once accepted wrongly polished points (|U − U*| up to 3.7e-2).
  add_test(NAME crosscheck_bench_n50_r0_f64 COMMAND bench_n50_r0_f64_crosscheck --cases 0 --seed 3
           --json ${CMAKE_CURRENT_BINARY_DIR}/bench_n50_r0_f64.json)
  set_tests_properties(crosscheck_bench_n50_r0_f64 PROPERTIES LABELS crosscheck)
  # The linear models. lateral (ltv, float64, hard bounds, terminal box): every instance passes. dint (lti,
  # float32, Riccati P, ellipsoidal terminal set, preconditioned): 1 of 501 instances fails at this seed and the
  # test allows exactly that — a box-infeasible problem that the generated solver runs to the iteration cap
  # instead of certifying (2 of 501 before the polishing checked complementarity and corrected its active set;
  # 2 of 501 with solver.polish_after: 0, and 9 of 220 closed-loop QPs at seed 3; 3 of 501 without the
  # preconditioner).
  add_test(NAME crosscheck_lateral COMMAND lateral_crosscheck --cases 500 --seed 1
           --json ${CMAKE_CURRENT_BINARY_DIR}/lateral.json)
  add_test(NAME crosscheck_dint COMMAND dint_crosscheck --cases 500 --seed 1 --max-failures 1
           --json ${CMAKE_CURRENT_BINARY_DIR}/dint.json)
  add_test(NAME crosscheck_lateral_soft COMMAND lateral_soft_crosscheck --cases 500 --seed 1
           --json ${CMAKE_CURRENT_BINARY_DIR}/lateral_soft.json)
  set_tests_properties(crosscheck_lateral crosscheck_lateral_soft crosscheck_dint PROPERTIES LABELS crosscheck)
  # Measured tails, allowed exactly (each failing instance is listed on stderr):
  # rodbot_mpc (soft obstacles, float32) 1 of 600 at seed 7 (4 of 600 before violated soft rows could be
  # polished). ell_n10_f64 (terminal ellipsoid, preconditioned) passes all 400 at seed 1 since the polishing
  # checks complementarity (before, a wrong active set was accepted once: |U − U*| = 5.1e-2 against 1e-4).
  add_test(NAME crosscheck_rodbot_mpc COMMAND rodbot_mpc_crosscheck --cases 500 --seed 7 --max-failures 1
           --json ${CMAKE_CURRENT_BINARY_DIR}/rodbot_mpc.json)
  add_test(NAME crosscheck_ell_n10_f64 COMMAND ell_n10_f64_crosscheck --cases 300 --seed 1
           --json ${CMAKE_CURRENT_BINARY_DIR}/ell_n10_f64.json)
  set_tests_properties(crosscheck_rodbot_mpc crosscheck_ell_n10_f64 PROPERTIES LABELS crosscheck)
  # Every dumped regression case replays with the solver it was found with.
  file(GLOB regression_cases ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.json)
  foreach(case IN LISTS regression_cases)
    get_filename_component(case_name ${case} NAME_WE)
    string(REGEX MATCH "^[a-z0-9_]+" solver ${case_name})
    add_test(NAME crosscheck_replay_${case_name} COMMAND ${solver}_crosscheck --replay ${case})
    set_tests_properties(crosscheck_replay_${case_name} PROPERTIES LABELS crosscheck)
  endforeach()
endif()

# The same solvers built for the Cortex-M4F (float32 ones), run under QEMU by NAME_crosscheck --qemu.
find_program(MAGMPC_ARM_GCC arm-none-eabi-gcc)
find_program(MAGMPC_QEMU qemu-system-arm)
if(MAGMPC_ENABLE_CROSS)
  if(NOT MAGMPC_ARM_GCC OR NOT MAGMPC_QEMU)
    message(FATAL_ERROR "MAGMPC_ENABLE_CROSS needs arm-none-eabi-gcc and qemu-system-arm "
                        "(scripts/install-deps.sh installs them; or configure with -DMAGMPC_ENABLE_CROSS=OFF)")
  endif()
  include(ExternalProject)
  set(MAGMPC_TARGET_SOLVER_NAMES bench_n4_r0_f32 bench_n4_r1_f32 bench_n10_r0_f32 bench_n20_r0_f32 bench_n50_r0_f32
      bench_n50_r1_f32 bench_n100_r0_f32 rodbot_mpc ell_n10_f32)
  # NAME:GENERATED_DIR of each generated target, '|'-separated for the external project's command line
  function(generated_dirs out)
    set(entries "")
    foreach(t IN LISTS ARGN)
      get_target_property(dir ${t} BINARY_DIR)
      list(APPEND entries "${t}:${dir}/${t}_generated")
    endforeach()
    string(REPLACE ";" "|" entries "${entries}")
    set(${out} "${entries}" PARENT_SCOPE)
  endfunction()
  generated_dirs(target_solvers_arg ${MAGMPC_TARGET_SOLVER_NAMES})
  generated_dirs(target_coils_arg ${MAGMPC_TARGET_COIL_NAMES})  # float32 coil mappings (tests/coils)
  # The float32 linear solvers (the lti double integrator), NAME:GENERATED_DIR:MODEL.
  set(MAGMPC_TARGET_LINEAR_NAMES dint)
  set(target_linear_arg "")
  foreach(t IN LISTS MAGMPC_TARGET_LINEAR_NAMES)
    get_target_property(dir ${t} BINARY_DIR)
    get_target_property(model ${t} MAGMPC_MODEL)
    list(APPEND target_linear_arg "${t}:${dir}/${t}_generated:${model}")
  endforeach()
  string(REPLACE ";" "|" target_linear_arg "${target_linear_arg}")
  ExternalProject_Add(magmpc_target
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/target
    BINARY_DIR ${CMAKE_BINARY_DIR}/target
    LIST_SEPARATOR |
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
               -DMAGMPC_TARGET_SOLVERS=${target_solvers_arg}
               -DMAGMPC_TARGET_COILS=${target_coils_arg}
               -DMAGMPC_TARGET_LINEAR=${target_linear_arg}
               -DMAGMPC_RUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
               -DMAGMPC_BOARD_DIR=${PROJECT_SOURCE_DIR}/firmware/boards/netduinoplus2
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS ${MAGMPC_TARGET_SOLVER_NAMES} ${MAGMPC_TARGET_COIL_NAMES} ${MAGMPC_TARGET_LINEAR_NAMES})
  if(MAGMPC_BUILD_TESTS)
    # ≥ 200 float32 instances on the Cortex-M4F every run (1 090 over four configurations): benchmark warm and cold
    # (40 + 40), paper (60), 150 random/degenerate each; dint 220.
    add_test(NAME crosscheck_qemu_bench_n4_r0_f32
      COMMAND bench_n4_r0_f32_crosscheck --cases 150 --seed 3 --qemu ${CMAKE_BINARY_DIR}/target/bench_n4_r0_f32_target.elf
              --json ${CMAKE_CURRENT_BINARY_DIR}/qemu_bench_n4_r0_f32.json)
    set_tests_properties(crosscheck_qemu_bench_n4_r0_f32 PROPERTIES LABELS "crosscheck;qemu" TIMEOUT 900)
    # Two more configurations on the target: the terminal ellipsoid and the RodBot example spec (soft
    # obstacles; 3 of 250 failed at this seed before violated soft rows could be polished; every instance
    # passes). ell_n10_f32 allows its measured tail of 1 of 250: obstacle-on-reference-12, |U − U*| 1.4e-3
    # against 1e-3 (the float32 case of the host tail above).
    add_test(NAME crosscheck_qemu_ell_n10_f32
      COMMAND ell_n10_f32_crosscheck --cases 150 --seed 3 --max-failures 1
              --qemu ${CMAKE_BINARY_DIR}/target/ell_n10_f32_target.elf --json ${CMAKE_CURRENT_BINARY_DIR}/qemu_ell_n10_f32.json)
    add_test(NAME crosscheck_qemu_rodbot_mpc
      COMMAND rodbot_mpc_crosscheck --cases 150 --seed 3
              --qemu ${CMAKE_BINARY_DIR}/target/rodbot_mpc_target.elf --json ${CMAKE_CURRENT_BINARY_DIR}/qemu_rodbot_mpc.json)
    # A linear model on the target: the double integrator (lti, Riccati P, ellipsoid, preconditioned).
    add_test(NAME crosscheck_qemu_dint
      COMMAND dint_crosscheck --cases 200 --seed 3 --qemu ${CMAKE_BINARY_DIR}/target/dint_target.elf
              --json ${CMAKE_CURRENT_BINARY_DIR}/qemu_dint.json)
    set_tests_properties(crosscheck_qemu_ell_n10_f32 crosscheck_qemu_rodbot_mpc crosscheck_qemu_dint
                         PROPERTIES LABELS "crosscheck;qemu" TIMEOUT 900)
  endif()
endif()

if(MAGMPC_BUILD_TESTS)
  # Reference-solver regressions found through the cross-check (label reference).
  add_executable(test_reference_regressions test_reference_regressions.cpp)
  target_link_libraries(test_reference_regressions PRIVATE magmpc_crosscheck_core nlohmann_json::nlohmann_json
    magmpc_sanitizers)
  magmpc_strict_cxx(test_reference_regressions)
  file(GLOB reference_cases ${CMAKE_CURRENT_SOURCE_DIR}/reference_regressions/*.json)
  add_test(NAME reference_mpc_regressions
    COMMAND test_reference_regressions ${CMAKE_CURRENT_BINARY_DIR}/specs ${reference_cases})
  set_tests_properties(reference_mpc_regressions PROPERTIES LABELS reference)
endif()
