# Warning sets for the project's own targets. Applied per target (never globally) so that third-party
# code pulled in by users of magmpc is not affected.

# magmpc_strict_c(target): the flags generated and runtime C must pass on gcc and arm-none-eabi-gcc.
function(magmpc_strict_c target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -Wvla
                            -Wstrict-prototypes -Wmissing-prototypes>)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

# magmpc_strict_cxx(target): the project's host C++17 code.
function(magmpc_strict_cxx target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
endfunction()
