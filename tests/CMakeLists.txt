# The reference solver is a library of its own (magmpc_reference): the cross-check harness and the
# examples use it, not only the tests.
add_subdirectory(reference)
if(MAGMPC_BUILD_TESTS)
  include(GoogleTest)
endif()
# The coil mappings come first: the target build in crosscheck/ compiles their float32 ones for the M4F.
add_subdirectory(coils)
add_subdirectory(crosscheck)

if(MAGMPC_BUILD_TESTS)
  add_subdirectory(unit)
  add_subdirectory(generator)
  add_subdirectory(runtime)
  add_test(NAME reference_cli
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:magmpc-reference> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/cli
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.cmake)
  set_tests_properties(reference_cli PROPERTIES LABELS reference)
endif()

if(MAGMPC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
