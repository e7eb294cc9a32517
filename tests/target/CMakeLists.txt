# Cortex-M4F builds (arm-none-eabi, netduinoplus2): one target_crosscheck ELF per generated solver.
# Configured by the host build as an external project with cmake/arm-none-eabi.cmake:
#   MAGMPC_TARGET_SOLVERS   list of NAME:GENERATED_DIR
#   MAGMPC_RUNTIME_INCLUDE  runtime/include
#   MAGMPC_BOARD_DIR        firmware/boards/netduinoplus2
cmake_minimum_required(VERSION 3.20)
project(magmpc_target C)

add_library(netduinoplus2 STATIC ${MAGMPC_BOARD_DIR}/startup.c ${MAGMPC_BOARD_DIR}/semihosting.c
  ${MAGMPC_BOARD_DIR}/timer.c)
target_include_directories(netduinoplus2 PUBLIC ${MAGMPC_BOARD_DIR})
set(strict -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -Wvla)
target_compile_options(netduinoplus2 PRIVATE ${strict} -O2)
set_target_properties(netduinoplus2 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

foreach(entry IN LISTS MAGMPC_TARGET_SOLVERS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 dir)
  string(TOUPPER ${name} upper)
  add_executable(${name}_target.elf target_crosscheck.c ${dir}/${name}.c)
  target_include_directories(${name}_target.elf PRIVATE ${dir} ${MAGMPC_RUNTIME_INCLUDE})
  target_compile_definitions(${name}_target.elf PRIVATE MAGMPC_CC_PREFIX=${name} MAGMPC_CC_UPPER=${upper}
    MAGMPC_CC_HEADER="${name}.h")
  # -ffp-contract=off: no fused multiply-adds, so host and target round alike where they can.
  target_compile_options(${name}_target.elf PRIVATE ${strict} -O2 -ffp-contract=off -fno-math-errno -fstack-usage)
  target_link_libraries(${name}_target.elf PRIVATE netduinoplus2 m)
  target_link_options(${name}_target.elf PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
    -T${MAGMPC_BOARD_DIR}/netduinoplus2.ld -Wl,-Map=${name}_target.map -Wl,--gc-sections)
  set_target_properties(${name}_target.elf PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  add_custom_command(TARGET ${name}_target.elf POST_BUILD
    COMMAND ${CMAKE_SIZE} -A ${name}_target.elf > ${name}_target.size.txt VERBATIM)
endforeach()

# The coil mappings (MAGMPC_TARGET_COILS: NAME:GENERATED_DIR): NAME_coils.elf runs coils_sequence.h.
foreach(entry IN LISTS MAGMPC_TARGET_COILS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 dir)
  string(TOUPPER ${name} upper)
  add_executable(${name}_coils.elf coils_bench.c ${dir}/${name}.c)
  target_include_directories(${name}_coils.elf PRIVATE ${dir} ${MAGMPC_RUNTIME_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name}_coils.elf PRIVATE MAGMPC_CC_PREFIX=${name} MAGMPC_CC_UPPER=${upper}
    MAGMPC_CC_HEADER="${name}.h")
  target_compile_options(${name}_coils.elf PRIVATE ${strict} -O2 -ffp-contract=off -fno-math-errno -fstack-usage)
  target_link_libraries(${name}_coils.elf PRIVATE netduinoplus2 m)
  target_link_options(${name}_coils.elf PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
    -T${MAGMPC_BOARD_DIR}/netduinoplus2.ld -Wl,-Map=${name}_coils.map -Wl,--gc-sections)
  set_target_properties(${name}_coils.elf PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  add_custom_command(TARGET ${name}_coils.elf POST_BUILD
    COMMAND ${CMAKE_SIZE} -A ${name}_coils.elf > ${name}_coils.size.txt VERBATIM)
endforeach()
