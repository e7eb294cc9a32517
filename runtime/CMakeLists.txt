# The runtime is header-only C99: each generated solver instantiates it for its own sizes and precision.
add_library(magmpc_runtime INTERFACE)
add_library(magmpc::runtime ALIAS magmpc_runtime)
set_target_properties(magmpc_runtime PROPERTIES EXPORT_NAME runtime)
target_include_directories(magmpc_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# libm by name, not by the host's path: a board project links its own toolchain's (newlib's) libm.
target_link_libraries(magmpc_runtime INTERFACE m)
