# cmake -P: writes the Python package's _limits.py from the C side's definitions, so that the protocol
# version, nanopb's bound on a Frame and the static field sizes have one home each (link_frame.h, the
# generated magmpc_link.pb.h, magmpc_link.options).
#   -DFRAME_H=link_frame.h -DPB_H=magmpc_link.pb.h -DOPTIONS=magmpc_link.options -DOUT=_limits.py
file(STRINGS ${FRAME_H} version_line REGEX "#define MAGMPC_LINK_VERSION ")
string(REGEX MATCH "MAGMPC_LINK_VERSION ([0-9]+)" _ "${version_line}")
set(version ${CMAKE_MATCH_1})
file(STRINGS ${PB_H} size_line REGEX "#define magmpc_link_Frame_size ")
string(REGEX MATCH "magmpc_link_Frame_size +([0-9]+)" _ "${size_line}")
set(frame_size ${CMAKE_MATCH_1})
if(NOT version OR NOT frame_size)
  message(FATAL_ERROR "MagmpcPythonLimits: MAGMPC_LINK_VERSION or magmpc_link_Frame_size not found")
endif()
file(STRINGS ${OPTIONS} option_lines REGEX "^magmpc\\.link\\.")
set(counts "")
foreach(l IN LISTS option_lines)
  if(l MATCHES "^magmpc\\.link\\.([A-Za-z]+)\\.([a-z_]+) +max_(count|size):([0-9]+)")
    string(APPEND counts "    \"${CMAKE_MATCH_1}.${CMAKE_MATCH_2}\": ${CMAKE_MATCH_4},\n")
  endif()
endforeach()
file(WRITE ${OUT}.tmp "# Generated at build time by cmake/MagmpcPythonLimits.cmake from link_frame.h, magmpc_link.pb.h and
# magmpc_link.options: do not edit.
PROTOCOL_VERSION = ${version}
FRAME_SIZE = ${frame_size}  # nanopb's bound on an encoded Frame
MAX_COUNT = {  # repeated fields: entries; strings: bytes including the terminating NUL
${counts}}
")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
