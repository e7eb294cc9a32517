# The coil driver application on the host HAL, the protocol library (label firmware).
add_executable(test_app test_app.cpp)
target_link_libraries(test_app PRIVATE magmpc_app_host magmpc_link GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_app)
gtest_discover_tests(test_app PROPERTIES LABELS firmware)

# End to end: the firmware ELF in QEMU, a scenario over the serial link, the commands against the host
# build of the same solver.
if(MAGMPC_ENABLE_CROSS)
  add_executable(firmware_qemu_e2e qemu_e2e.cpp)
  target_link_libraries(firmware_qemu_e2e PRIVATE magmpc_link rodbot_mpc magmpc_sanitizers)
  magmpc_strict_cxx(firmware_qemu_e2e)
  add_dependencies(firmware_qemu_e2e magmpc_firmware)
  add_test(NAME firmware_qemu_e2e COMMAND firmware_qemu_e2e ${MAGMPC_FIRMWARE_ELF} ${CMAKE_CURRENT_BINARY_DIR}/qemu_e2e)
  set_tests_properties(firmware_qemu_e2e PROPERTIES LABELS "firmware;qemu" TIMEOUT 300)
endif()
