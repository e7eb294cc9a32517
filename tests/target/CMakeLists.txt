# Cortex-M4F builds (arm-none-eabi, netduinoplus2): one target_crosscheck ELF per generated solver, one
# coil benchmark ELF per float32 coil mapping. Configured by the host build as an external project with
# cmake/arm-none-eabi.cmake:
#   MAGMPC_TARGET_SOLVERS   list of NAME:GENERATED_DIR (solvers of any model)
#   MAGMPC_TARGET_COILS     list of NAME:GENERATED_DIR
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

# target_program(ENTRY SUFFIX SOURCES): NAME_SUFFIX.elf from the program SOURCES and the generated NAME.c of ENTRY
# (NAME:GENERATED_DIR), with a map file and a size report.
function(target_program entry suffix main)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 dir)
  set(elf ${name}_${suffix}.elf)
  add_executable(${elf} ${main} ${dir}/${name}.c)
  target_include_directories(${elf} PRIVATE ${dir} ${MAGMPC_RUNTIME_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${elf} PRIVATE MAGMPC_CC_HEADER="${name}.h")  # its descriptor binds it
  # -ffp-contract=off: no fused multiply-adds, so host and target round alike where they can.
  target_compile_options(${elf} PRIVATE ${strict} -O2 -ffp-contract=off -fno-math-errno -fstack-usage)
  target_link_libraries(${elf} PRIVATE netduinoplus2 m)
  target_link_options(${elf} PRIVATE -nostartfiles --specs=nano.specs --specs=nosys.specs
    -T${MAGMPC_BOARD_DIR}/netduinoplus2.ld -Wl,-Map=${name}_${suffix}.map -Wl,--gc-sections)
  set_target_properties(${elf} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  add_custom_command(TARGET ${elf} POST_BUILD COMMAND ${CMAKE_SIZE} -A ${elf} > ${name}_${suffix}.size.txt VERBATIM)
endfunction()

# The solvers: NAME_target.elf runs the cross-check instances (target_crosscheck.c for a unicycle solver,
# linear_target_crosscheck.c for a linear one: each source is empty for the other models).
foreach(entry IN LISTS MAGMPC_TARGET_SOLVERS)
  target_program(${entry} target "target_crosscheck.c;linear_target_crosscheck.c")
endforeach()

# The coil mappings (MAGMPC_TARGET_COILS: NAME:GENERATED_DIR): NAME_coils.elf runs coils_sequence.h.
# A largest-amplitude mapping (NAME_fl_*) also as NAME_coils_at_cap.elf: its certificate never met, so that every
# saturated plan runs the iteration cap (the plan's worst case).
foreach(entry IN LISTS MAGMPC_TARGET_COILS)
  target_program(${entry} coils coils_bench.c)
  if(entry MATCHES "^([a-z0-9_]*_fl_[a-z0-9]*):")
    target_program(${entry} coils_at_cap coils_bench.c)
    target_compile_definitions(${CMAKE_MATCH_1}_coils_at_cap.elf PRIVATE MAGMPC_COILS_ROLL_GAP=0)
  endif()
endforeach()
