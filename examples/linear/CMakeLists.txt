# The linear robot of sequence L (bead_track.yaml) in closed loop, with its plot (bead_loop.cpp).
magmpc_add_solver(bead_track SPEC ${CMAKE_CURRENT_SOURCE_DIR}/bead_track.yaml)
add_executable(bead_loop bead_loop.cpp)
target_link_libraries(bead_loop PRIVATE bead_track CLI11::CLI11 magmpc_sanitizers)
magmpc_strict_cxx(bead_loop)

