# cmake -P: the Python package installed as a user would, offline with Debian's pip and setuptools, into a
# virtual environment that sees Debian's python3-protobuf and python3-serial; its console script encodes a
# frame byte for byte as the C++ CLI does; and without its dependencies it names the Debian package to install.
# Arguments: PYTHON (Debian's interpreter), PACKAGE (the assembled build/<config>/python), CLI (magmpc-link),
# WORK.
file(REMOVE_RECURSE ${WORK})
file(COPY ${PACKAGE}/ DESTINATION ${WORK}/src PATTERN "__pycache__" EXCLUDE)
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
run("making the virtual environment" ${PYTHON} -m venv --system-site-packages ${WORK}/venv)
run("pip install (offline)" ${WORK}/venv/bin/python -m pip install --no-index --no-build-isolation
    --disable-pip-version-check --quiet ${WORK}/src)
if(NOT EXISTS ${WORK}/venv/bin/magmpc-link-py)
  message(FATAL_ERROR "the install made no magmpc-link-py script")
endif()
# wire bytes (delimiters are 0x00): compared as files
foreach(side py cxx)
  if(side STREQUAL "py")
    set(cmd ${WORK}/venv/bin/magmpc-link-py)
  else()
    set(cmd ${CLI})
  endif()
  execute_process(COMMAND ${cmd} encode pose 1500 1.25 -2.5 0.125 --seq 7 OUTPUT_FILE ${WORK}/${side}.bin
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${cmd} encode failed (${rc}): ${err}")
  endif()
endforeach()
file(SIZE ${WORK}/py.bin py_size)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/py.bin ${WORK}/cxx.bin RESULT_VARIABLE differ)
if(differ OR py_size LESS 10)
  message(FATAL_ERROR "magmpc-link-py and magmpc-link encode the same pose differently (or not at all: ${py_size} B)")
endif()
run("python3 -m magmpc_link from the environment" ${WORK}/venv/bin/python -m magmpc_link run --help)

# Without the system's site packages (python -S) protobuf is missing: the error says what to install.
execute_process(COMMAND ${PYTHON} -S -c "import sys; sys.path.insert(0, '${WORK}/src'); import magmpc_link"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "apt-get install python3-protobuf")
  message(FATAL_ERROR "a missing protobuf is not named with its Debian package (exit ${rc}):\n${err}")
endif()
message(STATUS "magmpc-link installed offline with pip; the console script and the C++ CLI agree; a missing dependency is named")
