# The product builds without its tests: a configuration with MAGMPC_BUILD_TESTS=OFF has the generator, the
# runtime, the firmware and the examples, and no target of tests/ (label layout).
add_test(NAME layout_tests_off
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tests_off
          -DSHARED=${MAGMPC_SHARED_DIR} -DGENERATOR=${CMAKE_GENERATOR} -DCROSS=${MAGMPC_ENABLE_CROSS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tests_off.cmake)
set_tests_properties(layout_tests_off PROPERTIES LABELS layout)

# The tree's rules: every repository path named in the README, BENCHMARKS.md, docs/ and the sources' comments
# exists, and no source file is over 600 lines; the check itself is tried on a tree made to break them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layout_tree COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tree.py ${PROJECT_SOURCE_DIR})
add_test(NAME layout_tree_selftest COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_tree.py --self-test)
set_tests_properties(layout_tree layout_tree_selftest PROPERTIES LABELS layout)
