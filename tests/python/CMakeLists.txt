# The Python package magmpc_link (python/), with Debian's python3-pytest: framing and frames byte for byte
# against the C++ encoder, the Python bridge on pseudo-terminals (label firmware); the firmware in QEMU over a
# pty with the package and both bridges (labels firmware, qemu).
set(py_env PYTHONPATH=${MAGMPC_PYTHON_PATH} MAGMPC_LINK_CLI=$<TARGET_FILE:magmpc-link> PYTHONDONTWRITEBYTECODE=1)
set(pytest ${MAGMPC_PYTHON} -m pytest -p no:cacheprovider -q -ra ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_link COMMAND ${CMAKE_COMMAND} -E env ${py_env} ${pytest} -m "not qemu")
set_tests_properties(python_link PROPERTIES LABELS firmware)
if(MAGMPC_ENABLE_CROSS)
  add_test(NAME python_link_qemu COMMAND ${CMAKE_COMMAND} -E env ${py_env} MAGMPC_FIRMWARE_ELF=${MAGMPC_FIRMWARE_ELF}
           ${pytest} -m qemu)
  # alone, as firmware_qemu_e2e: QEMU runs in real time
  set_tests_properties(python_link_qemu PROPERTIES LABELS "firmware;qemu" TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The package installed with pip, offline, as a user would (tests/python/check_package.cmake).
add_test(NAME python_package
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${MAGMPC_PYTHON} -DPACKAGE=${MAGMPC_PYTHON_PATH} -DCLI=$<TARGET_FILE:magmpc-link>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(python_package PROPERTIES LABELS firmware TIMEOUT 300)
