# Configures the product with MAGMPC_BUILD_TESTS=OFF and checks its target list: what ships is there, nothing
cmake_policy(SET CMP0057 NEW)
# of tests/ is. Arguments: SOURCE, WORK, SHARED, GENERATOR, CROSS.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR} -DMAGMPC_BUILD_TESTS=OFF
                        -DMAGMPC_SHARED_DIR=${SHARED} -DMAGMPC_ENABLE_CROSS=${CROSS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring with MAGMPC_BUILD_TESTS=OFF failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} --target help RESULT_VARIABLE rc OUTPUT_VARIABLE targets)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot list the targets of ${WORK}")
endif()
string(REGEX MATCHALL "[A-Za-z0-9_.+-]+: [a-z]" lines "${targets}")
set(names "")
foreach(l IN LISTS lines)
  string(REGEX REPLACE ":.*" "" n "${l}")
  list(APPEND names ${n})
endforeach()
set(product magmpc magmpc_generator magmpc_yaml magmpc_link magmpc-link magmpc_python rodbot_mpc rodbot_mpc_fast rodbot_mpc_fast_rate
    rodbot_sim rodbot_report)
if(CROSS)
  list(APPEND product rodbot_firmware)
endif()
foreach(t IN LISTS product)
  if(NOT t IN_LIST names)
    message(FATAL_ERROR "the tests-off build lacks the product target '${t}'")
  endif()
endforeach()
set(test_like "")
foreach(n IN LISTS names)
  if(n MATCHES "^(test_|bench_|gen_test|magmpc_reference|magmpc-reference|magmpc_crosscheck|magmpc_target|coils_|dipole8_|ell_n|dint|lateral|fuzz|magmpc_app_host)"
     OR n MATCHES "_crosscheck$")
    list(APPEND test_like ${n})
  endif()
endforeach()
if(test_like)
  message(FATAL_ERROR "the tests-off build still has targets of tests/: ${test_like}")
endif()
list(LENGTH names count)
message(STATUS "tests-off configuration: ${count} targets, every product target present, none of tests/")

# Without the calibration the firmware's default coil spec needs, the configuration fails, naming the file
# and the options; the other coil system must be chosen explicitly.
file(REMOVE_RECURSE ${WORK}_nodata)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}_nodata -G ${GENERATOR} -DMAGMPC_BUILD_TESTS=OFF
                        -DMAGMPC_SHARED_DIR=${WORK}_nodata/no-shared -DMAGMPC_ENABLE_CROSS=${CROSS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "configuring without the MFG-100 calibration succeeded: the firmware must not fall back silently")
endif()
foreach(needle "calibration/mfg-100/coil0.txt" "MAGMPC_FIRMWARE_COILS_DATA" "MAGMPC_FIRMWARE_COILS_SPEC")
  string(FIND "${err}" "${needle}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the configure error does not name '${needle}':\n${err}")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK}_nodata)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}_nodata -G ${GENERATOR} -DMAGMPC_BUILD_TESTS=OFF
                        -DMAGMPC_SHARED_DIR=${WORK}_nodata/no-shared -DMAGMPC_ENABLE_CROSS=${CROSS}
                        -DMAGMPC_FIRMWARE_COILS_SPEC=${SOURCE}/examples/coils/dipole8.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "firmware: coil mapping dipole8 from")
  message(FATAL_ERROR "configuring the firmware for examples/coils/dipole8.yaml failed:\n${out}\n${err}")
endif()
file(REMOVE_RECURSE ${WORK}_nodata)
message(STATUS "the firmware's coil mapping: a missing calibration fails the configuration; another system is an explicit choice")
