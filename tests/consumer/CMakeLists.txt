# A project that uses magmpc as a user would: find_package on magmpc's build tree, one solver from a spec,
# one C program calling it. Built by the ctest `package_consumer`.
cmake_minimum_required(VERSION 3.20)
project(magmpc_consumer C)
find_package(magmpc REQUIRED)
magmpc_add_solver(rodbot_mpc SPEC ${MAGMPC_EXAMPLE_SPEC})
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE rodbot_mpc)
magmpc_strict_c(consumer)
