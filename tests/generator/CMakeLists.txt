# Generator tests (label generator): spec errors, determinism, golden files, the generated API, strict
# compilation for the host and the Cortex-M4F.
# gen_test (specs/valid.yaml) is defined in tests/crosscheck, which cross-checks it.

add_test(NAME generator_cli
  COMMAND ${CMAKE_COMMAND} -DMAGMPC=$<TARGET_FILE:magmpc> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/rodbot/rodbot_mpc.yaml
          -DGOLDEN=${PROJECT_SOURCE_DIR}/tests/golden -DCOIL_SPEC=${PROJECT_SOURCE_DIR}/tests/coils/specs/dipole8_zg_f64.yaml
          -DLINEAR_SPEC=${PROJECT_SOURCE_DIR}/examples/linear/double_integrator.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(generator_cli PROPERTIES LABELS generator)

add_executable(test_generated_api test_generated_api.cpp)
get_target_property(rodbot_manifest rodbot_mpc MAGMPC_MANIFEST)
get_target_property(gen_test_manifest gen_test MAGMPC_MANIFEST)
target_compile_definitions(test_generated_api PRIVATE RODBOT_MPC_MANIFEST="${rodbot_manifest}"
  GEN_TEST_MANIFEST="${gen_test_manifest}")
target_link_libraries(test_generated_api PRIVATE rodbot_mpc gen_test nlohmann_json::nlohmann_json GTest::gtest
  GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_generated_api)
gtest_discover_tests(test_generated_api PROPERTIES LABELS generator)

magmpc_add_solver(rate_weight_f64 SPEC ${CMAKE_CURRENT_SOURCE_DIR}/specs/rate_weight.yaml)
add_executable(test_rate_api test_rate_api.cpp)
get_target_property(rate_manifest rate_n4_f64 MAGMPC_MANIFEST)
target_compile_definitions(test_rate_api PRIVATE RATE_MANIFEST="${rate_manifest}")
target_link_libraries(test_rate_api PRIVATE rodbot_mpc rate_n4_f64 rate_weight_f64 nlohmann_json::nlohmann_json GTest::gtest
  GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_rate_api)
gtest_discover_tests(test_rate_api PROPERTIES LABELS generator)

add_executable(test_linear_api test_linear_api.cpp)
target_link_libraries(test_linear_api PRIVATE dint lateral GTest::gtest GTest::gtest_main magmpc_sanitizers)
magmpc_strict_cxx(test_linear_api)
gtest_discover_tests(test_linear_api PROPERTIES LABELS generator)

# The generated C under the strict flags of DESIGN §4, compiled for the M4F (the host build already uses
# them through magmpc_strict_c).
find_program(MAGMPC_ARM_GCC arm-none-eabi-gcc)
if(MAGMPC_ARM_GCC)
  foreach(solver rodbot_mpc gen_test bench_n50_r0_f64 rate_n20_f32 dint lateral bead_n20_f32 affine_rows ${MAGMPC_COIL_MAPPINGS})
    get_target_property(dir ${solver} BINARY_DIR)
    add_test(NAME generated_c_arm_${solver}
      COMMAND ${MAGMPC_ARM_GCC} -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror -Wvla
              -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2
              -I${PROJECT_SOURCE_DIR}/runtime/include -I${dir}/${solver}_generated
              -c ${dir}/${solver}_generated/${solver}.c -o ${CMAKE_CURRENT_BINARY_DIR}/${solver}_arm.o)
    set_tests_properties(generated_c_arm_${solver} PROPERTIES LABELS generator)
  endforeach()
elseif(MAGMPC_ENABLE_CROSS)
  message(FATAL_ERROR "arm-none-eabi-gcc not found (install gcc-arm-none-eabi, or -DMAGMPC_ENABLE_CROSS=OFF)")
endif()

# find_package(magmpc) on this build tree from another project, as a user would.
add_test(NAME package_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${PROJECT_SOURCE_DIR}/tests/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer
          --build-generator ${CMAKE_GENERATOR} --build-options -Dmagmpc_DIR=${PROJECT_BINARY_DIR}
          -DMAGMPC_EXAMPLE_SPEC=${PROJECT_SOURCE_DIR}/examples/rodbot/rodbot_mpc.yaml
          --test-command ${CMAKE_CURRENT_BINARY_DIR}/consumer/consumer)
set_tests_properties(package_consumer PROPERTIES LABELS generator)

# The same from an install: the host consumer, and a board project cross-compiled with the installed toolchain
# file against the install and run in QEMU (tests/consumer/check_install.cmake).
set(install_qemu "")
if(MAGMPC_ENABLE_CROSS)
  find_program(MAGMPC_QEMU qemu-system-arm REQUIRED)
  set(install_qemu ${MAGMPC_QEMU})
endif()
add_test(NAME package_install
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DGENERATOR=${CMAKE_GENERATOR} -DQEMU=${install_qemu}
          -DBOARD_DIR=${PROJECT_SOURCE_DIR}/firmware/boards/netduinoplus2
          -P ${PROJECT_SOURCE_DIR}/tests/consumer/check_install.cmake)
set_tests_properties(package_install PROPERTIES LABELS "generator;qemu" TIMEOUT 600)

# libFuzzer target of the spec reader (sanitizer configuration; clang and libclang-rt-14-dev): a bounded run in
# the suite from the seed corpus (the examples and every bad spec); a longer one by hand, e.g.
#   build/sanitize/tests/generator/fuzz_spec -runs=1000000 build/sanitize/tests/generator/fuzz_corpus \
#       examples/rodbot examples/linear examples/coils tests/generator/bad
if(MAGMPC_SANITIZE)
  find_program(MAGMPC_CLANGXX clang++ REQUIRED)
  set(gen ${PROJECT_SOURCE_DIR}/generator)
  set(fuzz_spec_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_spec.cpp ${gen}/src/spec.cpp ${gen}/src/spec_linear.cpp
    ${gen}/src/coil_spec.cpp ${gen}/src/mpem.cpp ${gen}/src/calibration.cpp ${gen}/src/coil_model.cpp ${gen}/src/m4f_cost.cpp
    ${gen}/yaml/yaml.cpp)
  get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_spec
    COMMAND ${MAGMPC_CLANGXX} -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DMAGMPC_FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad" -I${gen}/src -I${gen}/yaml/include
            -I${PROJECT_SOURCE_DIR}/runtime/include -isystem ${eigen_include} ${fuzz_spec_sources} -lyaml-cpp
            -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_spec
    DEPENDS ${fuzz_spec_sources} COMMENT "clang++: building the libFuzzer target fuzz_spec" VERBATIM)
  add_custom_target(magmpc_fuzz_spec ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_spec)
  add_test(NAME generator_fuzz_corpus_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  set_tests_properties(generator_fuzz_corpus_dir PROPERTIES FIXTURES_SETUP fuzz_spec_corpus LABELS generator)
  add_test(NAME generator_fuzz_spec
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_spec -runs=50000 -max_len=4096 -seed=1 -max_total_time=150
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${PROJECT_SOURCE_DIR}/examples/rodbot ${PROJECT_SOURCE_DIR}/examples/linear
            ${PROJECT_SOURCE_DIR}/examples/coils ${CMAKE_CURRENT_SOURCE_DIR}/bad)
  set_tests_properties(generator_fuzz_spec PROPERTIES LABELS generator TIMEOUT 300 FIXTURES_REQUIRED fuzz_spec_corpus)
endif()
