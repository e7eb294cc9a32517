# The coil driver application on the host HAL, the protocol library (label firmware).
add_executable(test_app test_app.cpp)
target_link_libraries(test_app PRIVATE magmpc_app_host magmpc_link GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_app)
gtest_discover_tests(test_app PROPERTIES LABELS firmware)
