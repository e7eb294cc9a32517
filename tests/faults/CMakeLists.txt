# Faults on purpose: the lock-step firmware in the loop under injected link, camera and board faults, with the
# invariants checked at every tick from the coil set-points (fault_campaign.cpp). The suite runs every kind at
# its highest intensity for one seed and a 10-minute soak; the campaign (every kind × 3 intensities × 20 seeds)
# and the hour's soak are commands:
#   build/release/tests/faults/fault_campaign --elf build/release/rodbot_firmware_lockstep/rodbot_firmware_lockstep.elf \
#       --workdir /tmp/faults --seeds 20 --table fault_campaign.md
#   build/release/tests/faults/fault_campaign --elf ... --workdir /tmp/soak --soak 3600
if(MAGMPC_ENABLE_CROSS)
  add_executable(fault_campaign fault_campaign.cpp fault_plan.cpp)
  target_link_libraries(fault_campaign PRIVATE magmpc_link ${MAGMPC_FIRMWARE_COILS} CLI11::CLI11 magmpc_sanitizers)
  target_compile_definitions(fault_campaign PRIVATE ${MAGMPC_APP_DEFINITIONS})
  magmpc_strict_cxx(fault_campaign)
  add_dependencies(fault_campaign rodbot_firmware_lockstep)
  add_test(NAME fault_campaign_high COMMAND fault_campaign --elf ${MAGMPC_FIRMWARE_LOCKSTEP_ELF}
    --workdir ${CMAKE_CURRENT_BINARY_DIR}/high --intensities 2 --seeds 1)
  set_tests_properties(fault_campaign_high PROPERTIES LABELS "firmware;qemu;faults" TIMEOUT 900)
  add_test(NAME fault_soak_10min COMMAND fault_campaign --elf ${MAGMPC_FIRMWARE_LOCKSTEP_ELF}
    --workdir ${CMAKE_CURRENT_BINARY_DIR}/soak --soak 600)
  set_tests_properties(fault_soak_10min PROPERTIES LABELS "firmware;qemu;faults" TIMEOUT 900)
endif()
