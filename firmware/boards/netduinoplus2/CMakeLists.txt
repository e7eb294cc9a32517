# The coil driver firmware for the netduinoplus2 (arm-none-eabi). Configured by the host build as an external
# project with cmake/arm-none-eabi.cmake and the generated sources:
#   MAGMPC_FW_NAME                           the firmware's name (NAME.elf, NAME.bin, NAME.size.md)
#   MAGMPC_FW_MPC / MAGMPC_FW_MPC_DIR        generated RodBot solver (prefix, folder)
#   MAGMPC_FW_COILS / MAGMPC_FW_COILS_DIR    generated coil mapping (prefix, folder)
#   MAGMPC_NANOPB_DIR, MAGMPC_PB_DIR         nanopb runtime sources, generated link messages
#   MAGMPC_FIRMWARE_DIR, MAGMPC_PROTOCOL_DIR, MAGMPC_RUNTIME_INCLUDE   firmware/, protocol/, runtime/include
#   MAGMPC_FLASH_BUDGET, MAGMPC_RAM_BUDGET   bytes; the build fails above them
#   MAGMPC_FW_LOCKSTEP                       ON: the lock-step link of the firmware-in-the-loop instead of USART1
cmake_minimum_required(VERSION 3.20)
project(magmpc_firmware C)

set(strict -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -Wvla)
set(fw ${MAGMPC_FIRMWARE_DIR})
set(board ${fw}/boards/netduinoplus2)

add_library(fw_nanopb STATIC ${MAGMPC_NANOPB_DIR}/pb_common.c ${MAGMPC_NANOPB_DIR}/pb_encode.c
  ${MAGMPC_NANOPB_DIR}/pb_decode.c ${MAGMPC_PB_DIR}/magmpc_link.pb.c)
# third-party headers: their warnings are not ours
target_include_directories(fw_nanopb SYSTEM PUBLIC ${MAGMPC_NANOPB_DIR} ${MAGMPC_PB_DIR})
target_compile_options(fw_nanopb PRIVATE -O2 -fstack-usage)

add_executable(${MAGMPC_FW_NAME}.elf ${board}/firmware_main.c ${board}/board_hal.c ${board}/usart.c ${board}/startup.c
  ${board}/semihosting.c ${board}/timer.c ${fw}/app/app.c ${fw}/control/controller.c ${MAGMPC_PROTOCOL_DIR}/link_frame.c
  ${MAGMPC_FW_MPC_DIR}/${MAGMPC_FW_MPC}.c ${MAGMPC_FW_COILS_DIR}/${MAGMPC_FW_COILS}.c)
target_include_directories(${MAGMPC_FW_NAME}.elf PRIVATE ${board} ${fw}/app ${fw}/control ${fw}/hal ${MAGMPC_PROTOCOL_DIR} ${MAGMPC_FW_MPC_DIR}
  ${MAGMPC_FW_COILS_DIR} ${MAGMPC_RUNTIME_INCLUDE})
target_compile_definitions(${MAGMPC_FW_NAME}.elf PRIVATE MAGMPC_APP_MPC_HEADER="${MAGMPC_FW_MPC}.h"
  MAGMPC_APP_COILS_HEADER="${MAGMPC_FW_COILS}.h" MAGMPC_BOARD_LOCKSTEP=$<BOOL:${MAGMPC_FW_LOCKSTEP}>
  $<$<BOOL:${MAGMPC_FW_LOCKSTEP}>:MAGMPC_PREEMPT_HOOK=board_preempt_point>)
target_compile_options(${MAGMPC_FW_NAME}.elf PRIVATE ${strict} -O2 -ffp-contract=off -fno-math-errno -fstack-usage
  -ffunction-sections -fdata-sections)
target_link_libraries(${MAGMPC_FW_NAME}.elf PRIVATE fw_nanopb m)
target_link_options(${MAGMPC_FW_NAME}.elf PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
  -T${board}/netduinoplus2.ld -Wl,-Map=${MAGMPC_FW_NAME}.map -Wl,--gc-sections)
set_target_properties(${MAGMPC_FW_NAME}.elf PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
add_custom_command(TARGET ${MAGMPC_FW_NAME}.elf POST_BUILD
  COMMAND ${CMAKE_OBJCOPY} -O binary ${MAGMPC_FW_NAME}.elf ${MAGMPC_FW_NAME}.bin
  COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DELF=${MAGMPC_FW_NAME}.elf -DOUT=${MAGMPC_FW_NAME}.size.md
          -DSTACK_DIR=${CMAKE_CURRENT_BINARY_DIR} -DFLASH_BUDGET=${MAGMPC_FLASH_BUDGET} -DRAM_BUDGET=${MAGMPC_RAM_BUDGET}
          -P ${board}/size_report.cmake
  VERBATIM)
