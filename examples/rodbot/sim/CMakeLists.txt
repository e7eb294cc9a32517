# The closed-loop RodBot simulation: plant, vision, field tick and the generated MPC solvers.
magmpc_add_solver(rodbot_mpc_fast SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../rodbot_mpc_fast.yaml)
magmpc_add_solver(rodbot_mpc_fast_rate SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../rodbot_mpc_fast_rate.yaml)
add_library(rodbot_sim_core STATIC reference_path.cpp detour.cpp online_detour.cpp moving_obstacles.cpp scenario.cpp actuation.cpp
  simulation.cpp report.cpp)
target_include_directories(rodbot_sim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rodbot_sim_core PUBLIC rodbot_mpc rodbot_mpc_fast rodbot_mpc_fast_rate magmpc_controller magmpc_yaml magmpc_link nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE magmpc_sanitizers)
# The field through the coil mapping the firmware flashes (firmware/CMakeLists.txt).
target_link_libraries(rodbot_sim_core PRIVATE ${MAGMPC_FIRMWARE_COILS} magmpc_host_field_model)
target_compile_definitions(rodbot_sim_core PRIVATE RODBOT_SIM_COILS_DESCRIPTOR=${MAGMPC_FIRMWARE_COILS}_descriptor
  RODBOT_SIM_COILS_HEADER="${MAGMPC_FIRMWARE_COILS}.h" RODBOT_SIM_COILS_SPEC="${MAGMPC_FIRMWARE_COILS_SPEC_PATH}"
  RODBOT_SIM_COILS_DATA="${MAGMPC_FIRMWARE_COILS_DATA_DIR}")
magmpc_strict_cxx(rodbot_sim_core)

add_executable(rodbot_sim rodbot_sim.cpp)
target_link_libraries(rodbot_sim PRIVATE rodbot_sim_core CLI11::CLI11 magmpc_sanitizers)
magmpc_strict_cxx(rodbot_sim)

add_executable(rodbot_report rodbot_report.cpp)
target_link_libraries(rodbot_report PRIVATE nlohmann_json::nlohmann_json magmpc_sanitizers)
magmpc_strict_cxx(rodbot_report)
