# The reference solver is a library of its own (magmpc_reference): the cross-check harness and the
# examples use it, not only the tests.
add_subdirectory(reference)

if(MAGMPC_BUILD_TESTS)
  add_subdirectory(unit)
endif()
