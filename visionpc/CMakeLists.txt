# The vision PC's side of the cable: what runs on the lab's PC next to the camera, not on the board. The C++
# library magmpc::link and the magmpc-link bridge (cpp/), and the Python package magmpc_link (python/), both
# on the protocol of protocol/.
add_subdirectory(cpp)
add_subdirectory(python)
