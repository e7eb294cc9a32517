# Runs magmpc-reference as a user would and checks its exit status and output.
#   cmake -DCLI=path/to/magmpc-reference -DDATA=tests/cli -P check_cli.cmake
function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: output does not match '${regex}':\n${text}")
  endif()
endfunction()

# 1. A malformed file: exit status 2 and FILE:LINE: error: naming the unknown row.
execute_process(COMMAND "${CLI}" "${DATA}/malformed.qps" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "malformed file: exit status ${rc}, expected 2")
endif()
expect_match("${err}" "malformed\\.qps:7: error: unknown row name 'R7'" "malformed file")

# 2. A missing file: exit status 2 (CLI11 rejects it before reading, or the reader does).
execute_process(COMMAND "${CLI}" "${DATA}/does-not-exist.qps" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "missing file: exit status 0")
endif()

# 3. --json: one object with every documented key and the right optimum.
execute_process(COMMAND "${CLI}" "${DATA}/small.qps" --json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "small.qps: exit status ${rc}\n${err}")
endif()
foreach(key status objective iterations primal_residual dual_residual gap time_s)
  string(JSON value ERROR_VARIABLE json_error GET "${out}" ${key})
  if(json_error)
    message(FATAL_ERROR "--json output lacks '${key}': ${out}")
  endif()
endforeach()
string(JSON status GET "${out}" status)
string(JSON objective GET "${out}" objective)
if(NOT status STREQUAL "solved")
  message(FATAL_ERROR "small.qps: status ${status}")
endif()
if(objective LESS 2.2499999 OR objective GREATER 2.2500001)
  message(FATAL_ERROR "small.qps: objective ${objective}, expected 2.25")
endif()

# 4. The plain report names the status.
execute_process(COMMAND "${CLI}" "${DATA}/small.qps" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
expect_match("${out}" "status +solved" "plain report")
