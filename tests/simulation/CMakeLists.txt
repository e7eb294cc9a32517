# Closed-loop simulation tests (label simulation): each a gtest program on the simulation's library, with the
# scenarios, this folder's data and (with the cross toolchain) the lock-step firmware.
function(rodbot_simulation_test name)
  add_executable(${name} ${name}.cpp)
  target_compile_definitions(${name} PRIVATE RODBOT_SCENARIOS="${PROJECT_SOURCE_DIR}/examples/rodbot"
    RODBOT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE rodbot_sim_core GTest::gtest GTest::gtest_main magmpc_sanitizers)
  magmpc_strict_cxx(${name})
  if(MAGMPC_ENABLE_CROSS)
    target_compile_definitions(${name} PRIVATE RODBOT_LOCKSTEP_ELF="${MAGMPC_FIRMWARE_LOCKSTEP_ELF}")
    add_dependencies(${name} rodbot_firmware_lockstep)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS simulation DISCOVERY_TIMEOUT 60)
endfunction()
rodbot_simulation_test(test_simulation)
rodbot_simulation_test(test_moving_obstacles)

# The runner as a user calls it: a scenario in, CSV, metrics and plots out; a bad scenario exits 2.
add_test(NAME simulation_cli
  COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:rodbot_sim> -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/rodbot/obstacle.yaml
          -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/bad_scenario.yaml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sim_cli.cmake)
set_tests_properties(simulation_cli PROPERTIES LABELS simulation)

# The linear robot of sequence L in closed loop (examples/linear/bead_loop.cpp): every step solved, the RMS
# position error and the diamond's violation near the measured (0.170 mm and 1e-4 mm: BENCHMARKS.md).
add_test(NAME example_bead_loop COMMAND bead_loop --no-plot --out ${CMAKE_CURRENT_BINARY_DIR}/bead_loop
         --max-rms 0.175 --max-outside 0.001)
set_tests_properties(example_bead_loop PROPERTIES LABELS simulation)
