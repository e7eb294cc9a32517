# cmake -P: magmpc installed and used from the install, as a user outside this repository would.
#   1. `cmake --install BUILD --prefix WORK/install`;
#   2. the host consumer (tests/consumer) configured with magmpc_DIR in the install, built and run;
#   3. the board consumer (tests/consumer_board) configured with the installed toolchain file and
#      find_package(magmpc) on the install, cross-compiled (a generated solver and a coil mapping), and run
#      on the Cortex-M4F in QEMU (-icount: the run does not depend on the machine's load).
# Arguments: BUILD, SOURCE, WORK, GENERATOR, QEMU (empty: no board consumer), BOARD_DIR.
file(REMOVE_RECURSE ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
set(prefix ${WORK}/install)
run("installing magmpc" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
set(config ${prefix}/lib/cmake/magmpc)
foreach(f magmpcConfig.cmake magmpcConfigVersion.cmake magmpcTargets.cmake MagmpcSolver.cmake arm-none-eabi.cmake)
  if(NOT EXISTS ${config}/${f})
    message(FATAL_ERROR "the install lacks ${config}/${f}")
  endif()
endforeach()
foreach(f bin/magmpc include/magmpc/instance.h include/magmpc/qp/rate.h include/magmpc/coils/api.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${prefix}/${f}")
  endif()
endforeach()

run("configuring the host consumer" ${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${WORK}/host -G ${GENERATOR}
    -Dmagmpc_DIR=${config} -DMAGMPC_EXAMPLE_SPEC=${SOURCE}/examples/rodbot/rodbot_mpc.yaml)
run("building the host consumer" ${CMAKE_COMMAND} --build ${WORK}/host)
run("running the host consumer" ${WORK}/host/consumer)
message(STATUS "host consumer on the install: ${last_out}")

if(QEMU)
  run("configuring the board consumer" ${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer_board -B ${WORK}/board -G ${GENERATOR}
      -DCMAKE_TOOLCHAIN_FILE=${config}/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release -Dmagmpc_DIR=${config}
      -DMAGMPC_EXAMPLE_SPEC=${SOURCE}/examples/rodbot/rodbot_mpc.yaml
      -DMAGMPC_COILS_SPEC=${SOURCE}/examples/coils/dipole8.yaml -DMAGMPC_BOARD_DIR=${BOARD_DIR})
  run("building the board consumer" ${CMAKE_COMMAND} --build ${WORK}/board)
  execute_process(COMMAND ${QEMU} -M netduinoplus2 -nographic -monitor none -serial none
                          -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off
                          -kernel ${WORK}/board/board_consumer.elf
                  WORKING_DIRECTORY ${WORK} TIMEOUT 120 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(console "${out}${err}")  # semihosting's console is QEMU's standard error
  if(NOT rc EQUAL 0 OR NOT console MATCHES "board consumer: solved, steering back to the line; coil currents within their limits")
    message(FATAL_ERROR "the board consumer in QEMU (exit ${rc}):\n${console}")
  endif()
  string(STRIP "${console}" console)
  message(STATUS "board consumer on the install, in QEMU: ${console}")
endif()
