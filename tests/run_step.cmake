# For the suite's cmake -P scripts that act as a user would (tests/consumer/check_install.cmake,
# tests/python/check_package.cmake): run(WHAT command…) runs one step and stops the test with WHAT, the exit
# status and both streams when it fails; its standard output is left in last_out.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()
