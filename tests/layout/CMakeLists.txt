# The product builds without its tests: a configuration with MAGMPC_BUILD_TESTS=OFF has the generator, the
# runtime, the firmware and the examples, and no target of tests/ (label layout).
add_test(NAME layout_tests_off
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tests_off
          -DSHARED=${MAGMPC_SHARED_DIR} -DGENERATOR=${CMAKE_GENERATOR} -DCROSS=${MAGMPC_ENABLE_CROSS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tests_off.cmake)
set_tests_properties(layout_tests_off PROPERTIES LABELS layout)
