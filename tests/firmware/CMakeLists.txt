# The coil driver application on the tests' HAL (host_hal.{h,c}: coil outputs, clock, serial and watchdog the
# tests drive), with its pre-emption hook at MAGMPC_PREEMPT_POINT(), and the solver and coil mapping the
# firmware flashes.
set(fw ${PROJECT_SOURCE_DIR}/firmware)
add_library(magmpc_app_host STATIC ${fw}/app/app.c ${fw}/control/controller.c host_hal.c)
target_include_directories(magmpc_app_host PUBLIC ${fw}/app ${fw}/control ${fw}/hal ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(magmpc_app_host PUBLIC ${MAGMPC_APP_DEFINITIONS}
  PRIVATE MAGMPC_PREEMPT_HOOK=magmpc_host_preempt_point)
target_link_libraries(magmpc_app_host PUBLIC magmpc_link_c rodbot_mpc ${MAGMPC_FIRMWARE_COILS} m PRIVATE magmpc_sanitizers)
magmpc_strict_c(magmpc_app_host)

# The coil driver application on the host HAL, the protocol library (label firmware).
add_executable(test_app test_app.cpp test_app_faults.cpp)
target_link_libraries(test_app PRIVATE magmpc_app_host magmpc_link GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_app)
gtest_discover_tests(test_app PROPERTIES LABELS firmware)

# The vision PC's side: the link library's fault names and board clock; the serial device and the bridge on
# pseudo-terminals.
add_executable(test_link test_link.cpp)
target_link_libraries(test_link PRIVATE magmpc_link GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_link)
gtest_discover_tests(test_link PROPERTIES LABELS firmware)

add_executable(test_serial_bridge test_serial_bridge.cpp)
target_link_libraries(test_serial_bridge PRIVATE magmpc_link util GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_serial_bridge)
gtest_discover_tests(test_serial_bridge PROPERTIES LABELS firmware)

# End to end: the firmware ELF in QEMU, a scenario over the serial link, the commands against the host
# build of the same solver.
if(MAGMPC_ENABLE_CROSS)
  add_executable(firmware_qemu_e2e qemu_e2e.cpp)
  target_link_libraries(firmware_qemu_e2e PRIVATE magmpc_link rodbot_mpc magmpc_sanitizers)
  magmpc_strict_cxx(firmware_qemu_e2e)
  add_dependencies(firmware_qemu_e2e rodbot_firmware rodbot_firmware_lockstep)
  # lock-step (QEMU -icount): every assertion, the loop's rate included, whatever runs beside it
  add_test(NAME firmware_qemu_e2e COMMAND firmware_qemu_e2e ${MAGMPC_FIRMWARE_LOCKSTEP_ELF} ${CMAKE_CURRENT_BINARY_DIR}/qemu_e2e lockstep)
  set_tests_properties(firmware_qemu_e2e PROPERTIES LABELS "firmware;qemu" TIMEOUT 300)
  # the flashed ELF on its USART in real time: only what wall time cannot change is asserted
  add_test(NAME firmware_qemu_e2e_uart COMMAND firmware_qemu_e2e ${MAGMPC_FIRMWARE_ELF} ${CMAKE_CURRENT_BINARY_DIR}/qemu_e2e_uart uart)
  set_tests_properties(firmware_qemu_e2e_uart PROPERTIES LABELS "firmware;qemu" TIMEOUT 300)
endif()

# libFuzzer target of the frame parser and decoder (sanitizer configuration; needs clang and
# libclang-rt-14-dev): a bounded run in the suite; a longer one by hand, e.g.
#   build/sanitize/tests/firmware/fuzz_link -max_total_time=3600 build/sanitize/tests/firmware/fuzz_corpus tests/firmware/corpus
if(MAGMPC_SANITIZE)
  find_program(MAGMPC_CLANG clang REQUIRED)
  get_target_property(mpc_dir rodbot_mpc BINARY_DIR)
  get_target_property(coils_dir ${MAGMPC_FIRMWARE_COILS} BINARY_DIR)
  set(fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_link.c ${fw}/app/app.c ${fw}/control/controller.c ${CMAKE_CURRENT_SOURCE_DIR}/host_hal.c ${MAGMPC_PROTOCOL_SOURCE_DIR}/link_frame.c
    ${MAGMPC_NANOPB_SOURCE_DIR}/pb_common.c ${MAGMPC_NANOPB_SOURCE_DIR}/pb_encode.c ${MAGMPC_NANOPB_SOURCE_DIR}/pb_decode.c
    ${MAGMPC_LINK_PB_DIR}/magmpc_link.pb.c ${mpc_dir}/rodbot_mpc_generated/rodbot_mpc.c
    ${coils_dir}/${MAGMPC_FIRMWARE_COILS}_generated/${MAGMPC_FIRMWARE_COILS}.c)
  # -Wno-pass-failed: at -O1 with the sanitizers' instrumentation clang cannot honour the runtime's unroll
  # hints (MAGMPC_UNROLL) and says so; they are hints, and this build is for finding faults, not speed.
  set(fuzz_flags -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -Wno-pass-failed)
  foreach(d ${MAGMPC_APP_DEFINITIONS})
    list(APPEND fuzz_flags -D${d})
  endforeach()
  foreach(i ${fw}/app ${fw}/control ${fw}/hal ${CMAKE_CURRENT_SOURCE_DIR} ${MAGMPC_PROTOCOL_SOURCE_DIR} ${MAGMPC_LINK_PB_DIR} ${MAGMPC_NANOPB_SOURCE_DIR}
      ${mpc_dir}/rodbot_mpc_generated ${coils_dir}/${MAGMPC_FIRMWARE_COILS}_generated ${PROJECT_SOURCE_DIR}/runtime/include)
    list(APPEND fuzz_flags -I${i})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_link
    COMMAND ${MAGMPC_CLANG} ${fuzz_flags} ${fuzz_sources} -lm -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_link
    DEPENDS ${fuzz_sources} COMMENT "clang: building the libFuzzer target fuzz_link" VERBATIM)
  add_custom_target(magmpc_fuzz_link ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_link)
  add_dependencies(magmpc_fuzz_link magmpc_nanopb rodbot_mpc ${MAGMPC_FIRMWARE_COILS})
  add_test(NAME firmware_fuzz_link
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_link -runs=50000 -max_len=700 -seed=1 -max_total_time=120
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(firmware_fuzz_link PROPERTIES LABELS firmware TIMEOUT 300
    FIXTURES_REQUIRED fuzz_corpus)
  add_test(NAME firmware_fuzz_corpus_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  set_tests_properties(firmware_fuzz_corpus_dir PROPERTIES FIXTURES_SETUP fuzz_corpus LABELS firmware)
endif()
