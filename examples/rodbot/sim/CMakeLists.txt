# The closed-loop RodBot simulation: plant, vision, field tick and the generated MPC solvers.
magmpc_add_solver(rodbot_mpc_fast SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../rodbot_mpc_fast.yaml)
add_library(rodbot_sim_core STATIC reference_path.cpp scenario.cpp actuation.cpp simulation.cpp report.cpp)
target_include_directories(rodbot_sim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rodbot_sim_core PUBLIC rodbot_mpc rodbot_mpc_fast magmpc_generator magmpc_link nlohmann_json::nlohmann_json
  PRIVATE magmpc_sanitizers)
if(TARGET mfg100)
  target_link_libraries(rodbot_sim_core PRIVATE mfg100)
  target_compile_definitions(rodbot_sim_core PRIVATE RODBOT_SIM_HAVE_COILS=1)
else()
  target_compile_definitions(rodbot_sim_core PRIVATE RODBOT_SIM_HAVE_COILS=0)
endif()
magmpc_strict_cxx(rodbot_sim_core)

add_executable(rodbot_sim rodbot_sim.cpp)
target_link_libraries(rodbot_sim PRIVATE rodbot_sim_core CLI11::CLI11 magmpc_sanitizers)
magmpc_strict_cxx(rodbot_sim)

add_executable(rodbot_report rodbot_report.cpp)
target_link_libraries(rodbot_report PRIVATE nlohmann_json::nlohmann_json magmpc_sanitizers)
magmpc_strict_cxx(rodbot_report)
