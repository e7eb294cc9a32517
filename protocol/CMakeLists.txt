# The board's link protocol, shared by both sides of the cable from this one folder: the messages
# (magmpc_link.proto, nanopb for C, protoc for Python), the framing (link_frame.{h,c}: CRC-32, COBS, the
# byte-wise receiver) and the words both sides must agree on (lockstep.h: the lock-step transport of the
# firmware in the loop). The firmware (firmware/) and the vision PC's side (visionpc/) build on it.
set(MAGMPC_NANOPB_SOURCE_DIR "${PROJECT_SOURCE_DIR}/.deps/nanopb" CACHE PATH
  "nanopb runtime sources (Debian's source package; scripts/install-deps.sh unpacks it)")
if(NOT EXISTS "${MAGMPC_NANOPB_SOURCE_DIR}/pb_decode.c")
  message(FATAL_ERROR "nanopb sources not found in ${MAGMPC_NANOPB_SOURCE_DIR}: run scripts/install-deps.sh "
                      "(it unpacks Debian's nanopb source package into .deps/) or set MAGMPC_NANOPB_SOURCE_DIR")
endif()
find_program(MAGMPC_NANOPB_GENERATOR nanopb_generator.py REQUIRED)

# The messages, generated from the .proto at build time.
set(proto ${CMAKE_CURRENT_SOURCE_DIR}/magmpc_link.proto)
set(pb_out ${CMAKE_CURRENT_BINARY_DIR}/protocol)
add_custom_command(OUTPUT ${pb_out}/magmpc_link.pb.c ${pb_out}/magmpc_link.pb.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${pb_out}
  COMMAND ${MAGMPC_NANOPB_GENERATOR} -q -I ${CMAKE_CURRENT_SOURCE_DIR} -D ${pb_out} ${proto}
  DEPENDS ${proto} ${CMAKE_CURRENT_SOURCE_DIR}/magmpc_link.options
  COMMENT "nanopb: generating the link messages" VERBATIM)
set(MAGMPC_LINK_PB_DIR ${pb_out} CACHE INTERNAL "")

# nanopb's runtime (third-party: its own warnings, not ours)
add_library(magmpc_nanopb STATIC ${MAGMPC_NANOPB_SOURCE_DIR}/pb_common.c ${MAGMPC_NANOPB_SOURCE_DIR}/pb_encode.c
  ${MAGMPC_NANOPB_SOURCE_DIR}/pb_decode.c ${pb_out}/magmpc_link.pb.c)
target_include_directories(magmpc_nanopb SYSTEM PUBLIC ${MAGMPC_NANOPB_SOURCE_DIR} ${pb_out})
target_link_libraries(magmpc_nanopb PRIVATE magmpc_sanitizers)

add_library(magmpc_link_c STATIC link_frame.c)
target_include_directories(magmpc_link_c PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magmpc_link_c PUBLIC magmpc_nanopb PRIVATE magmpc_sanitizers)
magmpc_strict_c(magmpc_link_c)

set(MAGMPC_PROTOCOL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
