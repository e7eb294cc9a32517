find_package(yaml-cpp REQUIRED)

# magmpc::yaml: typed, positioned reading of YAML files (the spec parser here, the simulation's scenarios).
add_library(magmpc_yaml STATIC yaml/yaml.cpp)
add_library(magmpc::yaml ALIAS magmpc_yaml)
target_include_directories(magmpc_yaml PUBLIC yaml/include)
target_link_libraries(magmpc_yaml PUBLIC yaml-cpp PRIVATE magmpc_sanitizers)
magmpc_strict_cxx(magmpc_yaml)

# The templates are embedded into the generator so that an installed `magmpc` needs no data files.
set(MAGMPC_TEMPLATES
  ${PROJECT_SOURCE_DIR}/templates/unicycle_solver.h.mustache
  ${PROJECT_SOURCE_DIR}/templates/unicycle_solver.c.mustache
  ${PROJECT_SOURCE_DIR}/templates/solver_types.h.mustache
  ${PROJECT_SOURCE_DIR}/templates/linear_solver.h.mustache
  ${PROJECT_SOURCE_DIR}/templates/linear_solver.c.mustache
  ${PROJECT_SOURCE_DIR}/templates/coils.h.mustache
  ${PROJECT_SOURCE_DIR}/templates/coils.c.mustache)
set(_embedded "${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp")
string(REPLACE ";" "|" _templates_arg "${MAGMPC_TEMPLATES}")
add_custom_command(OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embedded} -DTEMPLATES=${_templates_arg}
          -P ${PROJECT_SOURCE_DIR}/cmake/MagmpcEmbedTemplates.cmake
  DEPENDS ${MAGMPC_TEMPLATES} ${PROJECT_SOURCE_DIR}/cmake/MagmpcEmbedTemplates.cmake
  COMMENT "Embedding the mustache templates"
  VERBATIM)

add_library(magmpc_generator STATIC src/spec.cpp src/coil_spec.cpp src/calibration.cpp src/coil_model.cpp
  src/spec_linear.cpp src/mpem.cpp src/c_layout.cpp src/m4f_cost.cpp
  # emission: the spec lowered to the QP, the settings and info structs, the memory layout and cost estimate,
  # the manifest, the rendering of the templates, the writing of the files; the coil mapping's emitter
  src/lower.cpp src/api_fields.cpp src/layout.cpp src/manifest.cpp src/render_mpc.cpp src/write.cpp src/emit_coils.cpp
  src/emit_util.cpp ${_embedded})
target_include_directories(magmpc_generator PUBLIC src)
# The runtime's layout headers: the generator measures the runtime's own field tables.
target_link_libraries(magmpc_generator PUBLIC magmpc_yaml Eigen3::Eigen nlohmann_json::nlohmann_json magmpc_runtime
  PRIVATE magmpc_sanitizers)
magmpc_strict_cxx(magmpc_generator)

add_executable(magmpc src/main.cpp)
target_link_libraries(magmpc PRIVATE magmpc_generator CLI11::CLI11 magmpc_sanitizers)
magmpc_strict_cxx(magmpc)
