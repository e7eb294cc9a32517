add_library(magmpc_reference
  src/qp_problem.cpp
  src/qps_reader.cpp
  src/problem_transform.cpp
  src/kkt_system.cpp
  src/reference_solver.cpp)
add_library(magmpc::reference ALIAS magmpc_reference)
target_include_directories(magmpc_reference PUBLIC include PRIVATE src)
target_link_libraries(magmpc_reference PUBLIC Eigen3::Eigen PRIVATE SuiteSparse::LDL SuiteSparse::AMD magmpc_sanitizers)
magmpc_strict_cxx(magmpc_reference)

add_executable(magmpc-reference src/magmpc_reference_main.cpp)
target_link_libraries(magmpc-reference PRIVATE magmpc_reference CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  magmpc_sanitizers)
magmpc_strict_cxx(magmpc-reference)
