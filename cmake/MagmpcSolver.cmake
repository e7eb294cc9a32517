# magmpc_add_solver(NAME SPEC file.yaml [CROSSCHECK] [DATA_DIR dir] [DEPENDS files…])
#
# Generates the code of a spec at build time (again whenever the spec, the generator or a DEPENDS file
# changes) and makes a static C library target NAME of it, with the generated header on its include path.
# NAME must be the spec's `name` (the C prefix). The spec may be an MPC problem (the solver) or a coil
# system (the coil-current mapping); DATA_DIR is where a coil spec's calibration files are (default: next
# to the spec), and they belong in DEPENDS. With CROSSCHECK (MPC specs) it also builds NAME_crosscheck,
# the harness that compares the solver with the reference solver on many instances.
function(magmpc_add_solver name)
  cmake_parse_arguments(ARG "CROSSCHECK" "SPEC;DATA_DIR" "DEPENDS" ${ARGN})
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "magmpc_add_solver(${name}): SPEC is required")
  endif()
  get_filename_component(spec "${ARG_SPEC}" ABSOLUTE)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}_generated")
  set(data_dir_arg "")
  if(ARG_DATA_DIR)
    set(data_dir_arg --data-dir ${ARG_DATA_DIR})
  endif()
  add_custom_command(
    OUTPUT ${out}/${name}.h ${out}/${name}.c ${out}/${name}.json
    COMMAND $<TARGET_FILE:magmpc::magmpc> generate ${spec} -o ${out} --expect-name ${name} ${data_dir_arg}
    DEPENDS ${spec} magmpc::magmpc ${ARG_DEPENDS}
    COMMENT "magmpc: generating ${name} from ${ARG_SPEC}"
    VERBATIM)
  add_library(${name} STATIC ${out}/${name}.c ${out}/${name}.h)
  target_include_directories(${name} PUBLIC ${out})
  target_link_libraries(${name} PUBLIC magmpc::runtime)
  if(COMMAND magmpc_strict_c)
    magmpc_strict_c(${name})
  endif()
  if(TARGET magmpc_sanitizers)
    target_link_libraries(${name} PRIVATE magmpc_sanitizers)
  endif()
  set_target_properties(${name} PROPERTIES MAGMPC_MANIFEST ${out}/${name}.json MAGMPC_SPEC ${spec})
  if(ARG_CROSSCHECK)
    if(NOT COMMAND magmpc_add_crosscheck)
      message(FATAL_ERROR "magmpc_add_solver(${name} CROSSCHECK): the cross-check harness is part of the magmpc source tree")
    endif()
    magmpc_add_crosscheck(${name})
  endif()
endfunction()
