# MAGMPC_SANITIZE=ON builds every project target with AddressSanitizer and UndefinedBehaviorSanitizer.
# The flags are attached to an interface target that the project's targets link, not set globally.
option(MAGMPC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_library(magmpc_sanitizers INTERFACE)
if(MAGMPC_SANITIZE)
  set(_magmpc_san_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(magmpc_sanitizers INTERFACE ${_magmpc_san_flags})
  target_link_options(magmpc_sanitizers INTERFACE ${_magmpc_san_flags})
endif()
