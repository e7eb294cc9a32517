# magmpc_add_gtest(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest executable, registered with ctest
# test by test, carrying LABEL.
function(magmpc_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main magmpc_sanitizers)
  target_compile_definitions(${name} PRIVATE MAGMPC_SHARED_DIR="${MAGMPC_SHARED_DIR}")
  magmpc_strict_cxx(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

magmpc_add_gtest(test_reference reference
  SOURCES reference/test_qps_reader.cpp reference/test_solver_statuses.cpp reference/test_random_qps.cpp
          reference/test_maros_meszaros.cpp reference/test_banded_qps.cpp reference/kkt_check.cpp
  LIBS magmpc_reference)
