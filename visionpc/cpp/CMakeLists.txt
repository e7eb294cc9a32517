# magmpc::link, the vision PC's library of the board protocol (frames, the serial port, the bridge, the QEMU
# drivers), and its CLI magmpc-link.
add_library(magmpc_link link.cpp qemu_board.cpp serial_port.cpp bridge.cpp plot.cpp board_clock.cpp)
add_library(magmpc::link ALIAS magmpc_link)
target_include_directories(magmpc_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(magmpc_link PUBLIC magmpc_link_c PRIVATE nlohmann_json::nlohmann_json magmpc_sanitizers)
magmpc_strict_cxx(magmpc_link)
add_executable(magmpc-link magmpc_link_cli.cpp)
target_link_libraries(magmpc-link PRIVATE magmpc_link CLI11::CLI11 magmpc_sanitizers)
magmpc_strict_cxx(magmpc-link)

set_target_properties(magmpc-link PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/visionpc)
