# The coil driver firmware: what is flashed (the HAL interface, the control application, the controller and
# the board). The Cortex-M4F build is in boards/ (an external project with the cross toolchain, see
# tests/target); the link protocol it speaks is in protocol/.
# What the board flashes: the RodBot solver (examples/rodbot/rodbot_mpc.yaml) and the coil mapping of the
# coil system it drives — the MFG-100 from its measured maps unless another coil spec is chosen explicitly.
magmpc_add_solver(rodbot_mpc SPEC ${PROJECT_SOURCE_DIR}/examples/rodbot/rodbot_mpc.yaml)
set(MAGMPC_FIRMWARE_COILS_SPEC "${PROJECT_SOURCE_DIR}/examples/coils/mfg100.yaml" CACHE FILEPATH
  "Coil spec of the firmware's coil mapping (examples/coils/dipole8.yaml needs no calibration data)")
set(MAGMPC_FIRMWARE_COILS_DATA "" CACHE PATH
  "Folder of the calibration files the firmware's coil spec names (default: MAGMPC_SHARED_DIR/calibration/mfg-100 for the MFG-100 spec, the spec's folder otherwise)")
get_filename_component(coils_spec "${MAGMPC_FIRMWARE_COILS_SPEC}" ABSOLUTE)
if(MAGMPC_FIRMWARE_COILS_DATA)
  set(coils_data "${MAGMPC_FIRMWARE_COILS_DATA}")
elseif(coils_spec STREQUAL "${PROJECT_SOURCE_DIR}/examples/coils/mfg100.yaml")
  set(coils_data "${MAGMPC_SHARED_DIR}/calibration/mfg-100")
else()
  get_filename_component(coils_data "${coils_spec}" DIRECTORY)
endif()
magmpc_spec_name(${coils_spec} MAGMPC_FIRMWARE_COILS)
magmpc_spec_data_files(${coils_spec} ${coils_data} coils_files)
foreach(f IN LISTS coils_files)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "firmware: the coil spec ${coils_spec} needs the calibration file ${f}, which is not "
      "there. Point MAGMPC_FIRMWARE_COILS_DATA (or MAGMPC_SHARED_DIR) at the folder that holds it, or build the "
      "firmware for another coil system with -DMAGMPC_FIRMWARE_COILS_SPEC=<spec> "
      "(${PROJECT_SOURCE_DIR}/examples/coils/dipole8.yaml needs no data).")
  endif()
endforeach()
magmpc_add_solver(${MAGMPC_FIRMWARE_COILS} SPEC ${coils_spec} DATA_DIR ${coils_data} DEPENDS ${coils_files})
set(MAGMPC_FIRMWARE_COILS ${MAGMPC_FIRMWARE_COILS} CACHE INTERNAL "prefix of the firmware's coil mapping")
set(MAGMPC_FIRMWARE_COILS_SPEC_PATH ${coils_spec} CACHE INTERNAL "the firmware's coil spec")
set(MAGMPC_FIRMWARE_COILS_DATA_DIR ${coils_data} CACHE INTERNAL "the folder of its calibration files")
message(STATUS "firmware: coil mapping ${MAGMPC_FIRMWARE_COILS} from ${coils_spec}")

# The controller around the solver (C99, no solver dependency): the firmware's application and the
# simulation run the same code.
add_library(magmpc_controller STATIC control/controller.c)
target_include_directories(magmpc_controller PUBLIC control)
target_link_libraries(magmpc_controller PRIVATE magmpc_sanitizers m)
magmpc_strict_c(magmpc_controller)

# The application's binding to the solver and the coil mapping the firmware flashes: their headers, whose
# descriptors give the application its names (firmware/app/app.h); the host builds of the tests use it too.
set(MAGMPC_APP_DEFINITIONS MAGMPC_APP_MPC_HEADER="rodbot_mpc.h" MAGMPC_APP_COILS_HEADER="${MAGMPC_FIRMWARE_COILS}.h"
  CACHE INTERNAL "")
# magmpc_add_firmware(NAME MPC solver_target COILS mapping_target [FLASH_BUDGET bytes] [RAM_BUDGET bytes] [LOCKSTEP])
#
# Builds the coil driver firmware for the netduinoplus2 (Cortex-M4F) from two generated targets (made with
# magmpc_add_solver from an MPC spec and a coil spec): NAME.elf, NAME.bin and NAME.size.md in
# ${CMAKE_BINARY_DIR}/NAME, the build failing above the budgets. Sets NAME_ELF in the parent scope.
function(magmpc_add_firmware name)
  cmake_parse_arguments(ARG "LOCKSTEP" "MPC;COILS;FLASH_BUDGET;RAM_BUDGET" "" ${ARGN})
  if(NOT ARG_MPC OR NOT ARG_COILS)
    message(FATAL_ERROR "magmpc_add_firmware(${name}): MPC and COILS are required")
  endif()
  if(NOT ARG_FLASH_BUDGET)
    set(ARG_FLASH_BUDGET 1048576)
  endif()
  if(NOT ARG_RAM_BUDGET)
    set(ARG_RAM_BUDGET 131072)
  endif()
  include(ExternalProject)
  get_target_property(mpc_dir ${ARG_MPC} BINARY_DIR)
  get_target_property(coils_dir ${ARG_COILS} BINARY_DIR)
  ExternalProject_Add(${name}
    SOURCE_DIR ${MAGMPC_FIRMWARE_SOURCE_DIR}/boards/netduinoplus2
    BINARY_DIR ${CMAKE_BINARY_DIR}/${name}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release
               -DMAGMPC_FW_NAME=${name}
               -DMAGMPC_FW_MPC=${ARG_MPC} -DMAGMPC_FW_MPC_DIR=${mpc_dir}/${ARG_MPC}_generated
               -DMAGMPC_FW_COILS=${ARG_COILS} -DMAGMPC_FW_COILS_DIR=${coils_dir}/${ARG_COILS}_generated
               -DMAGMPC_NANOPB_DIR=${MAGMPC_NANOPB_SOURCE_DIR} -DMAGMPC_PB_DIR=${MAGMPC_LINK_PB_DIR}
               -DMAGMPC_FIRMWARE_DIR=${MAGMPC_FIRMWARE_SOURCE_DIR} -DMAGMPC_PROTOCOL_DIR=${MAGMPC_PROTOCOL_SOURCE_DIR}
               -DMAGMPC_RUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
               -DMAGMPC_FLASH_BUDGET=${ARG_FLASH_BUDGET} -DMAGMPC_RAM_BUDGET=${ARG_RAM_BUDGET}
               -DMAGMPC_FW_LOCKSTEP=${ARG_LOCKSTEP}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS ${ARG_MPC} ${ARG_COILS} magmpc_nanopb)
  set(${name}_ELF ${CMAKE_BINARY_DIR}/${name}/${name}.elf PARENT_SCOPE)
endfunction()
set(MAGMPC_FIRMWARE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

# The RodBot firmware: the N = 4 solver, the 8-coil mapping and the protocol within 64 KiB of flash and
# 32 KiB of RAM.
if(MAGMPC_ENABLE_CROSS)
  magmpc_add_firmware(rodbot_firmware MPC rodbot_mpc COILS ${MAGMPC_FIRMWARE_COILS} FLASH_BUDGET 65536 RAM_BUDGET 32768)
  set(MAGMPC_FIRMWARE_ELF ${rodbot_firmware_ELF} CACHE INTERNAL "")
  # The same application with the lock-step link: the firmware-in-the-loop of the simulation (QEMU -icount).
  magmpc_add_firmware(rodbot_firmware_lockstep LOCKSTEP MPC rodbot_mpc COILS ${MAGMPC_FIRMWARE_COILS}
    FLASH_BUDGET 65536 RAM_BUDGET 49152)
  set(MAGMPC_FIRMWARE_LOCKSTEP_ELF ${rodbot_firmware_lockstep_ELF} CACHE INTERNAL "")
endif()
