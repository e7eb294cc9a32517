cmake_minimum_required(VERSION 3.20)
project(magmpc VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "MPC code generator for magnetically guided rolling microrobots")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MagmpcWarnings)
include(MagmpcSanitizers)

option(MAGMPC_BUILD_TESTS "Build the test suite (tests/: reference solver, cross-check harness, test programs)" ON)
option(MAGMPC_BUILD_BENCHMARKS "Build the Google Benchmark programs (with the tests)" ON)
option(MAGMPC_ENABLE_CROSS "Build the Cortex-M4F firmware (needs arm-none-eabi-gcc) and the QEMU tests" ON)
set(MAGMPC_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
  "Shared data: calibrations (the firmware's coil mapping), the Maros-Meszaros test set and BENCHMARK.md's sequences")

option(MAGMPC_REQUIRE_SHARED "Tests that need the shared data fail instead of skipping when it is missing (CI)" OFF)
if(MAGMPC_REQUIRE_SHARED)
  set(missing "")
  foreach(f qp-testset/optima.tsv calibration/mfg-100/coil0.txt calibration/mpem/OctoMag_Calibration.yaml
            benchmark-H/H_n4_r0/instances.txt)
    if(NOT EXISTS ${MAGMPC_SHARED_DIR}/${f})
      list(APPEND missing ${MAGMPC_SHARED_DIR}/${f})
    endif()
  endforeach()
  if(missing)
    message(FATAL_ERROR "MAGMPC_REQUIRE_SHARED: the shared data is missing (${missing}); set MAGMPC_SHARED_DIR")
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

if(MAGMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(SuiteSparseLDL REQUIRED)  # the reference solver of the cross-check harness
  find_package(fmt REQUIRED)
endif()

include(MagmpcSolver)

# The product: the runtime, the generator, the board's link protocol, the firmware (with the solver and the
# coil mapping it flashes), the vision PC's side of the link and the examples. The tests come on top and
# define nothing that ships.
add_subdirectory(runtime)
add_subdirectory(generator)
add_executable(magmpc::magmpc ALIAS magmpc)
add_subdirectory(protocol)
add_subdirectory(firmware)
add_subdirectory(visionpc)
add_subdirectory(examples)
if(MAGMPC_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Package: find_package(magmpc) works on the build tree and on the install tree.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
set(MAGMPC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/magmpc)
configure_package_config_file(cmake/magmpcConfig.cmake.in ${PROJECT_BINARY_DIR}/magmpcConfig.cmake
  INSTALL_DESTINATION ${MAGMPC_CMAKE_DIR})
# ARCH_INDEPENDENT: a board project (arm-none-eabi, 32-bit) uses the same package as the host: the generator runs
# on the host, the runtime is headers.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/magmpcConfigVersion.cmake COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
foreach(f MagmpcWarnings.cmake MagmpcSolver.cmake arm-none-eabi.cmake)
  configure_file(cmake/${f} ${PROJECT_BINARY_DIR}/${f} COPYONLY)
endforeach()
export(TARGETS magmpc magmpc_runtime NAMESPACE magmpc:: FILE ${PROJECT_BINARY_DIR}/magmpcTargets.cmake)
install(TARGETS magmpc magmpc_runtime EXPORT magmpcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT magmpcTargets NAMESPACE magmpc:: DESTINATION ${MAGMPC_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/magmpcConfig.cmake ${PROJECT_BINARY_DIR}/magmpcConfigVersion.cmake
  cmake/MagmpcWarnings.cmake cmake/MagmpcSolver.cmake cmake/arm-none-eabi.cmake DESTINATION ${MAGMPC_CMAKE_DIR})
