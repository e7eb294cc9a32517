# The test suite (added only with MAGMPC_BUILD_TESTS): nothing here ships. The reference solver (reference/)
# is the cross-check harness's oracle, a library with its own CLI.
include(GoogleTest)
# Under MAGMPC_REQUIRE_SHARED a test whose shared data is missing fails instead of skipping (the configure step
# already refuses to run without it; this covers a data directory emptied after configuring).
if(MAGMPC_REQUIRE_SHARED)
  add_compile_definitions(MAGMPC_REQUIRE_SHARED=1)
endif()
add_subdirectory(reference)
# The coil mappings come first: the target build in crosscheck/ compiles their float32 ones for the M4F.
add_subdirectory(coils)
add_subdirectory(crosscheck)
add_subdirectory(unit)
add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(simulation)
add_subdirectory(firmware)
add_subdirectory(faults)
add_subdirectory(python)
add_subdirectory(layout)
add_subdirectory(scale)
add_test(NAME reference_cli
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:magmpc-reference> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.cmake)
set_tests_properties(reference_cli PROPERTIES LABELS reference)
if(MAGMPC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
