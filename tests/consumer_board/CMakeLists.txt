# A board project that uses an installed magmpc as a user would: configured with the installed toolchain file
# (<prefix>/lib/cmake/magmpc/arm-none-eabi.cmake), find_package(magmpc) on the install, a solver and a coil
# mapping generated from their specs at build time, and the user's own board support (here the repository's
# netduinoplus2 start-up, semihosting and linker script, MAGMPC_BOARD_DIR). Built and run in QEMU by
# tests/consumer/check_install.cmake.
cmake_minimum_required(VERSION 3.20)
project(magmpc_board_consumer C)
find_package(magmpc REQUIRED)
magmpc_add_solver(rodbot_mpc SPEC ${MAGMPC_EXAMPLE_SPEC})
magmpc_add_solver(dipole8 SPEC ${MAGMPC_COILS_SPEC})
add_executable(board_consumer.elf main.c ${MAGMPC_BOARD_DIR}/startup.c ${MAGMPC_BOARD_DIR}/semihosting.c)
target_include_directories(board_consumer.elf PRIVATE ${MAGMPC_BOARD_DIR})
target_link_libraries(board_consumer.elf PRIVATE rodbot_mpc dipole8)
magmpc_strict_c(board_consumer.elf)
target_compile_options(board_consumer.elf PRIVATE -O2)
target_link_options(board_consumer.elf PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
  -T${MAGMPC_BOARD_DIR}/netduinoplus2.ld)
