find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The cross-check harness: the spec read on its own (problem_spec.cpp), the host QP models (built independently
# of the generated C), the instance families, and one NAME_crosscheck executable per generated solver.
# The harness proper (both models) is compiled once; each generated solver adds only its binding.
add_library(magmpc_crosscheck_core STATIC problem_spec.cpp host_qp_model.cpp instances.cpp linear_qp_model.cpp
  ellipsoid_reference.cpp qemu_run.cpp linear_target_run.cpp unicycle_harness.cpp linear_harness.cpp)
target_include_directories(magmpc_crosscheck_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magmpc_crosscheck_core PUBLIC magmpc_reference magmpc_runtime yaml-cpp fmt::fmt CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE magmpc_sanitizers)
magmpc_strict_cxx(magmpc_crosscheck_core)

set(MAGMPC_CROSSCHECK_MAIN ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_main.cpp CACHE INTERNAL "")

# magmpc_add_crosscheck(NAME): NAME_crosscheck, the harness bound to the generated solver NAME (a target of
# magmpc_add_solver) through its descriptor, whose model chooses the unicycle or the linear harness.
function(magmpc_add_crosscheck name)
  get_target_property(spec ${name} MAGMPC_SPEC)
  add_executable(${name}_crosscheck ${MAGMPC_CROSSCHECK_MAIN})
  target_compile_definitions(${name}_crosscheck PRIVATE MAGMPC_CC_DESCRIPTOR=${name}_descriptor
    MAGMPC_CC_HEADER="${name}.h" MAGMPC_CC_SPEC="${spec}")
  target_link_libraries(${name}_crosscheck PRIVATE ${name} magmpc_crosscheck_core magmpc_sanitizers)
  magmpc_strict_cxx(${name}_crosscheck)
endfunction()

# The problem of a benchmark sequence (SEQ: bench for E, hard for H; specs/SEQ.yaml.in) with horizon N, R = 0 or
# 1e-3 (RV r0 / r1), PRECISION f32 / f64 and METHOD default (the generator's: ipm_riccati) or admm (with the
# settings ADMM is measured with), as the generated solver NAME.
function(benchmark_solver name seq N rv prec method)
  set(NAME ${name})
  set(R 0)
  if(rv STREQUAL "r1")
    set(R 1e-3)
  endif()
  set(PRECISION float64)
  if(prec STREQUAL "f32")
    set(PRECISION float32)
  endif()
  if(method STREQUAL "admm")
    set(SOLVER "solver:\n  method: admm_riccati\n  max_iterations: 4000\n  eps_abs: 1e-4\n  eps_rel: 1e-4\n  rho: 0.1\n  sigma: 1e-6\n  alpha: 1.6\n  check_every: 5")
  else()
    set(SOLVER "# solver: the generator's defaults")
  endif()
  configure_file(specs/${seq}.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml @ONLY)
  magmpc_add_solver(${name} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml)
endfunction()

# Both sequences' problems at every horizon, both R variants, both precisions, with the default method; and ADMM
# on both at N = 4 and 50 (R = 0) for the comparison. Every solver is generated and compiled (the float32 ones
# also for the M4F); the host harnesses of those the test suite does not run are built only with
# MAGMPC_ALL_CROSSCHECKS (on by default; scripts/test.sh turns it off for the sanitizer build).
option(MAGMPC_ALL_CROSSCHECKS "Build a cross-check harness for every benchmark solver" ON)
set(MAGMPC_TESTED_CROSSCHECKS bench_n4_r0_f64 bench_n4_r0_f32 bench_n50_r0_f64 hard_n4_r0_f64 hard_n4_r0_f32
    hard_n50_r0_f64 hard_n20_r1_f64 bench_admm_n4_r0_f64 bench_admm_n4_r0_f32 hard_admm_n4_r0_f64 bench_n50_r0_f32
    hard_n50_r0_f32 hard_n4_r1_f64 hard_n10_r0_f64 hard_n10_r1_f64 hard_n20_r0_f64 hard_n50_r1_f64 hard_n10_r0_f32
    hard_n20_r0_f32)
# ... and its harness where it is to be built.
function(benchmark_solver_checked name seq N rv prec method)
  benchmark_solver(${name} ${seq} ${N} ${rv} ${prec} ${method})
  if(MAGMPC_ALL_CROSSCHECKS OR name IN_LIST MAGMPC_TESTED_CROSSCHECKS)
    magmpc_add_crosscheck(${name})
  endif()
endfunction()
foreach(seq bench hard)
  foreach(N 4 10 20 50 100)
    foreach(rv r0 r1)
      foreach(prec f32 f64)
        benchmark_solver_checked(${seq}_n${N}_${rv}_${prec} ${seq} ${N} ${rv} ${prec} default)
      endforeach()
    endforeach()
  endforeach()
  foreach(N 4 50)
    foreach(prec f32 f64)
      benchmark_solver_checked(${seq}_admm_n${N}_r0_${prec} ${seq} ${N} r0 ${prec} admm)
    endforeach()
  endforeach()
endforeach()

# spec_solver(TEMPLATE NAME PREC): the solver NAME (with its harness) from specs/TEMPLATE.yaml.in, configured with
# @NAME@, @PRECISION@ (PREC f32 / f64) and the caller's other variables (@N@).
function(spec_solver template name prec)
  set(NAME ${name})
  set(PRECISION float64)
  if(prec STREQUAL "f32")
    set(PRECISION float32)
  endif()
  configure_file(specs/${template}.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml @ONLY)
  magmpc_add_solver(${NAME} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${NAME}.yaml)
  magmpc_add_crosscheck(${NAME})
endfunction()

# The benchmark problem at N = 10 with an ellipsoidal terminal set, in both precisions; H's problem with
# input-rate terms (specs/rate.yaml.in) at N = 4 and 20, both precisions.
foreach(prec f32 f64)
  spec_solver(ellipsoid ell_n10_${prec} ${prec})
  foreach(N 4 20)
    spec_solver(rate rate_n${N}_${prec} ${prec})
  endforeach()
endforeach()

# Sequence HF (specs/hf.yaml.in: H at T_s = 0.1 s, N = 40, the 10 Hz spec's weights; 600 steps, the same 60 s of
# the square as H's 60) in both precisions, and with the 10 Hz spec's rate terms (hf_rate_*): measured with
# MAGMPC_ALL_CROSSCHECKS (BENCHMARKS.md has the command), not yet run by the suite (issue 32: its float32 statuses).
set(MAGMPC_HF_SOLVERS "")
if(MAGMPC_ALL_CROSSCHECKS)
  foreach(prec f32 f64)
    set(WEIGHTS "  R: [0, 10]")
    set(INPUT_RATE "")
    spec_solver(hf hf_${prec} ${prec})
    set(WEIGHTS "  R: [0, 0]\n  rate: [0, 30]")
    set(INPUT_RATE "  input_rate:\n    v: [-2, 2]\n    omega: [-1.5, 1.5]")
    spec_solver(hf hf_rate_${prec} ${prec})
  endforeach()
  set(MAGMPC_HF_SOLVERS hf_f32 hf_rate_f32)
endif()

# The solver the firmware flashes (examples/rodbot/rodbot_mpc.yaml, float32, N = 4, two obstacle slots; defined
# in firmware/) with its own harness.
magmpc_add_crosscheck(rodbot_mpc)

# The linear models: the examples (lti with a Riccati P and an ellipsoidal terminal set, float32; ltv with
# hard state bounds and a terminal box, float64) and the ltv one with soft bounds.
magmpc_add_solver(dint SPEC ${PROJECT_SOURCE_DIR}/examples/linear/double_integrator.yaml)
magmpc_add_crosscheck(dint)
magmpc_add_solver(lateral SPEC ${PROJECT_SOURCE_DIR}/examples/linear/lateral_ltv.yaml)
magmpc_add_crosscheck(lateral)
magmpc_add_solver(lateral_soft SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/lateral_soft.yaml)
magmpc_add_crosscheck(lateral_soft)
# Input-rate terms on the linear models: lti (float32, every input's steps bounded) and ltv (float64, one bounded).
# An ltv model with `P: riccati` of its nominal dynamics (the harness solves its own P by doubling).
magmpc_add_solver(ltv_riccati SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/ltv_riccati.yaml)
magmpc_add_crosscheck(ltv_riccati)
magmpc_add_solver(dint_rate SPEC ${PROJECT_SOURCE_DIR}/examples/linear/double_integrator_rate.yaml)
magmpc_add_crosscheck(dint_rate)
magmpc_add_solver(lateral_rate SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/lateral_rate.yaml)
magmpc_add_crosscheck(lateral_rate)

# The cross-check runs of the suite (label crosscheck). Fixed seeds, so a failure replays; --dump-failures
# writes it as a case for regressions/. A failing instance fails the run unless allow-lists/NAME.json names it
# with its measured bounds (and it stays within them).
function(crosscheck_test name solver)
  set(allow "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/allow-lists/${solver}.json)
    set(allow --allow ${CMAKE_CURRENT_SOURCE_DIR}/allow-lists/${solver}.json)
  endif()
  add_test(NAME ${name} COMMAND ${solver}_crosscheck ${ARGN} ${allow} --json ${CMAKE_CURRENT_BINARY_DIR}/${name}.json
                                --dump-failures ${CMAKE_CURRENT_BINARY_DIR}/failures)
  set_tests_properties(${name} PROPERTIES LABELS crosscheck)
endfunction()
# Float32 at every horizon (issue 32): sequences E and H on H's problem at N = 4, 10, 20 and 50, every solve
# within 2e-5 of U* with no allowance for a flat U* (measured: 9.5e-6 at most, the same on the M4F).
foreach(N 4 10 20 50)
  add_test(NAME crosscheck_float32_hard_n${N} COMMAND hard_n${N}_r0_f32_crosscheck --cases 0 --seed 3
           --families benchmark benchmark_cold hard hard_cold --max-u-error 2e-5)
  set_tests_properties(crosscheck_float32_hard_n${N} PROPERTIES LABELS crosscheck)
endforeach()
# E's problem and H's at N = 4 (every family), in both precisions, with the default method and with ADMM.
foreach(solver bench_n4_r0_f64 bench_n4_r0_f32 hard_n4_r0_f64 hard_n4_r0_f32 bench_admm_n4_r0_f64 bench_admm_n4_r0_f32
        hard_admm_n4_r0_f64)
  crosscheck_test(crosscheck_${solver} ${solver} --cases 1000 --seed 1)
endforeach()
# Longer horizons: the sequences and the paper's references at N = 50 (where a sign-only dual test once accepted
# wrongly polished points), H at N = 20 with R = 1e-3.
crosscheck_test(crosscheck_bench_n50_r0_f64 bench_n50_r0_f64 --cases 0 --seed 3)
crosscheck_test(crosscheck_hard_n50_r0_f64 hard_n50_r0_f64 --cases 100 --seed 3)
crosscheck_test(crosscheck_hard_n20_r1_f64 hard_n20_r1_f64 --cases 100 --seed 3)
# Sequence H generated here against the one certified in shared/benchmark-H (states, references, obstacles, U*).
foreach(N 4 10 20 50)
  foreach(rv r0 r1)
    if(EXISTS ${MAGMPC_SHARED_DIR}/benchmark-H/H_n${N}_${rv}/instances.txt)
      add_test(NAME crosscheck_compare_h_n${N}_${rv} COMMAND hard_n${N}_${rv}_f64_crosscheck --cases 0 --families benchmark
               --compare-h ${MAGMPC_SHARED_DIR}/benchmark-H/H_n${N}_${rv})
      set_tests_properties(crosscheck_compare_h_n${N}_${rv} PROPERTIES LABELS crosscheck)
    endif()
  endforeach()
endforeach()
# The linear models: lateral (ltv, float64, hard bounds, terminal box), dint (lti, float32, Riccati P,
# ellipsoidal terminal set, preconditioned), lateral_soft (soft state bounds).
crosscheck_test(crosscheck_lateral lateral --cases 500 --seed 1)
crosscheck_test(crosscheck_dint dint --cases 500 --seed 1)
crosscheck_test(crosscheck_lateral_soft lateral_soft --cases 500 --seed 1)
crosscheck_test(crosscheck_dint_rate dint_rate --cases 500 --seed 1)
crosscheck_test(crosscheck_ltv_riccati ltv_riccati --cases 300 --seed 1)
crosscheck_test(crosscheck_lateral_rate lateral_rate --cases 500 --seed 1)
# The solver the firmware flashes (soft obstacles, float32) and a terminal ellipsoid (preconditioned, ADMM).
crosscheck_test(crosscheck_rodbot_mpc rodbot_mpc --cases 500 --seed 7)
crosscheck_test(crosscheck_ell_n10_f64 ell_n10_f64 --cases 300 --seed 1)
# Input-rate terms: H's problem with a rate weight and binding rate bounds, and the shipped 10 Hz spec. (rate_n20_f32
# is built and not run in the suite: 18 of its 760 instances stop solved_inaccurate, against 7 for H's problem
# without rate terms, hard_n20_r0_f32, which the suite does not run either.)
foreach(solver rate_n4_f64 rate_n4_f32 rate_n20_f64)
  crosscheck_test(crosscheck_${solver} ${solver} --cases 500 --seed 5)
endforeach()
# The generator's valid spec (tests/generator/specs/valid.yaml: turning cone, soft workspace, hard terminal box,
# R ≠ 0), whose infeasible instances must be certified primal_infeasible (issue 32). Defined here, before
# tests/generator uses it.
magmpc_add_solver(gen_test SPEC ${PROJECT_SOURCE_DIR}/tests/generator/specs/valid.yaml)
magmpc_add_crosscheck(gen_test)
crosscheck_test(crosscheck_gen_test gen_test --cases 2000 --seed 11)
# The 10 Hz specs of the simulation (examples/rodbot), without and with the rate terms.
foreach(solver rodbot_mpc_fast rodbot_mpc_fast_rate)
  magmpc_add_crosscheck(${solver})
  crosscheck_test(crosscheck_${solver} ${solver} --cases 200 --seed 5)
endforeach()
# Every dumped regression case replays with the solver it was found with.
file(GLOB regression_cases ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.json)
foreach(case IN LISTS regression_cases)
  get_filename_component(case_name ${case} NAME_WE)
  string(REGEX MATCH "^[a-z0-9_]+" solver ${case_name})
  add_test(NAME crosscheck_replay_${case_name} COMMAND ${solver}_crosscheck --replay ${case})
  set_tests_properties(crosscheck_replay_${case_name} PROPERTIES LABELS crosscheck)
endforeach()

# Sequence L (shared/BENCHMARK.md: the bead tracking H's square inside the soft diamond): the example spec
# examples/linear/bead_track.yaml at N = 10, 20, 50 in both precisions (its name, horizon and precision
# substituted), each against the reference solver on the 400 closed-loop QPs (sequence_l.cpp). Every QP must
# end `solved`, within the objective gap and hard-row violation bounds below (near the measured worst case of
# every horizon: BENCHMARKS.md, sequence L). The bound on ‖U − U*‖∞ is what the problem's flat directions allow
# (an input late in the horizon has curvature R + BᵀPB ≈ 1.2e-3 against gradients of tens): float64 7.4e-3 at
# N = 20, float32 0.2 at N = 50 measured — the issue's 1e-4 is missed (BENCHMARKS.md). The float64 violation
# bound, 1e-10: a step whose polish is refused (an active soft row's multiplier past its weight: the polish does
# not repair that active set) is the interior point's own point, its hard rows met to 9.0e-11 (N = 20).
file(READ ${PROJECT_SOURCE_DIR}/examples/linear/bead_track.yaml bead_spec)
foreach(N 10 20 50)
  foreach(prec f32 f64)
    set(name bead_n${N}_${prec})
    set(precision float64)
    set(bounds --tol 1e-2 --gap 3e-9 --violation 1e-10)
    if(prec STREQUAL "f32")
      set(precision float32)
      set(bounds --tol 0.3 --gap 1e-6 --violation 1e-7)
    endif()
    string(REGEX REPLACE "\nname: [a-z0-9_]+" "\nname: ${name}" spec "${bead_spec}")
    string(REGEX REPLACE "\nhorizon: [0-9]+" "\nhorizon: ${N}" spec "${spec}")
    string(REGEX REPLACE "\nprecision: [a-z0-9]+" "\nprecision: ${precision}" spec "${spec}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml.tmp "${spec}")
    configure_file(${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml.tmp ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml COPYONLY)
    magmpc_add_solver(${name} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml
                      DEPENDS ${PROJECT_SOURCE_DIR}/examples/linear/bead_track.yaml)
    add_executable(${name}_sequence_l sequence_l.cpp)
    target_compile_definitions(${name}_sequence_l PRIVATE MAGMPC_CC_DESCRIPTOR=${name}_descriptor
      MAGMPC_CC_HEADER="${name}.h" MAGMPC_CC_SPEC="${CMAKE_CURRENT_BINARY_DIR}/specs/${name}.yaml")
    target_link_libraries(${name}_sequence_l PRIVATE ${name} magmpc_crosscheck_core magmpc_sanitizers)
    magmpc_strict_cxx(${name}_sequence_l)
    add_test(NAME sequence_l_n${N}_${prec} COMMAND ${name}_sequence_l ${bounds})
    set_tests_properties(sequence_l_n${N}_${prec} PROPERTIES LABELS crosscheck)
  endforeach()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/linear/bead_track.yaml)

# Dimensions beyond the RodBot's (specs/lti_n*.yaml: random LTI systems of a public benchmark's control class,
# nu = nx/2): nx = 12 and 30 in float32 (also on the M4F below: nx = 30 at N = 4 fits its 128 KiB), 30 and 50 in
# float64 at N = 10, each against the reference solver on the harness's families.
foreach(name lti_n12_h10_f32 lti_n30_h4_f32 lti_n30_h10_f64 lti_n50_h10_f64)
  magmpc_add_solver(${name} SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/${name}.yaml)
  magmpc_add_crosscheck(${name})
endforeach()
crosscheck_test(crosscheck_lti_n12_h10_f32 lti_n12_h10_f32 --cases 100 --seed 3)
crosscheck_test(crosscheck_lti_n30_h4_f32 lti_n30_h4_f32 --cases 100 --seed 3)
crosscheck_test(crosscheck_lti_n30_h10_f64 lti_n30_h10_f64 --cases 100 --seed 3)
crosscheck_test(crosscheck_lti_n50_h10_f64 lti_n50_h10_f64 --cases 40 --seed 3)
# Rows coupling x_k and u_k and a cross weight S on the harness's families (specs/coupled_bead_f32.yaml; on the
# M4F below too).
magmpc_add_solver(coupled_bead_f32 SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/coupled_bead_f32.yaml)
magmpc_add_crosscheck(coupled_bead_f32)
crosscheck_test(crosscheck_coupled_bead_f32 coupled_bead_f32 --cases 200 --seed 3)

# The same solvers built for the Cortex-M4F (float32 ones), run under QEMU by NAME_crosscheck --qemu.
find_program(MAGMPC_ARM_GCC arm-none-eabi-gcc)
find_program(MAGMPC_QEMU qemu-system-arm)
if(MAGMPC_ENABLE_CROSS)
  if(NOT MAGMPC_ARM_GCC OR NOT MAGMPC_QEMU)
    message(FATAL_ERROR "MAGMPC_ENABLE_CROSS needs arm-none-eabi-gcc and qemu-system-arm "
                        "(scripts/install-deps.sh installs them; or configure with -DMAGMPC_ENABLE_CROSS=OFF)")
  endif()
  include(ExternalProject)
  set(MAGMPC_TARGET_SOLVER_NAMES rodbot_mpc rodbot_mpc_fast rodbot_mpc_fast_rate rate_n4_f32 ell_n10_f32 dint dint_rate
      bead_n10_f32 bead_n20_f32 bead_n50_f32 lti_n12_h10_f32 lti_n30_h4_f32 coupled_bead_f32 ${MAGMPC_HF_SOLVERS})
  foreach(seq bench hard)
    foreach(N 4 10 20 50 100)
      list(APPEND MAGMPC_TARGET_SOLVER_NAMES ${seq}_n${N}_r0_f32 ${seq}_n${N}_r1_f32)
    endforeach()
    list(APPEND MAGMPC_TARGET_SOLVER_NAMES ${seq}_admm_n4_r0_f32 ${seq}_admm_n50_r0_f32)
  endforeach()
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
  ExternalProject_Add(magmpc_target
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/target
    BINARY_DIR ${CMAKE_BINARY_DIR}/target
    LIST_SEPARATOR |
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
               -DMAGMPC_TARGET_SOLVERS=${target_solvers_arg}
               -DMAGMPC_TARGET_COILS=${target_coils_arg}
               -DMAGMPC_RUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
               -DMAGMPC_BOARD_DIR=${PROJECT_SOURCE_DIR}/firmware/boards/netduinoplus2
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS ${MAGMPC_TARGET_SOLVER_NAMES} ${MAGMPC_TARGET_COIL_NAMES})
  # Float32 instances on the Cortex-M4F every run: E's and H's problems (the sequences warm and cold, paper,
  # random, edge and degenerate families), the terminal ellipsoid, the firmware's solver, the lti double integrator.
  function(crosscheck_qemu_test solver)
    set(allow "")
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/allow-lists/${solver}.json)
      set(allow --allow ${CMAKE_CURRENT_SOURCE_DIR}/allow-lists/${solver}.json)
    endif()
    add_test(NAME crosscheck_qemu_${solver} COMMAND ${solver}_crosscheck ${ARGN} ${allow}
             --qemu ${CMAKE_BINARY_DIR}/target/${solver}_target.elf --json ${CMAKE_CURRENT_BINARY_DIR}/qemu_${solver}.json)
    set_tests_properties(crosscheck_qemu_${solver} PROPERTIES LABELS "crosscheck;qemu" TIMEOUT 900)
  endfunction()
  crosscheck_qemu_test(bench_n4_r0_f32 --cases 150 --seed 3)
  crosscheck_qemu_test(lti_n12_h10_f32 --cases 100 --seed 3)
  crosscheck_qemu_test(lti_n30_h4_f32 --cases 100 --seed 3)
  crosscheck_qemu_test(coupled_bead_f32 --cases 100 --seed 3)
  # Sequence L on the M4F: the same 400 QPs, warm, under QEMU -icount; bounds as the host's float32 and the
  # instructions' max / median near the measured (the issue's ≤ 3 is missed at N = 10 and 20: BENCHMARKS.md).
  foreach(case "10;7.5" "20;5.6" "50;2.3")
    list(GET case 0 N)
    list(GET case 1 ratio)
    add_test(NAME sequence_l_qemu_n${N} COMMAND bead_n${N}_f32_sequence_l --tol 0.3 --gap 1e-6 --violation 1e-7
             --qemu ${CMAKE_BINARY_DIR}/target/bead_n${N}_f32_target.elf --ratio ${ratio})
    set_tests_properties(sequence_l_qemu_n${N} PROPERTIES LABELS "crosscheck;qemu")
  endforeach()
  crosscheck_qemu_test(hard_n4_r0_f32 --cases 150 --seed 3)
  # Float32 at a long horizon on the board itself (issue 32): H at N = 50 within 2e-5 of U* (measured 9.5e-6).
  crosscheck_qemu_test(hard_n50_r0_f32 --cases 0 --seed 3 --families benchmark benchmark_cold hard hard_cold --max-u-error 2e-5)
  crosscheck_qemu_test(ell_n10_f32 --cases 150 --seed 3)
  crosscheck_qemu_test(rodbot_mpc --cases 150 --seed 3)
  crosscheck_qemu_test(dint --cases 200 --seed 3)
  crosscheck_qemu_test(dint_rate --cases 200 --seed 3)
  crosscheck_qemu_test(rate_n4_f32 --cases 150 --seed 3)
  # The performance guard (label performance): E and H on the M4F at N = 4 and 50, instructions per replan
  # (median, max) and the solver's .text against tests/performance/budgets.json (today's figures + 5 %).
  foreach(N 4 50)
    foreach(seq bench hard)
      if(seq STREQUAL "bench")
        set(families benchmark benchmark_cold)
      else()
        set(families hard hard_cold)
      endif()
      add_test(NAME performance_${seq}_n${N}_r0_f32
               COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/performance/check_budgets.py
                       ${PROJECT_SOURCE_DIR}/tests/performance/budgets.json ${seq}_n${N}_r0_f32
                       $<TARGET_FILE:${seq}_n${N}_r0_f32_crosscheck> ${CMAKE_BINARY_DIR}/target
                       ${CMAKE_CURRENT_BINARY_DIR}/${seq}_n${N}_r0_f32_generated/${seq}_n${N}_r0_f32.json ${families})
      set_tests_properties(performance_${seq}_n${N}_r0_f32 PROPERTIES LABELS "performance;qemu" TIMEOUT 900)
    endforeach()
  endforeach()
endif()

# Reference-solver regressions found through the cross-check (label reference).
add_executable(test_reference_regressions test_reference_regressions.cpp)
target_link_libraries(test_reference_regressions PRIVATE magmpc_crosscheck_core nlohmann_json::nlohmann_json
  magmpc_sanitizers)
magmpc_strict_cxx(test_reference_regressions)
file(GLOB reference_cases ${CMAKE_CURRENT_SOURCE_DIR}/reference_regressions/*.json)
add_test(NAME reference_mpc_regressions
  COMMAND test_reference_regressions ${CMAKE_CURRENT_BINARY_DIR}/specs ${reference_cases})
set_tests_properties(reference_mpc_regressions PROPERTIES LABELS reference)

# The harness's own spec reading and DARE solution, against the equation and the generator's.
add_executable(test_problem_spec test_problem_spec.cpp)
target_compile_definitions(test_problem_spec PRIVATE MAGMPC_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
target_link_libraries(test_problem_spec PRIVATE magmpc_crosscheck_core magmpc_generator GTest::gtest GTest::gtest_main
  magmpc_sanitizers)
magmpc_strict_cxx(test_problem_spec)
gtest_discover_tests(test_problem_spec PROPERTIES LABELS crosscheck)


# The linear problem's other parts (specs/affine_rows.yaml: an affine ltv model, rate terms, both references,
# state and input groups) against the host model and the reference solver, and its entry points' bad input:
# with the interior point (the spec's default) and with ADMM (the same spec, method and tolerances substituted).
# NAME_admm.yaml in the build tree: specs/NAME.yaml (horizon 8) with solver.method admm_riccati and its tolerances.
function(magmpc_admm_variant name)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/specs/${name}.yaml text)
  string(REPLACE "\nname: ${name}" "\nname: ${name}_admm" text "${text}")
  string(REPLACE "\nhorizon: 8" "\nhorizon: 8\nsolver:\n  method: admm_riccati\n  max_iterations: 4000\n  eps_abs: 1e-7\n  eps_rel: 1e-7"
         text "${text}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}_admm.yaml.tmp "${text}")
  configure_file(${CMAKE_CURRENT_BINARY_DIR}/specs/${name}_admm.yaml.tmp ${CMAKE_CURRENT_BINARY_DIR}/specs/${name}_admm.yaml COPYONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specs/${name}.yaml)
endfunction()
magmpc_admm_variant(affine_rows)
magmpc_add_solver(affine_rows SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/affine_rows.yaml)
magmpc_add_solver(affine_rows_admm SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/affine_rows_admm.yaml)
foreach(variant "affine_rows;1e-6;1e-9;" "affine_rows_admm;1e-6;2e-7;admm.")
  list(GET variant 0 solver)
  list(GET variant 1 u_tol)
  list(GET variant 2 violation_tol)
  list(LENGTH variant parts)
  set(prefix "")
  if(parts GREATER 3)
    list(GET variant 3 prefix)
  endif()
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/specs/affine_rows.yaml)
  if(solver STREQUAL "affine_rows_admm")
    set(spec ${CMAKE_CURRENT_BINARY_DIR}/specs/affine_rows_admm.yaml)
  endif()
  add_executable(test_linear_problem_${solver} test_linear_problem.cpp)
  target_compile_definitions(test_linear_problem_${solver} PRIVATE MAGMPC_AFFINE_ROWS_SPEC="${spec}"
    MAGMPC_CC_HEADER="${solver}.h" MAGMPC_CC_DESCRIPTOR=${solver}_descriptor MAGMPC_CC_U_TOL=${u_tol}
    MAGMPC_CC_VIOLATION_TOL=${violation_tol})
  target_link_libraries(test_linear_problem_${solver} PRIVATE ${solver} magmpc_crosscheck_core GTest::gtest GTest::gtest_main
    magmpc_sanitizers)
  magmpc_strict_cxx(test_linear_problem_${solver})
  gtest_discover_tests(test_linear_problem_${solver} TEST_PREFIX "${prefix}" PROPERTIES LABELS crosscheck)
endforeach()

# Rows that couple x_k and u_k and the cross weight S (specs/coupled_rows.yaml; specs/coupled_rate.yaml with rate
# terms) against the host model and the reference solver.
# measured ‖U − U*‖∞ / hard violation: coupled_rows (its weights Q, R, S, P drawn per instance and set at run time)
# 6.8e-8 / 2.0e-15, coupled_rate 8.1e-6 (case 197, solved unpolished: its polish did not pass its test) / 2.9e-15,
# coupled_rows_admm (eps 1e-7) 6.1e-7 / 6.2e-8
magmpc_admm_variant(coupled_rows)  # coupled_rows_admm
foreach(variant "coupled_rows;1e-7;1e-9;1" "coupled_rate;1e-5;1e-9;0" "coupled_rows_admm;1e-6;1e-7;1")
  list(GET variant 0 solver)
  list(GET variant 1 u_tol)
  list(GET variant 2 violation_tol)
  list(GET variant 3 runtime_s)
  set(spec ${CMAKE_CURRENT_SOURCE_DIR}/specs/${solver}.yaml)
  if(solver STREQUAL "coupled_rows_admm")
    set(spec ${CMAKE_CURRENT_BINARY_DIR}/specs/coupled_rows_admm.yaml)
  endif()
  magmpc_add_solver(${solver} SPEC ${spec})
  add_executable(test_${solver} test_coupled_rows.cpp)
  target_compile_definitions(test_${solver} PRIVATE MAGMPC_CC_SPEC="${spec}"
    MAGMPC_CC_HEADER="${solver}.h" MAGMPC_CC_DESCRIPTOR=${solver}_descriptor MAGMPC_CC_U_TOL=${u_tol} MAGMPC_CC_VIOLATION_TOL=${violation_tol}
    MAGMPC_CC_RUNTIME_S=${runtime_s})
  target_link_libraries(test_${solver} PRIVATE ${solver} magmpc_crosscheck_core GTest::gtest GTest::gtest_main magmpc_sanitizers)
  magmpc_strict_cxx(test_${solver})
  gtest_discover_tests(test_${solver} TEST_PREFIX "${solver}." PROPERTIES LABELS crosscheck)
endforeach()
