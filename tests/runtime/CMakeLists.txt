# Unit tests of the runtime's C building blocks (label runtime), through one instantiation compiled with the
# strict C flags.
add_library(magmpc_runtime_instance STATIC runtime_instance.c scaled_instance.c)
target_link_libraries(magmpc_runtime_instance PUBLIC magmpc_runtime PRIVATE magmpc_sanitizers)
magmpc_strict_c(magmpc_runtime_instance)

add_executable(test_runtime test_runtime.cpp test_trig.cpp)
target_link_libraries(test_runtime PRIVATE magmpc_runtime_instance GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_runtime)
gtest_discover_tests(test_runtime PROPERTIES LABELS runtime)
